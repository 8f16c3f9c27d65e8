// Rays through the image and where they meet the scene: the point under the
// cursor that the viewer's camera orbits, zooms toward and pans with. The
// scene is its objects' bounding boxes over a ground plane (exact for box
// buildings, the box top for pitched roofs), on the host, in double precision.
#pragma once

#include "city/mesh.hpp"

#include <glm/vec3.hpp>

#include <optional>
#include <vector>

namespace vedute::render {

struct Ray {
    glm::dvec3 origin{0.0};
    glm::dvec3 dir{0.0, 0.0, -1.0};  // unit length
    glm::dvec3 at(double t) const { return origin + dir * t; }
};

struct Box {
    glm::vec3 min{0.0f}, max{0.0f};
};

// One box per drawn object of the mesh (generalized stand-ins and tree
// groups left out: they are not what the cursor points at up close).
std::vector<Box> objectBoxes(const city::CityMesh& mesh);

// The ray's distance to the box (0 when it starts inside), nullopt on a miss.
std::optional<double> hitBox(const Ray& r, const Box& b);
// The ray's distance to the horizontal plane z = height, nullopt when it
// does not go toward it.
std::optional<double> hitPlane(const Ray& r, double height);

// Where a ray (in the boxes' coordinates) first meets the scene: the
// nearest box, else the ground plane, else the point `fallback` metres along it.
glm::dvec3 pointUnderRay(const Ray& r, const std::vector<Box>& boxes, double groundHeight, double fallback);

}  // namespace vedute::render
