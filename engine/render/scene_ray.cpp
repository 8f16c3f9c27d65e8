#include "render/scene_ray.hpp"

#include <glm/common.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace vedute::render {

std::vector<Box> objectBoxes(const city::CityMesh& mesh) {
    std::vector<Box> boxes;
    boxes.reserve(mesh.buildings.size());
    for (const city::BuildingRange& b : mesh.buildings) {
        if (b.generalized || b.trees || b.indexCount == 0) continue;
        Box box{glm::vec3(std::numeric_limits<float>::max()), glm::vec3(std::numeric_limits<float>::lowest())};
        for (uint32_t i = b.firstIndex; i < b.firstIndex + b.indexCount; ++i) {
            const glm::vec3& p = mesh.vertices[mesh.indices[i]].pos;
            box.min = glm::min(box.min, p);
            box.max = glm::max(box.max, p);
        }
        boxes.push_back(box);
    }
    return boxes;
}

std::optional<double> hitBox(const Ray& r, const Box& b) {
    double t0 = 0.0, t1 = std::numeric_limits<double>::max();
    for (int a = 0; a < 3; ++a) {
        const double lo = b.min[a], hi = b.max[a];
        if (std::abs(r.dir[a]) < 1e-300) {
            if (r.origin[a] < lo || r.origin[a] > hi) return std::nullopt;
            continue;
        }
        double ta = (lo - r.origin[a]) / r.dir[a], tb = (hi - r.origin[a]) / r.dir[a];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        if (t0 > t1) return std::nullopt;
    }
    return t0;
}

std::optional<double> hitPlane(const Ray& r, double height) {
    if (std::abs(r.dir.z) < 1e-12) return std::nullopt;
    const double t = (height - r.origin.z) / r.dir.z;
    if (t < 0.0) return std::nullopt;
    return t;
}

glm::dvec3 pointUnderRay(const Ray& r, const std::vector<Box>& boxes, double groundHeight, double fallback) {
    std::optional<double> best;
    for (const Box& b : boxes)
        if (auto t = hitBox(r, b); t && (!best || *t < *best)) best = t;
    if (auto g = hitPlane(r, groundHeight); g && (!best || *g < *best)) best = g;
    return r.at(best ? *best : fallback);
}

}  // namespace vedute::render
