// 3D Tiles features in glTF: EXT_mesh_features attribute feature IDs (one
// feature per building) split a primitive into one object per feature,
// named from its EXT_structural_metadata property table's id-like string
// property when it has one. Internal to engine/models.
#pragma once

#include "models/gltf_accessors.hpp"
#include "models/gltf_meshes.hpp"

#include <tiny_gltf.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace vedute::models::gltf {

// The first feature ID set of `prim` given by a vertex attribute, as one
// feature per triangle of `tris` (kNoFeature for null or unusable IDs);
// false, and nothing set, when the primitive has none.
bool readFeatureIds(const Accessors& acc, const tinygltf::Model& m, const tinygltf::Primitive& prim,
                    const std::string& where, size_t vertexCount, const std::vector<uint32_t>& tris,
                    std::vector<uint32_t>& features, int& propertyTable);

// A triangle of a mesh: its feature, primitive and index in the primitive.
struct TriRef {
    uint32_t feature;
    uint32_t prim;
    uint32_t tri;
};

// Every triangle of `md` in primitive order, grouped by feature ID (stable)
// when the mesh has feature IDs: each run of one feature is one object.
void triangleRefs(const MeshData& md, std::vector<TriRef>& refs);

// A string property of an EXT_structural_metadata property table, checked, read on demand.
struct StringTable {
    const uint8_t* values = nullptr;
    const uint8_t* offsets = nullptr;
    uint64_t valuesLen = 0, count = 0;
    int offsetSize = 0;
    std::string get(uint64_t i) const;  // empty when out of range or unreadable
};

class PropertyTables {
public:
    PropertyTables(const tinygltf::Model& m, const Accessors& acc) : m_(m), acc_(acc) {}

    // Names of the features of property table `table` (see the .cpp).
    const StringTable& names(int table);

    // The object name of a feature of a mesh instance named `instance`.
    std::string featureName(const std::string& instance, const PrimData& pd, uint32_t feature);

private:
    const tinygltf::Model& m_;
    const Accessors& acc_;
    std::map<int, StringTable> tables_;
};

// 3D Tiles 1.0 batch ids (b3dm/i3dm content, LoadOptions::batchIdObjects):
// each primitive without EXT_mesh_features but with a _BATCHID (or BATCHID)
// vertex attribute gets a feature ID set by that attribute (as
// _FEATURE_ID_n, n unused), so it is split like 3D Tiles 1.1 features.
// Returns how many primitives got one.
size_t batchIdsAsFeatureIds(tinygltf::Model& m);

}  // namespace vedute::models::gltf
