#include "report.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>

namespace vedute::capture {

using nlohmann::json;

render::FrameStats medianFrame(const std::vector<render::FrameStats>& frames) {
    std::vector<render::FrameStats> sorted = frames;
    std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.wallMs < b.wallMs; });
    return sorted[sorted.size() / 2];
}

namespace {

json passesJson(const render::FrameStats& s) {
    json passes = json::object();
    for (const auto& p : s.passes) passes[p.name] = p.ms;
    return passes;
}

// The compute stroke path's binning (null when the strokes were quads).
json strokeBinsJson(const render::FrameStats& s) {
    if (!s.computeStrokes) return nullptr;
    const render::StrokeBinCounts& b = s.strokeBins;
    return {{"submitted", b.submitted}, {"drawn", b.drawn}, {"tile_entries", b.tileEntries},
            {"tile_max", b.tileMax}, {"stroke_capacity", b.strokeCapacity}, {"list_capacity", b.listCapacity},
            {"overflow", b.overflow}, {"steps_ms", [&] {
                 json steps = json::object();
                 for (const auto& t : b.steps) steps[t.name] = t.ms;
                 return steps;
             }()}};
}

// The frame a model was placed in: earth-centred ones at their location.
json geoFrameJson(const models::GeoFrame& f) {
    if (!f.geocentric) return {{"geocentric", false}};
    return {{"geocentric", true}, {"latitude_deg", f.latitudeDeg}, {"longitude_deg", f.longitudeDeg},
            {"height_m", f.heightM}, {"origin_ecef", {f.originEcef.x, f.originEcef.y, f.originEcef.z}}};
}

json frameJson(const render::FrameStats& s) {
    return {{"gpu_ms", s.gpuMs}, {"wall_ms", s.wallMs}, {"cpu_record_ms", s.cpuRecordMs},
            {"passes_ms", passesJson(s)}, {"triangles_submitted", s.trianglesSubmitted},
            {"edges_submitted", s.edgesSubmitted}, {"gpu_driven", s.gpuDriven},
            {"objects_drawn", s.cull.faceDraws}, {"face_draws", s.cull.mergedFaceDraws},
            {"edge_draws", s.cull.mergedEdgeDraws},
            {"objects_frustum_culled", s.cull.frustumCulled},
            {"objects_occluded", s.cull.occluded}, {"clusters_visible", s.cull.clustersVisible},
            {"clusters_occluded", s.cull.clustersOccluded},
            {"edge_draws_full", s.cull.fullTier}, {"edge_draws_middle", s.cull.middleTier},
            {"edges_drawn", s.gpuDriven ? uint64_t(s.cull.edgesDrawn) : s.edgesSubmitted},
            {"strokes", s.computeStrokes ? "compute" : "quads"}, {"stroke_bins", strokeBinsJson(s)},
            {"tiles_selected", s.cull.tilesSelected}, {"tiles", s.cull.tiles}};
}

json posterJson(const PosterRecord& p) {
    return {{"tile", p.tile}, {"columns", p.columns}, {"rows", p.rows}, {"tiles", p.tiles},
            {"tiles_rendered", p.rendered}, {"tiles_skipped", p.skipped},
            {"shard", p.shard.empty() ? json(nullptr) : json(p.shard)},
            {"tiles_dir", p.tilesDir.empty() ? json(nullptr) : json(p.tilesDir)}, {"render_s", p.renderS},
            {"peak_host_mib", p.peakHostMiB}, {"peak_gpu_mib", p.peakGpuMiB}, {"band_buffer_mib", p.bandMiB},
            {"tile_buffers_mib", p.tileBuffersMiB}};
}

}  // namespace

json statsJson(const CaptureRecord& r, const cli::LoadedScene& scene, const vk::Context& ctx) {
    json j;
    j["image"] = {{"path", r.out}, {"width", r.width}, {"height", r.height}, {"samples", r.samples}};
    j["device"] = {{"name", ctx.deviceName()}, {"type", vk::deviceTypeName(ctx.properties().deviceType)},
                   {"driver", ctx.driverInfo()}};
    j["city"] = {{"buildings", scene.objects}, {"patches", scene.patches}, {"trees", scene.trees}, {"seed", r.seed},
                 {"model", r.modelPath},
                 {"triangles", scene.mesh.indices.size() / 3}, {"edges", scene.mesh.edges.size()}};
    if (scene.isModel) j["city"]["frame"] = geoFrameJson(scene.geoFrame);
    j["edge_source"] = r.edgeSource;
    j["times_s"] = {{"generate", scene.generateS}, {"mesh", scene.meshS}, {"upload", r.uploadS}};
    j["style"] = r.style;
    j["camera"] = r.camera;
    json frames = json::array();
    for (const auto& s : r.frames) frames.push_back(frameJson(s));
    j["frames"] = frames;
    j["median"] = {{"gpu_ms", r.median.gpuMs}, {"wall_ms", r.median.wallMs}, {"passes_ms", passesJson(r.median)}};
    if (r.poster) j["poster"] = posterJson(*r.poster);
    return j;
}

void writeStats(const std::string& path, const json& stats) {
    std::ofstream f(path);
    f << stats.dump(2) << "\n";
    if (!f) throw Error(path + ": cannot write statistics", kExitOutput);
}

namespace {

std::string passList(const render::FrameStats& s) {
    std::string passes;
    for (const auto& pt : s.passes) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%s%s %.2f", passes.empty() ? "" : ", ", pt.name.c_str(), pt.ms);
        passes += buf;
    }
    return passes;
}

// Objects a frame may draw: buildings (or a model's objects) and groups of
// trees, not the generalized prisms that stand in for them.
size_t drawableObjects(const city::CityMesh& mesh) {
    return size_t(std::count_if(mesh.buildings.begin(), mesh.buildings.end(),
                                [](const city::BuildingRange& r) { return !r.generalized; }));
}

void printFrameLines(const CaptureRecord& r, const cli::LoadedScene& scene) {
    const render::FrameStats& m = r.median;
    std::printf("frame time: %.2f ms GPU (%s), %.2f ms wall%s; %zu triangles, %llu edges\n", m.gpuMs,
                passList(m).c_str(), m.wallMs, r.frames.size() > 1 ? " (median)" : "", (size_t)m.trianglesSubmitted,
                (unsigned long long)m.edgesSubmitted);
    if (m.gpuDriven)
        // Counts are of draw records: objects, and the clusters of those cut into them.
        std::printf("drawn: %u objects or clusters, of %zu objects (%u outside the view, %u occluded); edges: %u "
                    "drawn (%u full strokes, %u middle only)\n",
                    m.cull.faceDraws, drawableObjects(scene.mesh), m.cull.frustumCulled, m.cull.occluded,
                    m.cull.edgesDrawn, m.cull.fullTier, m.cull.middleTier);
    if (m.gpuDriven && m.cull.tiles > 0)
        std::printf("tiles: %u selected of %u (screen-space error)\n", m.cull.tilesSelected, m.cull.tiles);
}

void printPosterLine(const PosterRecord& p) {
    std::printf("poster: %llu tiles of %u px (%u x %u)%s%s: %llu rendered, %llu skipped, in %.1f s; peak memory: "
                "host %.0f MiB, GPU %.0f MiB%s\n",
                (unsigned long long)p.tiles, p.tile, p.columns, p.rows, p.shard.empty() ? "" : ", shard ",
                p.shard.c_str(), (unsigned long long)p.rendered, (unsigned long long)p.skipped, p.renderS,
                p.peakHostMiB, p.peakGpuMiB,
                p.bandMiB > 0 ? (", a band of tiles " + std::to_string(int(p.bandMiB + 0.5)) + " MiB").c_str() : "");
}

}  // namespace

void printSummary(const CaptureRecord& r, const cli::LoadedScene& scene, const vk::Context& ctx) {
    const bool shard = r.poster && !r.poster->shard.empty();  // tiles into a folder, for --assemble
    std::printf("wrote %s%s (%ux%u, %zu %s, style %s, %s camera)\n", shard ? "the tiles of " : "",
                shard ? r.poster->tilesDir.c_str() : r.out.c_str(), r.width, r.height, size_t(scene.objects),
                scene.isModel ? "objects" : "buildings", r.style.c_str(), r.cameraShown.c_str());
    if (!r.exportPath.empty()) std::printf("exported %s\n", r.exportPath.c_str());
    std::printf("device: %s\n", ctx.describe().c_str());
    if (!r.frames.empty()) printFrameLines(r, scene);
    if (r.poster) printPosterLine(*r.poster);
    if (!scene.isModel)
        std::printf("city: generated in %.3f s, meshed in %.3f s, uploaded in %.3f s\n", scene.generateS, scene.meshS,
                    r.uploadS);
    else
        std::printf("model: %s (%s) loaded in %.3f s, uploaded in %.3f s; frame: %s\n", r.modelPath.c_str(),
                    scene.format.c_str(), scene.generateS, r.uploadS, scene.geoFrame.describe().c_str());
}

}  // namespace vedute::capture
