#include "device_probes.hpp"

#include "report.hpp"

#include "render/offscreen_target.hpp"
#include "vk/buffer.hpp"
#include "vk/context.hpp"
#include "vk/gpu_timer.hpp"
#include "vk/image.hpp"
#include "vk/pipeline.hpp"
#include "vk/pipeline_stats.hpp"

#include <glm/glm.hpp>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cmath>
#include <functional>
#include <vector>

namespace vedute::bench {

namespace {

// Work per run, whatever the resolution: enough for tens of milliseconds on
// lavapipe at 1280 x 720, so timer and per-pass costs are small beside it.
constexpr uint64_t kFillPixels = 32ull * 1280 * 720;
constexpr uint64_t kTriangles = 100000;
constexpr uint64_t kQuads = 50000;
constexpr uint32_t kMaxFillLayers = 4096;
constexpr uint32_t kSquarePx = 4;  // triangle probe: squares of two triangles
constexpr uint32_t kStrokeWidthPx = 3, kStrokeLengthPx = 30;

using Draw = std::function<void(VkCommandBuffer)>;

uint64_t ceilDiv(uint64_t a, uint64_t b) { return (a + b - 1) / b; }

// The target, timer and statistics all probes share, and one timed run.
struct ProbeRig {
    vk::Context& ctx;
    const DeviceProbeOptions& o;
    render::OffscreenTarget target;
    vk::GpuTimer timer;
    vk::PipelineStats stats;

    ProbeRig(vk::Context& c, const DeviceProbeOptions& opt)
        : ctx(c), o(opt), target(c, opt.width, opt.height, opt.samples), timer(c, 1), stats(c, 1) {}

    vk::GraphicsPipelineDesc pipelineDesc(VkPipelineLayout layout, const char* vert, const char* frag) const {
        vk::GraphicsPipelineDesc d;
        d.layout = layout;
        d.vertexShader = vert;
        d.fragmentShader = frag;
        d.cullMode = VK_CULL_MODE_NONE;
        d.depthTest = d.depthWrite = false;
        d.colorFormat = target.formats().color;
        d.depthFormat = target.formats().depth;
        d.samples = target.formats().samples;
        return d;
    }

    // One submission: an untimed clearing pass, then the probe's pass
    // between timestamps (and statistics queries when counted). Its GPU
    // time in ms (the submission's wall time without timestamps).
    double run(const Draw& draw, std::optional<uint64_t>* counted) {
        static const float kClear[4] = {1.0f, 1.0f, 1.0f, 1.0f};
        const bool count = counted && stats.supported();
        const auto t0 = std::chrono::steady_clock::now();
        ctx.submitAndWait([&](VkCommandBuffer cmd) {
            timer.reset(cmd);
            if (count) stats.reset(cmd);
            target.beginPass(cmd, true, false, kClear);
            target.endPass(cmd);
            const VkPipelineStageFlags2 stages = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT |
                                                 VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT |
                                                 VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
            const VkAccessFlags2 writes =
                VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
            const VkAccessFlags2 reads =
                VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT;
            vk::memoryBarrier(cmd, stages, writes, stages, reads | writes);
            if (count) stats.begin(cmd, "probe");
            timer.begin(cmd, "probe");
            target.beginPass(cmd, false, true, kClear);
            draw(cmd);
            target.endPass(cmd);
            timer.end(cmd);
            if (count) stats.end(cmd);
        });
        const double wallMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        if (count) *counted = vk::total(stats.results()).fragmentInvocations;
        const auto times = timer.results();
        return times.empty() ? wallMs : times.front().ms;
    }

    // A warm-up run (counted), then the timed ones: best and median.
    DeviceProbe measure(const Draw& draw, uint64_t work, uint64_t layers, uint64_t fragments) {
        DeviceProbe p;
        p.work = work;
        p.layers = layers;
        p.fragments = fragments;
        run(draw, &p.countedFragments);
        std::vector<double> ms;
        for (int k = 0; k < std::max(1, o.repeats); ++k) ms.push_back(run(draw, nullptr));
        const Summary s = summarize(ms);
        p.bestMs = s.min;
        p.medianMs = s.median;
        return p;
    }
};

vk::Buffer deviceBuffer(vk::Context& ctx, const void* data, VkDeviceSize bytes, VkBufferUsageFlags usage,
                        const char* what) {
    vk::Buffer b(ctx, bytes, usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::DeviceLocal, what);
    vk::uploadBuffer(ctx, b, data, bytes);
    return b;
}

// Fill: layers of one screen-covering triangle each, drawn in one call.
DeviceProbe fillProbe(ProbeRig& rig) {
    const uint64_t screen = uint64_t(rig.o.width) * rig.o.height;
    const uint32_t layers = uint32_t(std::clamp<uint64_t>(ceilDiv(kFillPixels, screen), 8, kMaxFillLayers));
    vk::PipelineLayout layout = vk::createPipelineLayout(rig.ctx, {});
    vk::Pipeline pipeline = vk::createGraphicsPipeline(
        rig.ctx, rig.pipelineDesc(layout.get(), "bench_probe_fill.vert", "bench_probe_fill.frag"));
    const Draw draw = [&](VkCommandBuffer cmd) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.get());
        vkCmdDraw(cmd, 3 * layers, 1, 0, 0);
    };
    return rig.measure(draw, layers * screen, layers, layers * screen);
}

struct ProbeVertex {
    glm::vec3 position, normal;
};

// Layers of squares tiling the target (side s px, on whole pixels), each
// layer nearer than the last (reversed Z) so every fragment passes the
// test. As in a closed mesh, about half face away (a checkerboard of the
// other winding, culled): a frame's drawn triangles count its back faces
// too. Returns the squares that face the camera.
uint64_t squareLayers(uint32_t width, uint32_t height, uint32_t s, uint32_t layers, std::vector<ProbeVertex>& vertices,
                      std::vector<uint32_t>& indices) {
    uint64_t facing = 0;
    const uint32_t cols = width / s, rows = height / s;
    for (uint32_t l = 0; l < layers; ++l) {
        const float z = float(l + 1) / float(layers + 1);
        for (uint32_t r = 0; r < rows; ++r)
            for (uint32_t c = 0; c < cols; ++c) {
                const uint32_t base = uint32_t(vertices.size());
                const float x0 = float(c * s), y0 = float(r * s), x1 = x0 + float(s), y1 = y0 + float(s);
                const glm::vec3 n = glm::normalize(glm::vec3(std::sin(float(base)), std::cos(float(base)), 2.0f));
                // Counter-clockwise in Vulkan's sense (y down): front-facing.
                for (glm::vec2 p : {glm::vec2(x0, y0), glm::vec2(x0, y1), glm::vec2(x1, y1), glm::vec2(x1, y0)})
                    vertices.push_back({glm::vec3(p, z), n});
                const bool away = ((r + c) & 1) != 0;  // the other winding: culled
                for (uint32_t k : {0u, 1u, 2u, 0u, 2u, 3u}) indices.push_back(base + (away && k ? 4 - k : k));
                facing += away ? 0 : 1;
            }
    }
    return facing;
}

// Triangles: squares of two lit triangles, half of them facing away, depth-tested.
DeviceProbe trianglesProbe(ProbeRig& rig) {
    const uint32_t w = rig.o.width, h = rig.o.height;
    const uint32_t s = std::min({kSquarePx, w, h});
    const uint64_t squaresPerLayer = uint64_t(w / s) * (h / s);
    const uint32_t layers = uint32_t(ceilDiv(kTriangles, 2 * squaresPerLayer));
    std::vector<ProbeVertex> vertices;
    std::vector<uint32_t> indices;
    const uint64_t facing = squareLayers(w, h, s, layers, vertices, indices);
    vk::Context& ctx = rig.ctx;
    vk::Buffer vb = deviceBuffer(ctx, vertices.data(), vertices.size() * sizeof(ProbeVertex),
                                 VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, "probe vertices");
    vk::Buffer ib = deviceBuffer(ctx, indices.data(), indices.size() * sizeof(uint32_t), VK_BUFFER_USAGE_INDEX_BUFFER_BIT,
                                 "probe indices");
    glm::mat4 pixelToNdc(1.0f);  // x, y in pixels to -1..1; z kept
    pixelToNdc[0][0] = 2.0f / float(w);
    pixelToNdc[1][1] = 2.0f / float(h);
    pixelToNdc[3] = glm::vec4(-1.0f, -1.0f, 0.0f, 1.0f);
    vk::Buffer transform = deviceBuffer(ctx, &pixelToNdc, sizeof pixelToNdc,
                                        VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT,
                                        "probe transform");
    const uint32_t push[2] = {uint32_t(transform.address()), uint32_t(transform.address() >> 32)};
    vk::PipelineLayout layout =
        vk::createPipelineLayout(ctx, {}, {VkPushConstantRange{VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof push}});
    vk::GraphicsPipelineDesc d = rig.pipelineDesc(layout.get(), "bench_probe_lit.vert", "bench_probe_lit.frag");
    d.bindings = {{0, sizeof(ProbeVertex), VK_VERTEX_INPUT_RATE_VERTEX}};
    d.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(ProbeVertex, position)},
                    {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(ProbeVertex, normal)}};
    d.depthTest = d.depthWrite = true;
    d.cullMode = VK_CULL_MODE_BACK_BIT;
    vk::Pipeline pipeline = vk::createGraphicsPipeline(ctx, d);
    const Draw draw = [&](VkCommandBuffer cmd) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.get());
        vkCmdPushConstants(cmd, layout.get(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof push, push);
        const VkDeviceSize zero = 0;
        const VkBuffer vertexBuffer = vb.get();
        vkCmdBindVertexBuffers(cmd, 0, 1, &vertexBuffer, &zero);
        vkCmdBindIndexBuffer(cmd, ib.get(), 0, VK_INDEX_TYPE_UINT32);
        vkCmdDrawIndexed(cmd, uint32_t(indices.size()), 1, 0, 0, 0);
    };
    return rig.measure(draw, 2 * squaresPerLayer * layers, layers, facing * s * s);
}

// Quads: columns of vertical strokes (sw x sl px on whole pixels), a pixel
// apart, rows two pixels apart, layer on layer (blended, so all are shaded).
DeviceProbe quadsProbe(ProbeRig& rig) {
    const uint32_t w = rig.o.width, h = rig.o.height;
    const uint32_t sw = std::min(kStrokeWidthPx, w), sl = std::min(kStrokeLengthPx, h);
    const uint32_t cols = std::max(1u, w / (sw + 1)), rows = std::max(1u, h / (sl + 2));
    const uint64_t perLayer = uint64_t(cols) * rows;
    const uint32_t layers = uint32_t(ceilDiv(kQuads, perLayer));
    std::vector<glm::vec4> ends;  // xy, zw: the endpoints in pixels, along the stroke's middle
    for (uint32_t l = 0; l < layers; ++l)
        for (uint32_t r = 0; r < rows; ++r)
            for (uint32_t c = 0; c < cols; ++c) {
                const float x = float(c * (sw + 1)) + 0.5f * float(sw), y = float(r * (sl + 2));
                ends.emplace_back(x, y, x, y + float(sl));
            }
    vk::Context& ctx = rig.ctx;
    vk::Buffer strokes = deviceBuffer(ctx, ends.data(), ends.size() * sizeof(glm::vec4),
                                      VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT,
                                      "probe strokes");
    struct Push {
        uint32_t lo, hi;
        float pixelToNdc[2];
        float halfWidth, pad;
    } push{uint32_t(strokes.address()), uint32_t(strokes.address() >> 32), {2.0f / float(w), 2.0f / float(h)},
           0.5f * float(sw), 0.0f};
    vk::PipelineLayout layout =
        vk::createPipelineLayout(ctx, {}, {VkPushConstantRange{VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof push}});
    vk::GraphicsPipelineDesc d = rig.pipelineDesc(layout.get(), "bench_probe_stroke.vert", "bench_probe_stroke.frag");
    d.blend = true;
    vk::Pipeline pipeline = vk::createGraphicsPipeline(ctx, d);
    const uint32_t quads = uint32_t(ends.size());
    const Draw draw = [&](VkCommandBuffer cmd) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.get());
        vkCmdPushConstants(cmd, layout.get(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof push, &push);
        vkCmdDraw(cmd, 6 * quads, 1, 0, 0);
    };
    return rig.measure(draw, quads, layers, uint64_t(quads) * sw * sl);
}

// The fragments a probe's fill is charged for: counted where the device
// counts them, as a frame's shaded pixels are (lavapipe counts whole 4 x 4
// blocks, so thin strokes count more than they cover), else the geometry's.
double chargedFragments(const DeviceProbe& p) { return double(p.countedFragments.value_or(p.fragments)); }

// Work per second of the best time, taking the probe's own fill off at the
// fill probe's rate (at least 10% of the time kept).
double netRate(const DeviceProbe& p, double pixelsPerS) {
    double ms = p.bestMs;
    if (pixelsPerS > 0) ms = std::max(ms - chargedFragments(p) / pixelsPerS * 1e3, 0.1 * p.bestMs);
    return ms > 0 ? double(p.work) / (ms * 1e-3) : 0.0;
}

}  // namespace

DeviceProbes runDeviceProbes(vk::Context& ctx, const DeviceProbeOptions& o) {
    DeviceProbes d;
    d.repeats = std::max(1, o.repeats);
    ProbeRig rig(ctx, o);
    d.fill = fillProbe(rig);
    d.triangles = trianglesProbe(rig);
    d.quads = quadsProbe(rig);
    d.fill.perS = d.fill.bestMs > 0 ? chargedFragments(d.fill) / (d.fill.bestMs * 1e-3) : 0.0;
    d.triangles.perS = netRate(d.triangles, d.fill.perS);
    d.quads.perS = netRate(d.quads, d.fill.perS);
    return d;
}

double deviceFloorMs(const DeviceProbes& d, uint64_t triangles, uint64_t quads, uint64_t pixels) {
    double s = 0;
    if (d.triangles.perS > 0) s += double(triangles) / d.triangles.perS;
    if (d.quads.perS > 0) s += double(quads) / d.quads.perS;
    if (d.fill.perS > 0) s += double(pixels) / d.fill.perS;
    return s * 1e3;
}

namespace {

nlohmann::json probeJson(const DeviceProbe& p) {
    return {{"work", p.work},
            {"layers", p.layers},
            {"fragments", p.fragments},
            {"counted_fragments", p.countedFragments ? nlohmann::json(*p.countedFragments) : nlohmann::json(nullptr)},
            {"best_ms", p.bestMs},
            {"median_ms", p.medianMs},
            {"per_s", p.perS}};
}

}  // namespace

nlohmann::json deviceProbesJson(const DeviceProbes& d) {
    return {{"repeats", d.repeats},
            {"statistic", "best"},
            {"fill", probeJson(d.fill)},
            {"triangles", probeJson(d.triangles)},
            {"quads", probeJson(d.quads)},
            {"pixels_per_s", d.fill.perS},
            {"triangles_per_s", d.triangles.perS},
            {"quads_per_s", d.quads.perS}};
}

}  // namespace vedute::bench
