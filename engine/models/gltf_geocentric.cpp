#include "models/gltf_geocentric.hpp"

#include <cmath>
#include <limits>

namespace vedute::models::gltf {

namespace {

struct Bounds {
    glm::dvec3 lo{std::numeric_limits<double>::infinity()};
    glm::dvec3 hi{-std::numeric_limits<double>::infinity()};
    bool finite() const { return std::isfinite(lo.x + lo.y + lo.z + hi.x + hi.y + hi.z); }
};

// The bounds of every drawn position, each instance's transform followed by `after`.
Bounds instanceBounds(Meshes& meshes, const std::vector<Instance>& inst, const glm::dmat4& after) {
    Bounds b;
    for (const auto& in : inst) {
        const glm::dmat4 m = after * in.world;
        for (const auto& pd : meshes.get(in.mesh).prims)
            for (uint32_t v : pd.tris) {
                const glm::dvec3 w(m * glm::dvec4(glm::dvec3((*pd.pos)[v]), 1.0));
                b.lo = glm::min(b.lo, w);
                b.hi = glm::max(b.hi, w);
            }
    }
    return b;
}

}  // namespace

GeoFrame placeGeocentric(const LoadOptions& opts, Meshes& meshes, std::vector<Instance>& inst) {
    if (opts.zUp || opts.up) return {};
    const Bounds ecef = instanceBounds(meshes, inst, glm::dmat4(1.0));
    // Not finite: left to modelOrigin, which names the cause.
    if (!ecef.finite() || !looksGeocentric((ecef.lo + ecef.hi) * 0.5)) return {};
    // The frame at the centre says which way is up; the model's foot in
    // it (footprint centre, bottom) is the origin of the frame it is placed in.
    const GeoFrame atCentre = enuFrameAt((ecef.lo + ecef.hi) * 0.5);
    const Bounds enu = instanceBounds(meshes, inst, atCentre.ecefToLocal);
    const glm::dvec3 foot((enu.lo.x + enu.hi.x) * 0.5, (enu.lo.y + enu.hi.y) * 0.5, enu.lo.z);
    const GeoFrame frame = enuFrameAt(glm::dvec3(atCentre.localToEcef * glm::dvec4(foot, 1.0)));
    // A rigid motion: windings and flips stay as they were.
    for (auto& in : inst) in.world = frame.ecefToLocal * in.world;
    return frame;
}

}  // namespace vedute::models::gltf
