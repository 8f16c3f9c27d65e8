// Tile bounding volumes: read, subdivided (implicit tiling) and turned into
// bounding spheres for the screen-space error.
#include "models/tileset_volume.hpp"

#include "models/geo_frame.hpp"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace vedute::models::tiles {

using json_checks::json;

BoundingVolume readBoundingVolume(const json_checks::Ctx& c, const json& j, const std::string& path) {
    if (!j.is_object()) c.fail(path, std::string("expected an object, got ") + j.type_name());
    BoundingVolume b;
    size_t n = 0;
    const char* key = nullptr;
    if (j.contains("box")) key = "box", n = 12, b.kind = BoundingVolume::Kind::Box;
    else if (j.contains("region")) key = "region", n = 6, b.kind = BoundingVolume::Kind::Region;
    else if (j.contains("sphere")) key = "sphere", n = 4, b.kind = BoundingVolume::Kind::Sphere;
    else return b;  // an extension's volume only: no sphere, the tile is always refined
    const std::string at = path + "/" + key;
    const json& a = j[key];
    if (!a.is_array() || a.size() != n) c.fail(at, "must be an array of " + std::to_string(n) + " numbers");
    for (size_t k = 0; k < n; ++k) {
        if (!a[k].is_number() || !std::isfinite(a[k].get<double>())) c.fail(at + "/" + std::to_string(k), "must be a finite number");
        b.v[k] = a[k].get<double>();
    }
    if (b.kind == BoundingVolume::Kind::Sphere && b.v[3] < 0.0) c.fail(at + "/3", "a sphere's radius must not be negative");
    return b;
}

BoundingVolume subdivide(const BoundingVolume& b, int cx, int cy, int cz, bool octree) {
    BoundingVolume out = b;
    const int bit[3] = {cx, cy, cz};
    if (b.kind == BoundingVolume::Kind::Box) {
        for (int axis = 0; axis < (octree ? 3 : 2); ++axis) {
            const double s = bit[axis] ? 0.5 : -0.5;
            for (int k = 0; k < 3; ++k) {
                const double half = b.v[3 + 3 * axis + k];
                out.v[k] += s * half;
                out.v[3 + 3 * axis + k] = 0.5 * half;
            }
        }
    } else if (b.kind == BoundingVolume::Kind::Region) {
        auto split = [&](int lo, int hi, int which) {
            const double mid = 0.5 * (b.v[size_t(lo)] + b.v[size_t(hi)]);
            (which ? out.v[size_t(lo)] : out.v[size_t(hi)]) = mid;
        };
        split(0, 2, cx);  // west/east
        split(1, 3, cy);  // south/north
        if (octree) split(4, 5, cz);
    }
    return out;
}

std::array<glm::dvec3, 8> boxCorners(const BoundingVolume& b, const glm::dmat4& m) {
    std::array<glm::dvec3, 8> corners;
    const glm::dvec3 c(b.v[0], b.v[1], b.v[2]), x(b.v[3], b.v[4], b.v[5]), y(b.v[6], b.v[7], b.v[8]),
        z(b.v[9], b.v[10], b.v[11]);
    for (int k = 0; k < 8; ++k)
        corners[size_t(k)] = glm::dvec3(m * glm::dvec4(c + (k & 1 ? x : -x) + (k & 2 ? y : -y) + (k & 4 ? z : -z), 1.0));
    return corners;
}

std::array<glm::dvec3, 50> regionPoints(const std::array<double, 12>& r) {
    std::array<glm::dvec3, 50> pts;
    size_t n = 0;
    for (int i = 0; i < 5; ++i)
        for (int k = 0; k < 5; ++k)
            for (int h = 0; h < 2; ++h) {
                const double lon = r[0] + (r[2] - r[0]) * i / 4.0, lat = r[1] + (r[3] - r[1]) * k / 4.0;
                pts[n++] = geodeticToEcef(glm::degrees(lat), glm::degrees(lon), h ? r[5] : r[4]);
            }
    return pts;
}

namespace {

// The sphere about the middle of a set of points holding them all.
template <class Points>
Sphere sphereOf(const Points& pts) {
    glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
    for (const glm::dvec3& p : pts) lo = glm::min(lo, p), hi = glm::max(hi, p);
    Sphere s{0.5 * (lo + hi), 0.0};
    for (const glm::dvec3& p : pts) s.radius = std::max(s.radius, glm::length(p - s.centre));
    return s;
}

// A region's points on a 5 x 5 grid of longitudes and latitudes at both
// heights: its bulge between the corners is held, within centimetres for
// city-sized tiles (the sphere is grown by the sagitta that is left).
Sphere regionSphere(const std::array<double, 12>& r) {
    Sphere s = sphereOf(regionPoints(r));
    const double span = std::max(std::abs(r[2] - r[0]), std::abs(r[3] - r[1])) / 4.0;  // radians between samples
    s.radius += kWgs84SemiMajorM * (1.0 - std::cos(0.5 * span)) + 1e-3;
    return s;
}

}  // namespace

Sphere boundingSphere(const BoundingVolume& b, const glm::dmat4& m) {
    auto at = [&](glm::dvec3 p) { return glm::dvec3(m * glm::dvec4(p, 1.0)); };
    switch (b.kind) {
    case BoundingVolume::Kind::Box: {
        Sphere s{at(glm::dvec3(b.v[0], b.v[1], b.v[2])), 0.0};
        for (const auto& p : boxCorners(b, m)) s.radius = std::max(s.radius, glm::length(p - s.centre));
        return s;
    }
    case BoundingVolume::Kind::Sphere: {
        // The radius through the transform's largest scale.
        const double scale = std::max({glm::length(glm::dvec3(m[0])), glm::length(glm::dvec3(m[1])),
                                       glm::length(glm::dvec3(m[2]))});
        return {at(glm::dvec3(b.v[0], b.v[1], b.v[2])), b.v[3] * scale};
    }
    case BoundingVolume::Kind::Region: return regionSphere(b.v);
    case BoundingVolume::Kind::None: break;
    }
    return {};
}

}  // namespace vedute::models::tiles
