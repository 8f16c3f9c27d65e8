#include "cluster_cones.hpp"

#include "object_clusters.hpp"

#include "city/mesh.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace vedute::render {

namespace {

// A face's normal from its corners (a model's vertex normals may be smoothed).
glm::vec3 faceNormal(const city::CityMesh& mesh, const ObjectCut& cut, uint32_t k) {
    const glm::vec3 a = mesh.vertices[cut.index(mesh.indices, k)].pos;
    const glm::vec3 b = mesh.vertices[cut.index(mesh.indices, k + 1)].pos;
    const glm::vec3 c = mesh.vertices[cut.index(mesh.indices, k + 2)].pos;
    const glm::vec3 n = glm::cross(b - a, c - a);
    return glm::length(n) > 0.0f ? glm::normalize(n) : glm::vec3(0.0f);
}

NormalCone coneOf(const city::CityMesh& mesh, const ObjectCut& cut, uint32_t first, uint32_t count) {
    NormalCone c;
    glm::vec3 sum(0.0f), lo(1e30f), hi(-1e30f);
    for (uint32_t k = first; k + 2 < first + count; k += 3) {
        sum += faceNormal(mesh, cut, k);
        for (uint32_t v = 0; v < 3; ++v) {
            const glm::vec3 p = mesh.vertices[cut.index(mesh.indices, k + v)].pos;
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
    }
    c.firstIndex = first;
    c.triangles = count / 3;
    if (glm::length(sum) > 1e-6f) c.axis = glm::normalize(sum);
    for (uint32_t k = first; k + 2 < first + count; k += 3) {
        const glm::vec3 n = faceNormal(mesh, cut, k);
        const float d = glm::length(n) > 0.0f ? glm::dot(n, c.axis) : -1.0f;  // degenerate: counts as the widest
        c.halfAngle = std::max(c.halfAngle, std::acos(std::clamp(d, -1.0f, 1.0f)));
    }
    c.centre = (lo + hi) * 0.5f;
    c.radius = glm::length(hi - lo) * 0.5f;
    return c;
}

}  // namespace

std::vector<NormalCone> recordCones(const city::CityMesh& mesh, const ObjectCut& cut) {
    std::vector<NormalCone> out;
    for (const ObjectPart& p : cut.parts)
        if (p.indexCount > 0) out.push_back(coneOf(mesh, cut, p.firstIndex, p.indexCount));
    for (uint32_t o = 0; o < mesh.buildings.size(); ++o) {
        const city::BuildingRange& b = mesh.buildings[o];
        if (!cut.isSplit(o) && !b.generalized && b.indexCount > 0) out.push_back(coneOf(mesh, cut, b.firstIndex, b.indexCount));
    }
    return out;
}

bool coneFacesAway(const NormalCone& cone, glm::vec3 eye) {
    if (cone.halfAngle >= 1.5707963f) return false;
    const glm::vec3 d = cone.centre - eye;
    return glm::dot(d, cone.axis) >= std::sin(cone.halfAngle) * glm::length(d) + cone.radius;
}

ConeSurvey surveyCones(const city::CityMesh& mesh, const std::vector<NormalCone>& cones, uint32_t eyes) {
    ConeSurvey s;
    s.records = uint32_t(cones.size());
    if (cones.empty()) return s;
    std::vector<float> angles;
    double total = 0.0, narrow = 0.0;
    for (const NormalCone& c : cones) {
        angles.push_back(c.halfAngle * 57.29578f);
        total += c.triangles;
        if (c.halfAngle < 1.5707963f) narrow += c.triangles;
    }
    std::nth_element(angles.begin(), angles.begin() + angles.size() / 2, angles.end());
    s.medianHalfAngleDeg = angles[angles.size() / 2];
    s.narrowTriangleShare = narrow / std::max(total, 1.0);
    uint32_t seed = 1;  // a fixed sequence: the same survey every run
    const auto next = [&seed] { seed = seed * 1664525u + 1013904223u; return float(seed >> 8) / float(1u << 24); };
    for (const float height : {2.0f, 300.0f}) {
        double culled = 0.0;
        for (uint32_t e = 0; e < eyes; ++e) {
            const glm::vec3 lo = mesh.boundsMin, hi = mesh.boundsMax;
            const glm::vec3 eye(lo.x + next() * (hi.x - lo.x), lo.y + next() * (hi.y - lo.y), lo.z + height);
            for (const NormalCone& c : cones)
                if (coneFacesAway(c, eye)) culled += c.triangles;
        }
        (height < 10.0f ? s.streetCulledShare : s.aboveCulledShare) = culled / (total * std::max(eyes, 1u));
    }
    return s;
}

}  // namespace vedute::render
