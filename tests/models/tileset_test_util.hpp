// Helpers of the 3D Tiles tests: which content file each object came from,
// and bounding boxes per content.
#pragma once

#include "models/model.hpp"

#include <glm/common.hpp>
#include <glm/vec3.hpp>

#include <filesystem>
#include <limits>
#include <map>
#include <string>

namespace tileset_test {

using vedute::models::LoadedModel;

// The file name (no folder) of the content object k was loaded from.
inline std::string contentOf(const LoadedModel& m, size_t object) {
    return std::filesystem::path(std::string(m.attributes.find(object, "3D Tiles content"))).filename().string();
}

struct Box {
    glm::dvec3 lo{std::numeric_limits<double>::max()}, hi{-std::numeric_limits<double>::max()};
    void add(glm::dvec3 p) { lo = glm::min(lo, p), hi = glm::max(hi, p); }
    glm::dvec3 centre() const { return (lo + hi) * 0.5; }
};

// Per content file: the bounding box of its vertices (output frame, origin added).
inline std::map<std::string, Box> contentBoxes(const LoadedModel& m) {
    std::map<std::string, Box> out;
    for (const auto& v : m.mesh.vertices)
        if (v.building != vedute::city::kNoBuilding) out[contentOf(m, v.building)].add(m.origin + glm::dvec3(v.pos));
    return out;
}

inline size_t warningsMentioning(const LoadedModel& m, const std::string& text) {
    size_t n = 0;
    for (const auto& w : m.warnings) n += w.find(text) != std::string::npos;
    return n;
}

}  // namespace tileset_test
