#include "common/app_options.hpp"

#include "city/generator.hpp"
#include "core/error.hpp"
#include "render/style_file.hpp"
#include "render/tile_selection.hpp"
#include "render/stroke_atlas.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>

namespace vedute::cli {

void addBuildingsOption(Parser& p) {
    p.option("buildings", "N", std::to_string(CityOptions{}.buildings), "number of buildings of the synthetic city (1..16000000)");
}

namespace {
std::string numberText(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}
}  // namespace

void addTreeOptions(Parser& p) {
    const TreeOptions d;
    p.option("park-trees", "N", numberText(d.parkTreeDensity),
             "trees per hectare of park in the synthetic city (0: none, at most " +
                 numberText(city::kMaxParkTreeDensity) + ")");
    p.option("street-trees", "M", numberText(d.streetTreeSpacing),
             "metres between the trees along the synthetic city's arterials (0: none, else " +
                 numberText(city::kMinStreetTreeSpacing) + ".." + numberText(city::kMaxStreetTreeSpacing) + ")");
}

TreeOptions readTreeOptions(const Parser& p) {
    TreeOptions t;
    t.parkTreeDensity = float(p.real("park-trees", 0.0, city::kMaxParkTreeDensity));
    t.streetTreeSpacing = float(p.real("street-trees", 0.0, city::kMaxStreetTreeSpacing));
    if (t.streetTreeSpacing != 0.0f && t.streetTreeSpacing < city::kMinStreetTreeSpacing)
        throw Error("--street-trees: must be 0 (no street trees) or between " + numberText(city::kMinStreetTreeSpacing) +
                    " and " + numberText(city::kMaxStreetTreeSpacing) + " (got " + p.str("street-trees") + ")");
    return t;
}

void addCityOptions(Parser& p) {
    p.option("seed", "S", "1", "seed of the synthetic city (same seed, same city)");
    addTreeOptions(p);
    p.option("model", "FILE", "",
             "a real model instead of the synthetic city: .gltf/.glb, CityJSON (.json, .jsonl), OSM (.osm),\n"
             "                            a 3D Tiles tileset (tileset.json) or a b3dm/i3dm tile");
    p.flag("guess-edges", "glTF: guess the edges from crease angles, not from the file's CESIUM_primitive_outline or "
                          "EXT_mesh_primitive_edge_visibility");
    p.option("lod", "N", "", "CityJSON level of detail to use (default: the highest present)");
    p.option("max-sse", "PX", numberText(render::kDefaultMaxScreenSpaceError),
             "3D Tiles tilesets: load every level and refine a tile while its screen-space error exceeds PX\n"
             "                            pixels (0: load only the finest level, as without level of detail)");
    p.option("up", "y|z|X,Y,Z", "", "the model's up axis or, for glTF, its up direction as a vector (default: glTF Y, "
             "CityJSON/OSM Z; an earth-centred glTF is placed upright at its location unless --up is given)");
}

namespace {
// "X,Y,Z": three finite numbers, not all zero; nullopt otherwise.
std::optional<glm::dvec3> upVector(const std::string& text) {
    glm::dvec3 v;
    const char* s = text.c_str();
    for (int k = 0; k < 3; ++k) {
        char* end = nullptr;
        v[k] = std::strtod(s, &end);
        if (end == s || !std::isfinite(v[k]) || *end != (k < 2 ? ',' : '\0')) return std::nullopt;
        s = end + 1;
    }
    if (v == glm::dvec3(0.0)) return std::nullopt;
    return v;
}

models::LoadOptions readLoadOptions(const Parser& p) {
    models::LoadOptions o;
    o.guessEdges = p.isSet("guess-edges");
    if (p.given("lod")) o.lod = int(p.integer("lod", 0, 4));
    if (p.given("up")) {
        const std::string up = p.str("up");
        if (up == "y" || up == "z") {
            o.zUp = up == "z";
        } else {
            o.up = upVector(up);
            if (!o.up) throw Error("--up: must be y, z or a non-zero vector X,Y,Z of finite numbers (got " + up + ")");
        }
    }
    return o;
}
}  // namespace

float maxScreenSpaceError(const Parser& p) {
    if (!p.declares("max-sse")) return render::kDefaultMaxScreenSpaceError;
    return float(p.real("max-sse", 0.0, 10000.0));
}

CityOptions readCityOptions(const Parser& p) {
    CityOptions o;
    if (p.declares("buildings")) o.buildings = uint64_t(p.integer("buildings", 1, int64_t(city::kMaxBuildings)));
    o.seed = uint64_t(p.integer("seed", 0, INT64_MAX));
    o.trees = readTreeOptions(p);
    o.model = p.str("model");
    o.load = readLoadOptions(p);
    // Levels are selected by the GPU-driven cull pass: the direct and host-culling baselines draw the finest only.
    const bool gpuCulled = !(p.declares("no-cull") && (p.isSet("no-cull") || p.isSet("cpu-cull")));
    o.load.tileLod = maxScreenSpaceError(p) > 0.0f && gpuCulled;
    return o;
}

void addImageOptions(Parser& p, const ImageOptions& d, uint32_t maxSide) {
    const std::string range = " (1.." + std::to_string(maxSide) + ")";
    p.option("width", "PX", std::to_string(d.width), "image width in pixels" + range);
    p.option("height", "PX", std::to_string(d.height), "image height in pixels" + range);
    p.option("msaa", "N", std::to_string(d.msaa), "multisample anti-aliasing samples: 1, 2, 4 or 8");
}

ImageOptions readImageOptions(const Parser& p, uint32_t maxSide) {
    ImageOptions o;
    o.width = uint32_t(p.integer("width", 1, maxSide));
    o.height = uint32_t(p.integer("height", 1, maxSide));
    const int64_t msaa = p.integer("msaa", 1, 8);
    if (msaa != 1 && msaa != 2 && msaa != 4 && msaa != 8)
        throw Error("--msaa: must be 1, 2, 4 or 8 (got " + std::to_string(msaa) + ")");
    o.msaa = uint32_t(msaa);
    return o;
}

void addStyleOption(Parser& p) {
    p.option("style", "NAME|FILE", render::kDefaultStyle, "built-in style name or a style JSON file (see styles/)");
}

render::Style readStyle(const Parser& p) {
    render::Style style = render::loadStyle(p.str("style"));
    if (style.edges.enabled) (void)render::strokeSetFor(style.edges);  // stroke files readable, with alpha
    return style;
}

void addDeviceOptions(Parser& p) {
    p.option("device", "INDEX|NAME", "",
             "Vulkan device by index or name substring (default: $VEDUTE_DEVICE, else the best)");
    p.flag("validate", "enable the Khronos validation layer; validation errors fail the run");
    p.option("device-memory", "MIB", "", "allocate at most MIB of device memory (to try what does not fit)");
    p.flag("list-devices", "list Vulkan devices and exit");
    p.flag("quiet", "print nothing but errors and the output asked for");
}

namespace {

// $VEDUTE_SIMULATE_DEVICE_LOST=N: the device reads as lost from the N-th
// fence wait on. For the tests of the lost-device path; not an option,
// since no user wants it.
uint32_t simulatedDeviceLoss() {
    const char* v = std::getenv("VEDUTE_SIMULATE_DEVICE_LOST");
    if (!v || !*v) return 0;
    char* end = nullptr;
    unsigned long n = std::strtoul(v, &end, 10);
    if (*end != '\0' || n == 0 || n > 1000000)
        throw Error(std::string("VEDUTE_SIMULATE_DEVICE_LOST: '") + v + "' is not a wait number from 1 to 1000000");
    return uint32_t(n);
}

}  // namespace

DeviceOptions readDeviceOptions(const Parser& p) {
    DeviceOptions d;
    d.device = p.str("device");
    d.validate = p.isSet("validate");
    if (p.given("device-memory")) d.memoryBudgetMiB = uint64_t(p.integer("device-memory", 1, int64_t(1) << 30));
    d.listDevices = p.isSet("list-devices");
    d.quiet = p.isSet("quiet");
    d.loseDeviceAtWait = simulatedDeviceLoss();
    return d;
}

vk::ContextOptions contextOptions(const DeviceOptions& d) {
    vk::ContextOptions co;
    co.validate = d.validate;
    co.device = d.device;
    co.quiet = d.quiet;
    co.memoryBudget = d.memoryBudgetMiB << 20;
    co.loseDeviceAtWait = d.loseDeviceAtWait;
    return co;
}

int listDevices() {
    auto devs = vk::Context::listDevices();
    if (devs.empty()) throw Error("no Vulkan device: install mesa-vulkan-drivers for CPU rendering", kExitNoDevice);
    for (const auto& d : devs)
        std::printf("%u: %s (%s, Vulkan %u.%u)%s%s\n", d.index, d.name.c_str(), vk::deviceTypeName(d.type),
                    VK_API_VERSION_MAJOR(d.apiVersion), VK_API_VERSION_MINOR(d.apiVersion),
                    d.usable ? "" : " — not usable: ", d.whyNot.c_str());
    return 0;
}

}  // namespace vedute::cli
