// Colour hints from glTF materials: each primitive's baseColorFactor as an
// entry of CityMesh::hintColors (MeshVertex::hint), which the tone pass
// blends into the style's tones. Textures are never read.
// Internal to engine/models.
#pragma once

#include <tiny_gltf.h>

#include <glm/vec3.hpp>

#include <cstdint>
#include <map>
#include <vector>

namespace vedute::models::gltf {

class MaterialHints {
public:
    // New colours are appended to `table` (the mesh's hintColors).
    MaterialHints(const tinygltf::Model& m, std::vector<glm::vec3>& table) : m_(m), table_(table) {}

    // The hint of material `material` (0: none), computed once per material.
    uint8_t of(int material);

private:
    const tinygltf::Model& m_;
    std::vector<glm::vec3>& table_;
    std::map<int, uint8_t> hints_;  // material index -> MeshVertex::hint
};

}  // namespace vedute::models::gltf
