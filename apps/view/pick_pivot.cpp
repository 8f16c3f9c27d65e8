#include "pick_pivot.hpp"

#include <glm/geometric.hpp>

#include <algorithm>

namespace vedute::view {

void PickPivot::update(const render::PickHit& hit, glm::dvec3 origin) {
    if (hit.point) last_ = Point{hit.pixel, *hit.point + origin};
    else last_.reset();  // sky: nothing to hold on to
}

std::optional<glm::dvec3> PickPivot::at(glm::uvec2 pixel, const render::Ray& ray, double minScale) const {
    if (!last_ || last_->pixel != pixel) return std::nullopt;
    const glm::dvec3 v = last_->world - ray.origin;
    const double along = glm::dot(v, ray.dir);
    if (!(along > 0.0) && minScale <= 0.0) return std::nullopt;
    const double off = glm::length(v - ray.dir * along);
    if (off > kTolerance * std::max(along, minScale)) return std::nullopt;
    return last_->world;
}

}  // namespace vedute::view
