#include "object_info.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace vedute::view {

namespace {

std::string metres(float v) {
    char s[32];
    std::snprintf(s, sizeof s, "%.1f m", double(v));
    return s;
}

void buildingRows(const cli::BuildingFacts& b, ui::ObjectInfo& out) {
    const int floors = b.floorHeight > 0.0f ? int(std::lround(b.height / b.floorHeight)) : 0;
    char pitch[32];
    std::snprintf(pitch, sizeof pitch, "%.0f deg", double(b.roofPitchDeg));
    out.rows = {{"height", metres(b.height)},
                {"floors", std::to_string(floors)},
                {"storey height", metres(b.floorHeight)},
                {"roof", city::roofStyleName(b.roof)},
                {"roof pitch", pitch},
                {"patch", std::to_string(b.patch)},
                {"landmark", b.landmark ? "yes" : "no"}};
}

ui::ObjectInfo describeStreamed(const cli::LoadedScene& scene, uint32_t object, const stream::TileStreamer& streamer) {
    ui::ObjectInfo out;
    out.title = "object " + std::to_string(object);
    const std::optional<stream::StreamedObject> o = streamer.object(object);
    if (!o) return out;
    out.rows = {{"id", o->name}, {"tile", o->tileName}, {"in tile", std::to_string(o->index)}, {"format", scene.format}};
    if (scene.geoFrame.geocentric) out.rows.emplace_back("placed", scene.geoFrame.describe());
    for (const models::ObjectAttributes::Entry& e : o->attributes) out.rows.emplace_back(std::string(e.key), std::string(e.value));
    return out;
}

}  // namespace

ui::ObjectInfo describeObject(const cli::LoadedScene& scene, uint32_t object, const stream::TileStreamer* streamer) {
    if (streamer) return describeStreamed(scene, object, *streamer);
    ui::ObjectInfo out;
    out.title = "object " + std::to_string(object);
    if (object >= scene.mesh.buildings.size()) return out;
    const city::BuildingRange& r = scene.mesh.buildings[object];
    const std::string patch = r.patch == city::kNoPatch ? "none" : std::to_string(r.patch);
    if (r.trees) {
        out.title = "trees of patch " + patch + " (object " + std::to_string(object) + ")";
        out.rows = {{"patch", patch}};
    } else if (r.generalized) {
        out.title = "stand-in of patch " + patch + " (object " + std::to_string(object) + ")";
        out.rows = {{"patch", patch}, {"drawn", "instead of the patch's buildings, far away"}};
    } else if (scene.isModel) {
        out.rows = {{"id", object < scene.objectNames.size() ? scene.objectNames[object] : ""},
                    {"format", scene.format}};
        if (scene.geoFrame.geocentric) out.rows.emplace_back("placed", scene.geoFrame.describe());
        for (const models::ObjectAttributes::Entry& e : scene.attributes.of(object))
            out.rows.emplace_back(std::string(e.key), std::string(e.value));
    } else if (object < scene.buildings.size()) {
        out.title = "building " + std::to_string(object);
        buildingRows(scene.buildings[object], out);
    }
    return out;
}

}  // namespace vedute::view
