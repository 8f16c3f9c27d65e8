#include "calibrate.hpp"

#include "report.hpp"

#include "common/render_switches.hpp"

#include "city/mesh.hpp"
#include "render/style_file.hpp"
#include "render/camera.hpp"
#include "render/offscreen_target.hpp"
#include "render/renderer.hpp"
#include "render/scene_buffers.hpp"
#include "vk/context.hpp"

#include <algorithm>
#include <cmath>

namespace vedute::bench {

namespace {

// The engine's way with one tone pass (no occlusion culling's late phase): pure rates.
cli::RenderSwitches rateSwitches() {
    cli::RenderSwitches s;
    s.occlusion = false;
    return s;
}

// n boxes 6 x 6 x 6 m on a 10 m grid.
city::CityMesh boxGrid(uint32_t n) {
    const uint32_t g = std::max(1u, uint32_t(std::ceil(std::sqrt(double(n)))));
    city::CityMesh mesh;
    for (uint32_t i = 0; i < n; ++i) {
        city::Building b;
        glm::vec2 c(float(i % g) * 10.0f, float(i / g) * 10.0f);
        b.footprint.count = 4;
        b.footprint.pts[0] = c + glm::vec2(-3, -3);
        b.footprint.pts[1] = c + glm::vec2(3, -3);
        b.footprint.pts[2] = c + glm::vec2(3, 3);
        b.footprint.pts[3] = c + glm::vec2(-3, 3);
        b.height = 6.0f;
        b.floorHeight = 3.0f;
        city::meshBuilding(b, i, mesh);
    }
    return mesh;
}

// `layers` horizontal squares of side `side` at heights 1, 2, ...: ground
// surfaces, drawn directly in order, each nearer the eye above than the last.
city::CityMesh fillLayers(uint32_t layers, float side) {
    city::CityMesh mesh;
    const float h = side * 0.5f;
    for (uint32_t i = 0; i < layers; ++i) {
        const float z = float(i + 1);
        const uint32_t base = uint32_t(mesh.vertices.size());
        for (glm::vec2 p : {glm::vec2(-h, -h), glm::vec2(h, -h), glm::vec2(h, h), glm::vec2(-h, h)})
            mesh.vertices.push_back({glm::vec3(p, z), glm::vec3(0, 0, 1), city::SurfaceClass::Street, false, city::kNoBuilding});
        for (uint32_t k : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.indices.push_back(base + k);
    }
    mesh.groundFirstIndex = 0;
    mesh.groundIndexCount = uint32_t(mesh.indices.size());
    mesh.boundsMin = glm::vec3(-h, -h, 0.0f);
    mesh.boundsMax = glm::vec3(h, h, float(layers) + 1.0f);
    return mesh;
}

double passMs(const render::FrameStats& s, const char* name) {
    for (const auto& p : s.passes)
        if (p.name == name) return p.ms;
    return 0.0;
}

struct Measured {
    double toneMs = 0, edgesMs = 0;
    render::FrameStats last;
};

// One renderer and target for both calibration scenes, and the progress over both.
struct Rig {
    vk::Context& ctx;
    const CalibrationOptions& o;  // frames at least 1
    render::OffscreenTarget target;
    render::Renderer renderer;
    int done = 0, total = 0;

    Rig(vk::Context& c, const CalibrationOptions& opt)
        : ctx(c), o(opt), target(c, opt.width, opt.height, opt.samples), renderer(c, target.formats()),
          total(2 * (opt.warmup + opt.frames)) {
        cli::configure(renderer, rateSwitches());
    }
    float aspect() const { return float(o.width) / float(o.height); }

    Measured measure(const city::CityMesh& mesh, const render::Camera& cam, const render::Style& style) {
        const auto scene = cli::makeSceneBuffers(ctx, mesh, {rateSwitches()});
        std::vector<double> tone, edges;
        Measured m;
        for (int k = 0; k < o.warmup + o.frames; ++k) {
            m.last = renderer.renderOffscreen(target, *scene, cam, style);
            if (o.progress) o.progress(++done, total);
            if (k < o.warmup) continue;
            tone.push_back(passMs(m.last, "tone"));
            edges.push_back(passMs(m.last, "edges"));
        }
        m.toneMs = summarize(tone).median;
        m.edgesMs = summarize(edges).median;
        return m;
    }
};

// Fill: the squares cover the view many times over.
void measureFill(Rig& rig, Calibration& c) {
    render::Style fillStyle = rig.o.style;
    fillStyle.edges.enabled = false;
    const float side = 1000.0f;
    city::CityMesh fill = fillLayers(c.fillLayers, side);
    render::Camera top;
    top.orthographic = true;
    top.up = glm::vec3(0, 1, 0);
    top.target = glm::vec3(0.0f);
    top.eye = glm::vec3(0.0f, 0.0f, float(c.fillLayers) + 100.0f);
    top.orthoHeight = side / (2.0f * std::max(rig.aspect(), 1.0f));
    render::fitClipPlanes(top, render::framingOfBox(fill.boundsMin, fill.boundsMax));
    Measured f = rig.measure(fill, top, fillStyle);
    const bool stats = !f.last.pipeline.empty();
    c.netOfFill = stats;
    c.pixels = stats ? vk::passCounts(f.last.pipeline, "tone").fragmentInvocations
                     : uint64_t(c.fillLayers) * rig.o.width * rig.o.height;
    c.fillMs = f.toneMs;
}

// Triangles and quads: the box grid with strokes on every edge.
void measureGrid(Rig& rig, Calibration& c) {
    render::Style gridStyle = rig.o.style;
    if (!gridStyle.edges.enabled) gridStyle.edges = render::loadStyle("panorama").edges;
    render::EdgeLodStyle& lod = gridStyle.edges.lod;
    lod.enabled = false;
    lod.fullPx = lod.middlePx = lod.fadePx = lod.maxDistance = lod.generalizeDistance = 0.0f;
    gridStyle.edges.hiddenEnabled = false;
    city::CityMesh grid = boxGrid(c.boxes);
    const uint64_t gridTriangles = grid.indices.size() / 3, gridEdges = grid.edges.size();
    render::Framing framing = render::framingOfBox(grid.boundsMin, grid.boundsMax);
    render::Camera cam = render::presetCamera(render::CameraPreset::Birdseye, framing, rig.aspect());
    Measured g = rig.measure(grid, cam, gridStyle);
    c.toneMs = g.toneMs;
    c.edgesMs = g.edgesMs;
    if (c.netOfFill) {  // pipeline statistics
        c.triangles = vk::passCounts(g.last.pipeline, "tone").inputAssemblyPrimitives;
        c.toneFragments = vk::passCounts(g.last.pipeline, "tone").fragmentInvocations;
        c.edgeFragments = vk::passCounts(g.last.pipeline, "edges").fragmentInvocations;
    } else {
        c.triangles = gridTriangles;
    }
    c.quads = g.last.gpuDriven ? g.last.cull.edgesDrawn : gridEdges;
}

// The rates from the measured times, net of the fill where it is known.
void computeRates(Calibration& c) {
    c.pixelsPerS = c.fillMs > 0 ? double(c.pixels) / (c.fillMs * 1e-3) : 0.0;
    auto net = [&](double ms, uint64_t fragments) {
        if (!c.netOfFill || c.pixelsPerS <= 0) return ms;
        return std::max(ms - double(fragments) / c.pixelsPerS * 1e3, 0.1 * ms);
    };
    const double triMs = net(c.toneMs, c.toneFragments), quadMs = net(c.edgesMs, c.edgeFragments);
    c.trianglesPerS = triMs > 0 ? double(c.triangles) / (triMs * 1e-3) : 0.0;
    c.quadsPerS = quadMs > 0 ? double(c.quads) / (quadMs * 1e-3) : 0.0;
}

}  // namespace

Calibration calibrate(vk::Context& ctx, const CalibrationOptions& o) {
    Calibration c;
    c.boxes = std::max(1u, o.boxes);
    c.fillLayers = std::max(1u, o.fillLayers);
    c.frames = std::max(1, o.frames);
    CalibrationOptions opt = o;
    opt.frames = c.frames;
    Rig rig(ctx, opt);
    measureFill(rig, c);
    measureGrid(rig, c);
    computeRates(c);
    c.device = runDeviceProbes(ctx, {o.width, o.height, o.samples, o.probeRepeats});
    return c;
}

double floorMs(const Calibration& c, uint64_t triangles, uint64_t quads, uint64_t pixels) {
    double s = 0;
    if (c.trianglesPerS > 0) s += double(triangles) / c.trianglesPerS;
    if (c.quadsPerS > 0) s += double(quads) / c.quadsPerS;
    if (c.pixelsPerS > 0) s += double(pixels) / c.pixelsPerS;
    return s * 1e3;
}

double deviceFloorMs(const Calibration& c, uint64_t triangles, uint64_t quads, uint64_t pixels) {
    return deviceFloorMs(c.device, triangles, quads, pixels);
}

nlohmann::json calibrationJson(const Calibration& c) {
    return {{"boxes", c.boxes},
            {"fill_layers", c.fillLayers},
            {"frames", c.frames},
            {"triangles", c.triangles},
            {"quads", c.quads},
            {"pixels", c.pixels},
            {"tone_fragments", c.toneFragments},
            {"edge_fragments", c.edgeFragments},
            {"tone_ms", c.toneMs},
            {"edges_ms", c.edgesMs},
            {"fill_ms", c.fillMs},
            {"triangles_per_s", c.trianglesPerS},
            {"quads_per_s", c.quadsPerS},
            {"pixels_per_s", c.pixelsPerS},
            {"net_of_fill", c.netOfFill},
            {"device_probes", deviceProbesJson(c.device)}};
}

}  // namespace vedute::bench
