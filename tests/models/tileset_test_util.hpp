// Helpers of the 3D Tiles tests: which content file each object came from,
// and bounding boxes per content.
#pragma once

#include "models/model.hpp"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <cmath>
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

// Triangle area whose normal lies within `deg` of +-Z or of the horizontal
// plane (roofs and walls), added to `upright`, and all of it to `all`.
inline void addUprightArea(const vedute::city::CityMesh& mesh, double deg, double& upright, double& all) {
    const double c = std::cos(deg * M_PI / 180.0), s = std::sin(deg * M_PI / 180.0);
    for (size_t k = 0; k + 2 < mesh.indices.size(); k += 3) {
        const glm::dvec3 a(mesh.vertices[mesh.indices[k]].pos), b(mesh.vertices[mesh.indices[k + 1]].pos),
            d(mesh.vertices[mesh.indices[k + 2]].pos);
        const glm::dvec3 n = glm::cross(b - a, d - a);
        const double area = glm::length(n) / 2;
        if (area <= 0) continue;
        const double z = std::abs(n.z) / (2 * area);
        all += area;
        if (z >= c || z <= s) upright += area;
    }
}

// Its share of the model's triangle area.
inline double uprightShare(const LoadedModel& m, double deg) {
    double upright = 0.0, all = 0.0;
    addUprightArea(m.mesh, deg, upright, all);
    return all > 0 ? upright / all : 0.0;
}

inline size_t warningsMentioning(const LoadedModel& m, const std::string& text) {
    size_t n = 0;
    for (const auto& w : m.warnings) n += w.find(text) != std::string::npos;
    return n;
}

}  // namespace tileset_test
