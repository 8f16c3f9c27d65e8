// The report's schema (README "vedute-bench" lists the same fields):
//
// report   schema "vedute-bench-report/1", device {name, type, driver,
//          api_version, lp_num_threads ("" when unset), pipeline_statistics},
//          git_revision, date (UTC, ISO 8601), config {...}, calibration
//          (null without --calibrate, see calibrate.hpp), runs [run],
//          scaling (null with fewer than two runs).
// run      size (buildings, or the model's objects), source ("generated" |
//          "model"), model (file name, "" when generated), generate_s
//          (generation, or loading the model), mesh_s, upload_s,
//          pipeline_warmup_s (render/pipeline_warmup.hpp; 0: --no-pipeline-warmup),
//          gpu_scene_bytes, triangles, edges (whole scene), objects (what a
//          frame can draw: the buildings and each patch's group of trees, not
//          the generalized prisms; a model's objects), gpu_memory_bytes
//          (device memory allocated while the frames ran), gpu_memory_peak_bytes
//          (the most from upload to the last frame), peak_host_mib (the
//          process's peak resident memory for this run: reset before it where
//          Linux allows, else the process's peak so far), frames [frame],
//          summary.
// frame    wall_ms (submit to completion: the frame time), gpu_ms (sum of
//          passes_ms), cpu_record_ms (record + submit), passes_ms {pass: ms},
//          triangles_submitted / edges_submitted (every object's when
//          GPU-driven, generalized prisms included; the direct draw's
//          otherwise), triangles_drawn (tone pass input-assembly primitives;
//          null without pipeline statistics), edges_drawn, edges_full /
//          edges_middle (drawn edges by LOD tier, counted where the tiers
//          are chosen; they sum to edges_drawn),
//          objects_drawn, face_draws / edge_draws (the objects' draw calls:
//          merged runs when GPU-driven, 1 when direct), objects_frustum_culled, objects_occluded,
//          objects_generalized_away, clusters_visible, clusters_occluded
//          (hierarchical culling; 0 when off), edge_draws_full /
//          edge_draws_middle (objects per tier), prisms_drawn, quads_drawn
//          (stroke quads rasterized: edges_drawn, twice with hidden edges on),
//          shaded_pixels (fragment invocations of all passes; width x height
//          without pipeline statistics), pipeline (null without statistics,
//          else the frame's totals input_assembly_primitives,
//          vertex_invocations, clipping_invocations, clipping_primitives,
//          fragment_invocations, compute_invocations, and passes {pass:
//          the same six}), floor_ms and floor_ratio (wall_ms / floor_ms;
//          both null without --calibrate), device_floor_ms and
//          device_floor_ratio (the same at the device probes' rates,
//          device_probes.hpp; null without --calibrate).
// summary  {median, p95, p99, min, max} of wall_ms, gpu_ms, cpu_record_ms,
//          passes_ms {pass}, triangles_drawn (null without statistics),
//          edges_drawn, quads_drawn, shaded_pixels, floor_ms and floor_ratio,
//          device_floor_ms and device_floor_ratio (null without --calibrate).
// scaling  sizes [n], and per quantity {exponent, coefficient, points} of
//          y = coefficient * n^exponent fitted by least squares on logs (null
//          where fewer than two sizes have y > 0): frame_ms (median wall),
//          gpu_ms (median), gpu_memory_bytes, peak_host_mib, upload_s.
#include "report.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <set>

namespace vedute::bench {

Summary summarize(std::vector<double> v) {
    Summary s;
    if (v.empty()) return s;
    std::sort(v.begin(), v.end());
    auto at = [&](double q) { return v[std::min(v.size() - 1, size_t(q * double(v.size() - 1) + 0.5))]; };
    s.median = at(0.5);
    s.p95 = at(0.95);
    s.p99 = at(0.99);
    s.min = v.front();
    s.max = v.back();
    return s;
}

json toJson(const Summary& s) { return {{"median", s.median}, {"p95", s.p95}, {"p99", s.p99}, {"min", s.min}, {"max", s.max}}; }

std::optional<PowerFit> fitPowerLaw(const std::vector<double>& n, const std::vector<double>& y) {
    std::vector<double> lx, ly;
    for (size_t i = 0; i < std::min(n.size(), y.size()); ++i)
        if (n[i] > 0 && y[i] > 0 && std::isfinite(y[i])) {
            lx.push_back(std::log(n[i]));
            ly.push_back(std::log(y[i]));
        }
    if (lx.size() < 2) return std::nullopt;
    double mx = 0, my = 0;
    for (size_t i = 0; i < lx.size(); ++i) {
        mx += lx[i];
        my += ly[i];
    }
    mx /= double(lx.size());
    my /= double(ly.size());
    double sxx = 0, sxy = 0;
    for (size_t i = 0; i < lx.size(); ++i) {
        sxx += (lx[i] - mx) * (lx[i] - mx);
        sxy += (lx[i] - mx) * (ly[i] - my);
    }
    if (sxx <= 0) return std::nullopt;  // one distinct size
    PowerFit f;
    f.exponent = sxy / sxx;
    f.coefficient = std::exp(my - f.exponent * mx);
    f.points = lx.size();
    return f;
}

namespace {

json countsJson(const vk::PipelineCounts& c) {
    return {{"input_assembly_primitives", c.inputAssemblyPrimitives}, {"vertex_invocations", c.vertexInvocations},
            {"clipping_invocations", c.clippingInvocations},         {"clipping_primitives", c.clippingPrimitives},
            {"fragment_invocations", c.fragmentInvocations},         {"compute_invocations", c.computeInvocations}};
}

template <class F>
json summaryOf(const std::vector<FrameRecord>& frames, F value) {
    std::vector<double> v;
    for (const auto& f : frames) v.push_back(value(f));
    return toJson(summarize(v));
}

}  // namespace

json frameJson(const FrameRecord& f) {
    const render::FrameStats& s = f.stats;
    json passes = json::object();
    for (const auto& p : s.passes) passes[p.name] = p.ms;
    json pipeline = nullptr;
    if (!s.pipeline.empty()) {
        pipeline = countsJson(vk::total(s.pipeline));
        pipeline["passes"] = json::object();
        for (const auto& p : s.pipeline) pipeline["passes"][p.name] = countsJson(p.counts);
    }
    json j = {{"wall_ms", s.wallMs},
              {"gpu_ms", s.gpuMs},
              {"cpu_record_ms", s.cpuRecordMs},
              {"passes_ms", passes},
              {"triangles_submitted", f.trianglesSubmitted},
              {"triangles_drawn", f.trianglesDrawn ? json(*f.trianglesDrawn) : json(nullptr)},
              {"edges_submitted", f.edgesSubmitted},
              {"edges_drawn", f.edgesDrawn},
              {"edges_full", f.edgesFull ? json(*f.edgesFull) : json(nullptr)},
              {"edges_middle", f.edgesMiddle ? json(*f.edgesMiddle) : json(nullptr)},
              {"objects_drawn", f.objectsDrawn},
              {"face_draws", f.faceDraws},
              {"edge_draws", f.edgeDraws},
              {"objects_frustum_culled", s.cull.frustumCulled},
              {"objects_occluded", s.cull.occluded},
              {"objects_generalized_away", s.cull.generalizedAway},
              {"clusters_visible", s.cull.clustersVisible},
              {"clusters_occluded", s.cull.clustersOccluded},
              {"edge_draws_full", s.cull.fullTier},
              {"edge_draws_middle", s.cull.middleTier},
              {"prisms_drawn", s.cull.prismsDrawn},
              {"tiles_selected", s.cull.tilesSelected},
              {"tiles", s.cull.tiles},
              {"quads_drawn", f.quadsDrawn},
              {"shaded_pixels", f.shadedPixels},
              {"pipeline", pipeline},
              {"floor_ms", f.floorMs ? json(*f.floorMs) : json(nullptr)},
              {"floor_ratio", f.floorMs && *f.floorMs > 0 ? json(s.wallMs / *f.floorMs) : json(nullptr)},
              {"device_floor_ms", f.deviceFloorMs ? json(*f.deviceFloorMs) : json(nullptr)},
              {"device_floor_ratio",
               f.deviceFloorMs && *f.deviceFloorMs > 0 ? json(s.wallMs / *f.deviceFloorMs) : json(nullptr)}};
    return j;
}

namespace {

// Per pass named in any frame: the summary of its time (0 in frames without it).
json passesSummaryJson(const std::vector<FrameRecord>& fr) {
    std::set<std::string> names;
    for (const auto& f : fr)
        for (const auto& p : f.stats.passes) names.insert(p.name);
    json passes = json::object();
    for (const auto& name : names)
        passes[name] = summaryOf(fr, [&](const FrameRecord& f) {
            for (const auto& p : f.stats.passes)
                if (p.name == name) return p.ms;
            return 0.0;
        });
    return passes;
}

json summaryJson(const std::vector<FrameRecord>& fr) {
    json summary = {{"wall_ms", summaryOf(fr, [](const FrameRecord& f) { return f.stats.wallMs; })},
                    {"gpu_ms", summaryOf(fr, [](const FrameRecord& f) { return f.stats.gpuMs; })},
                    {"cpu_record_ms", summaryOf(fr, [](const FrameRecord& f) { return f.stats.cpuRecordMs; })},
                    {"edges_drawn", summaryOf(fr, [](const FrameRecord& f) { return double(f.edgesDrawn); })},
                    {"quads_drawn", summaryOf(fr, [](const FrameRecord& f) { return double(f.quadsDrawn); })},
                    {"shaded_pixels", summaryOf(fr, [](const FrameRecord& f) { return double(f.shadedPixels); })}};
    summary["passes_ms"] = passesSummaryJson(fr);
    const bool drawn = !fr.empty() && std::all_of(fr.begin(), fr.end(), [](const FrameRecord& f) { return f.trianglesDrawn.has_value(); });
    summary["triangles_drawn"] = drawn ? summaryOf(fr, [](const FrameRecord& f) { return double(*f.trianglesDrawn); }) : json(nullptr);
    const bool floors = !fr.empty() && std::all_of(fr.begin(), fr.end(), [](const FrameRecord& f) { return f.floorMs && *f.floorMs > 0; });
    summary["floor_ms"] = floors ? summaryOf(fr, [](const FrameRecord& f) { return *f.floorMs; }) : json(nullptr);
    summary["floor_ratio"] = floors ? summaryOf(fr, [](const FrameRecord& f) { return f.stats.wallMs / *f.floorMs; }) : json(nullptr);
    const bool deviceFloors = !fr.empty() && std::all_of(fr.begin(), fr.end(), [](const FrameRecord& f) {
        return f.deviceFloorMs && *f.deviceFloorMs > 0;
    });
    summary["device_floor_ms"] =
        deviceFloors ? summaryOf(fr, [](const FrameRecord& f) { return *f.deviceFloorMs; }) : json(nullptr);
    summary["device_floor_ratio"] =
        deviceFloors ? summaryOf(fr, [](const FrameRecord& f) { return f.stats.wallMs / *f.deviceFloorMs; }) : json(nullptr);
    return summary;
}

// A baseline beside the engine's run: the same summary fields and the ratio
// of its median frame time to the engine's (> 1: the engine is that much faster).
json baselineJson(const BaselineRecord& b, double ownMedian) {
    const auto& bf = b.frames;
    json wall = summaryOf(bf, [](const FrameRecord& f) { return f.stats.wallMs; });
    const double median = wall["median"].get<double>();
    return {{"name", b.name},
            {"wall_ms", wall},
            {"gpu_ms", summaryOf(bf, [](const FrameRecord& f) { return f.stats.gpuMs; })},
            {"cpu_record_ms", summaryOf(bf, [](const FrameRecord& f) { return f.stats.cpuRecordMs; })},
            {"objects_drawn", summaryOf(bf, [](const FrameRecord& f) { return double(f.objectsDrawn); })},
            {"face_draws", summaryOf(bf, [](const FrameRecord& f) { return double(f.faceDraws); })},
            {"edge_draws", summaryOf(bf, [](const FrameRecord& f) { return double(f.edgeDraws); })},
            {"edges_drawn", summaryOf(bf, [](const FrameRecord& f) { return double(f.edgesDrawn); })},
            {"passes_ms", passesSummaryJson(bf)},
            {"ratio_to_default", ownMedian > 0 ? median / ownMedian : 0.0}};
}

}  // namespace

json runJson(const RunRecord& r) {
    json frames = json::array();
    for (const auto& f : r.frames) frames.push_back(frameJson(f));
    json summary = summaryJson(r.frames);
    json baselines = json::array();
    const double ownMedian = summary["wall_ms"]["median"].get<double>();
    for (const auto& b : r.baselines) baselines.push_back(baselineJson(b, ownMedian));
    return {{"size", r.size},
            {"source", r.source},
            {"model", r.model},
            {"generate_s", r.generateS},
            {"mesh_s", r.meshS},
            {"upload_s", r.uploadS},
            {"pipeline_warmup_s", r.pipelineWarmUpS},
            {"gpu_scene_bytes", r.sceneBytes},
            {"triangles", r.triangles},
            {"edges", r.edges},
            {"objects", r.objects}, {"parts", r.parts},
            {"gpu_memory_bytes", r.gpuMemoryBytes},
            {"gpu_memory_peak_bytes", r.gpuMemoryPeakBytes},
            {"peak_host_mib", r.peakHostMiB},
            {"frames", frames},
            {"summary", summary},
            {"baselines", baselines}};
}

json scalingJson(const std::vector<RunRecord>& runs) {
    if (runs.size() < 2) return nullptr;
    std::vector<double> n, frame, gpu, mem, host, upload;
    json sizes = json::array();
    for (const auto& r : runs) {
        n.push_back(double(r.size));
        sizes.push_back(r.size);
        std::vector<double> w, g;
        for (const auto& f : r.frames) {
            w.push_back(f.stats.wallMs);
            g.push_back(f.stats.gpuMs);
        }
        frame.push_back(summarize(w).median);
        gpu.push_back(summarize(g).median);
        mem.push_back(double(r.gpuMemoryBytes));
        host.push_back(r.peakHostMiB);
        upload.push_back(r.uploadS);
    }
    auto fit = [&](const std::vector<double>& y) -> json {
        auto f = fitPowerLaw(n, y);
        if (!f) return nullptr;
        return {{"exponent", f->exponent}, {"coefficient", f->coefficient}, {"points", f->points}};
    };
    return {{"sizes", sizes},
            {"frame_ms", fit(frame)},
            {"gpu_ms", fit(gpu)},
            {"gpu_memory_bytes", fit(mem)},
            {"peak_host_mib", fit(host)},
            {"upload_s", fit(upload)}};
}

void writeText(const std::string& path, const std::string& text) {
    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary);
        out << text;
        out.flush();
        if (!out) {
            std::remove(tmp.c_str());
            throw Error(path + ": cannot write", kExitOutput);
        }
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        std::remove(tmp.c_str());
        throw Error(path + ": cannot write: " + std::strerror(errno), kExitOutput);
    }
}

void writeCsv(const std::string& path, const std::vector<RunRecord>& runs) {
    std::vector<std::string> passes;  // in first-seen order
    for (const auto& r : runs)
        for (const auto& f : r.frames)
            for (const auto& p : f.stats.passes)
                if (std::find(passes.begin(), passes.end(), p.name) == passes.end()) passes.push_back(p.name);
    std::string out = "size,source,frame,wall_ms,gpu_ms,cpu_record_ms";
    for (const auto& p : passes) out += "," + p + "_ms";
    out += ",triangles_submitted,triangles_drawn,edges_submitted,edges_drawn,edges_full,edges_middle,objects_drawn,"
           "edge_draws_full,edge_draws_middle,prisms_drawn,quads_drawn,shaded_pixels,vertex_invocations,"
           "fragment_invocations,floor_ms,floor_ratio,device_floor_ms,device_floor_ratio\n";
    char buf[64];
    auto num = [&](double v) {
        std::snprintf(buf, sizeof buf, "%.6g", v);
        return std::string(buf);
    };
    for (const auto& r : runs) {
        for (size_t k = 0; k < r.frames.size(); ++k) {
            const FrameRecord& f = r.frames[k];
            const render::FrameStats& s = f.stats;
            out += std::to_string(r.size) + "," + r.source + "," + std::to_string(k) + "," + num(s.wallMs) + "," +
                   num(s.gpuMs) + "," + num(s.cpuRecordMs);
            for (const auto& name : passes) {
                double ms = 0;
                for (const auto& p : s.passes)
                    if (p.name == name) ms = p.ms;
                out += "," + num(ms);
            }
            const bool stats = !s.pipeline.empty();
            const vk::PipelineCounts t = vk::total(s.pipeline);
            out += "," + std::to_string(f.trianglesSubmitted) + "," +
                   (f.trianglesDrawn ? std::to_string(*f.trianglesDrawn) : "") + "," + std::to_string(f.edgesSubmitted) +
                   "," + std::to_string(f.edgesDrawn) + "," + (f.edgesFull ? std::to_string(*f.edgesFull) : "") + "," +
                   (f.edgesMiddle ? std::to_string(*f.edgesMiddle) : "") + "," + std::to_string(f.objectsDrawn) + "," +
                   std::to_string(s.cull.fullTier) + "," + std::to_string(s.cull.middleTier) + "," +
                   std::to_string(s.cull.prismsDrawn) + "," + std::to_string(f.quadsDrawn) + "," +
                   std::to_string(f.shadedPixels) + "," + (stats ? std::to_string(t.vertexInvocations) : "") + "," +
                   (stats ? std::to_string(t.fragmentInvocations) : "") + "," + (f.floorMs ? num(*f.floorMs) : "") + "," +
                   (f.floorMs && *f.floorMs > 0 ? num(s.wallMs / *f.floorMs) : "") + "," +
                   (f.deviceFloorMs ? num(*f.deviceFloorMs) : "") + "," +
                   (f.deviceFloorMs && *f.deviceFloorMs > 0 ? num(s.wallMs / *f.deviceFloorMs) : "") + "\n";
        }
    }
    writeText(path, out);
}

}  // namespace vedute::bench
