// The option groups the apps share (vedute-capture, vedute-bench, the viewer
// to come): each declared once, with one help text, and read into a plain
// struct with the same one-line errors in every app. An app declares the
// groups it uses under its own --help sections, then reads them. The camera
// group is in camera_options.hpp, the culling and edge switches in
// render_switches.hpp.
#pragma once

#include "common/cli.hpp"

#include "city/generator.hpp"
#include "models/model.hpp"
#include "render/style.hpp"
#include "vk/context.hpp"

#include <cstdint>
#include <string>

namespace vedute::cli {

// The synthetic city's trees (--park-trees, --street-trees; also vedute-citygen's).
struct TreeOptions {
    float parkTreeDensity = city::GeneratorConfig{}.parkTreeDensity;      // trees per hectare of park (0: none)
    float streetTreeSpacing = city::GeneratorConfig{}.streetTreeSpacing;  // m along arterials (0: none)
};
void addTreeOptions(Parser& p);
TreeOptions readTreeOptions(const Parser& p);

// What to draw: a synthetic city (--buildings, --seed, the trees) or a model
// file (--model, read with --lod and --up).
struct CityOptions {
    uint64_t buildings = 5000;  // read only where the app declares --buildings
    uint64_t seed = 1;
    std::string model;          // empty: the synthetic city
    models::LoadOptions load;
    TreeOptions trees;
};
// --buildings N: the one synthetic city's size (vedute-bench sweeps --sizes instead).
void addBuildingsOption(Parser& p);
// --seed S, --park-trees N, --street-trees M, --model FILE, --lod N, --max-sse PX, --up y|z|X,Y,Z.
// A tileset is loaded by level (LoadOptions::tileLod) unless --max-sse is 0
// or culling is not GPU-driven (--no-cull, --cpu-cull).
void addCityOptions(Parser& p);
CityOptions readCityOptions(const Parser& p);
// --max-sse (the default where the app does not declare it): FrameSettings::maxScreenSpaceError.
float maxScreenSpaceError(const Parser& p);

// --width PX, --height PX, --msaa N: the defaults are the app's.
struct ImageOptions {
    uint32_t width = 1920, height = 1080;
    uint32_t msaa = 4;
    float aspect() const { return float(width) / float(height); }
};
// maxSide: the largest --width and --height (an app that renders in tiles takes more).
void addImageOptions(Parser& p, const ImageOptions& defaults, uint32_t maxSide = 16384);
ImageOptions readImageOptions(const Parser& p, uint32_t maxSide = 16384);

// --style NAME|FILE.
void addStyleOption(Parser& p);
// The style, with its stroke textures checked readable: a missing texture
// fails now, before the city is generated, not after.
render::Style readStyle(const Parser& p);

// --device, --validate, --list-devices, --quiet.
struct DeviceOptions {
    std::string device;  // empty: $VEDUTE_DEVICE, else the best
    bool validate = false, listDevices = false, quiet = false;
    uint64_t memoryBudgetMiB = 0;  // --device-memory (0: no limit of ours)
    uint32_t loseDeviceAtWait = 0;  // $VEDUTE_SIMULATE_DEVICE_LOST (tests)
};
void addDeviceOptions(Parser& p);
DeviceOptions readDeviceOptions(const Parser& p);
vk::ContextOptions contextOptions(const DeviceOptions& d);
// Prints one line per Vulkan device (exit code 0); throws kExitNoDevice when there is none.
int listDevices();

}  // namespace vedute::cli
