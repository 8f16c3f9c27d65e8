#include "stream_bench.hpp"

#include "workload.hpp"

#include "common/render_switches.hpp"

#include "models/tileset_stream.hpp"
#include "render/offscreen_target.hpp"
#include "render/renderer.hpp"
#include "stream/tile_streamer.hpp"
#include "vk/context.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

namespace vedute::bench {

using nlohmann::json;

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

double percentile(std::vector<double> v, double q) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, size_t(q * double(v.size() - 1) + 0.5))];
}

struct FrameRecord {
    double wallMs = 0, updateMs = 0, gpuMs = 0;
    render::FrameStats frame;
    stream::StreamUpdate update;
    stream::StreamStats stats;
};

json poolsJson(const render::PoolCapacity& used, const render::PoolCapacity& cap) {
    auto pool = [](uint64_t u, uint64_t c) { return json{{"used", u}, {"capacity", c}}; };
    return {{"vertices", pool(used.vertices, cap.vertices)}, {"indices", pool(used.indices, cap.indices)},
            {"edges", pool(used.edges, cap.edges)}, {"records", pool(used.records, cap.records)},
            {"clusters", pool(used.clusters, cap.clusters)}};
}

json passesJson(const render::FrameStats& s) {
    json p = json::object();
    for (const auto& t : s.passes) p[t.name] = t.ms;
    return p;
}

json frameJson(const FrameRecord& f) {
    return {{"wall_ms", f.wallMs}, {"update_ms", f.updateMs}, {"gpu_ms", f.gpuMs},
            {"placed", f.update.placed}, {"evicted", f.update.evicted}, {"refused", f.update.refused},
            {"uploaded_bytes", f.update.uploadedBytes}, {"waited", f.update.waited},
            {"resident", f.stats.resident}, {"wanted", f.stats.wanted}, {"missing", f.stats.missing},
            {"gpu_bytes", f.stats.gpuBytes}, {"gpu_bytes_used", f.stats.gpuBytesUsed},
            {"host_bytes", f.stats.hostBytes}, {"tiles_selected", f.frame.cull.tilesSelected},
            {"face_draws", f.frame.cull.faceDraws}, {"edges_drawn", f.frame.cull.edgesDrawn},
            {"pass_ms", passesJson(f.frame)}, {"device_bytes", f.stats.deviceBytes}, {"sse_scale", f.stats.sseScale}};
}

}  // namespace

json runStreamBench(vk::Context& ctx, const Options& o, VkSampleCountFlagBits samples) {
    const auto start = Clock::now();
    const cli::StreamOptions& so = o.stream;
    stream::TileStreamer streamer(ctx, models::openStreamedTileset(o.city.model, {}), so.budgets, {});
    const double openMs = msSince(start);
    render::OffscreenTarget target(ctx, o.image.width, o.image.height, samples);
    render::Renderer renderer(ctx, target.formats());
    cli::configure(renderer, o.switches);
    const float sse = o.switches.maxScreenSpaceError;
    const models::StreamedTileset& ts = streamer.tileset();
    const render::Framing framing = render::framingOfBox(ts.boundsMin, ts.boundsMax);
    const float aspect = float(o.image.width) / float(o.image.height);
    const render::CameraPath* path = o.path ? &*o.path : nullptr;
    auto idle = [&] { renderer.finish(); };
    auto frame = [&](const render::Camera& cam) {
        FrameRecord f;
        const auto t0 = Clock::now();
        f.update = streamer.update(cam, o.image.width, o.image.height, sse, idle);
        f.updateMs = f.update.seconds * 1e3;
        renderer.settings().maxScreenSpaceError = streamer.maxScreenSpaceError(sse);
        f.frame = renderer.renderOffscreen(target, streamer.scene(), cam, o.style);
        f.gpuMs = f.frame.gpuMs;
        f.wallMs = msSince(t0);
        f.stats = streamer.stats();
        return f;
    };
    // The first camera until everything it wants is in: time to the first complete frame.
    const render::Camera first = workloadCamera(o.workload, framing, aspect, 0, o.frames, path);
    uint32_t firstFrames = 0;
    while (!frame(first).stats.settled && msSince(start) < 600e3) ++firstFrames;
    const double firstCompleteMs = msSince(start);
    const stream::StreamStats atFirst = streamer.stats();

    std::vector<FrameRecord> frames;
    const auto t0 = Clock::now();
    for (int k = 0; k < o.frames; ++k) {
        frames.push_back(frame(workloadCamera(o.workload, framing, aspect, k, o.frames, path)));
        if (!o.device.quiet && o.tty)
            std::fprintf(stderr, "\rvedute-bench: streaming, frame %d/%d, %u tiles resident   ", k + 1, o.frames,
                         frames.back().stats.resident);
    }
    const double pathS = msSince(t0) * 1e-3;
    if (!o.device.quiet && o.tty) std::fprintf(stderr, "\n");
    const stream::StreamStats end = streamer.stats();

    std::vector<double> wall, update;
    uint32_t waited = 0;
    uint64_t gpuPeak = 0, hostPeak = 0, devicePeak = 0, placed = 0, uploaded = 0;
    json perFrame = json::array();
    for (const FrameRecord& f : frames) {
        wall.push_back(f.wallMs);
        update.push_back(f.updateMs);
        waited += f.update.waited;
        gpuPeak = std::max(gpuPeak, f.stats.gpuBytes);
        hostPeak = std::max(hostPeak, f.stats.hostBytes);
        devicePeak = std::max(devicePeak, f.stats.deviceBytes);
        placed += f.update.placed;
        uploaded += f.update.uploadedBytes;
        perFrame.push_back(frameJson(f));
    }
    for (const std::string& w : streamer.takeWarnings())
        if (!o.device.quiet) std::fprintf(stderr, "vedute-bench: %s: warning: %s\n", o.city.model.c_str(), w.c_str());
    return {{"tileset", o.city.model}, {"tiles", end.tiles}, {"gpu_budget_bytes", so.budgets.gpuBytes},
            {"host_budget_bytes", so.budgets.hostBytes}, {"upload_per_frame_bytes", so.budgets.uploadBytesPerFrame},
            {"loader_threads", so.budgets.loaderThreads}, {"open_ms", openMs},
            {"first_complete_ms", firstCompleteMs}, {"first_complete_frames", firstFrames + 1},
            {"first_complete_tiles", atFirst.resident}, {"first_complete_settled", atFirst.settled},
            {"frames", o.frames}, {"path_s", pathS}, {"median_wall_ms", percentile(wall, 0.5)},
            {"p95_wall_ms", percentile(wall, 0.95)}, {"max_wall_ms", percentile(wall, 1.0)},
            {"median_update_ms", percentile(update, 0.5)}, {"max_update_ms", percentile(update, 1.0)},
            {"frames_waited", waited}, {"tiles_placed", placed},
            {"tiles_placed_per_s", pathS > 0 ? double(placed) / pathS : 0.0}, {"bytes_uploaded", uploaded},
            {"tiles_loaded_total", end.loadedTotal}, {"tiles_evicted_total", end.evictedTotal},
            {"tiles_failed", end.failed}, {"sse_scale_end", end.sseScale},
            {"pools_end", poolsJson(end.poolUsed, end.poolCapacity)}, {"gpu_bytes_peak", gpuPeak},
            {"device_bytes_peak", std::max(devicePeak, uint64_t(ctx.peakAllocatedBytes()))}, {"gpu_bytes_used_end", end.gpuBytesUsed},
            {"host_bytes_peak", std::max(hostPeak, end.hostPeakBytes)}, {"per_frame", perFrame}};
}

}  // namespace vedute::bench
