// The glTF scene walked into mesh instances: the node graph checked (children
// exist, no cycles, one parent at most), node transforms accumulated in
// double, EXT_mesh_gpu_instancing expanded, each instance named after its
// node, else its mesh, else "node N". Internal to engine/models.
#pragma once

#include "models/gltf_accessors.hpp"
#include "models/gltf_common.hpp"

#include <tiny_gltf.h>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace vedute::models::gltf {

struct Instance {
    glm::dmat4 world;   // file coordinates to output (Z-up, RTC applied)
    bool flip = false;  // negative determinant: reverse the winding
    int node = -1, mesh = -1;
    std::string name;
};

// A file position of an instance in the output frame.
inline glm::dvec3 toOutput(const Instance& in, glm::vec3 p) {
    return glm::dvec3(in.world * glm::dvec4(glm::dvec3(p), 1.0));
}

// Children must exist; no cycles; a node has one parent at most.
void checkNodeGraph(const Ctx& c, const tinygltf::Model& m);

// The nodes the walk starts from: the default scene's, else every scene's,
// else every parentless node; each checked to exist. `where` names their list.
std::vector<int> sceneRoots(const Ctx& c, const tinygltf::Model& m, std::string& where);

// The triangles the instances draw, charged as each node is reached and
// checked against `limit` before its instances are made: a mesh instanced a
// million times fails at once, not after a million transforms.
struct TriangleBudget {
    std::function<uint64_t(int mesh)> meshTriangles;  // an existing mesh's triangles
    uint64_t limit = 0;
    uint64_t total = 0;  // of the instances collected
};

// Every mesh instance under `roots` (each node once), `frame` applied on
// top; with no scenes and no nodes, every mesh once. Fails ("too large")
// when they would draw more than budget.limit triangles.
std::vector<Instance> collectInstances(const Ctx& c, const tinygltf::Model& m, const Accessors& acc,
                                       const std::vector<int>& roots, const glm::dmat4& frame,
                                       TriangleBudget& budget);

}  // namespace vedute::models::gltf
