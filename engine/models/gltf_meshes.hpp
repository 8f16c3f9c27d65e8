// glTF meshes decoded once each into triangle lists: primitive modes
// (TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN; points, lines and unknown modes
// counted and skipped), POSITION and indices through Accessors, the colour
// hint of each primitive's material and its EXT_mesh_features feature IDs.
// Internal to engine/models.
#pragma once

#include "models/gltf_accessors.hpp"
#include "models/gltf_common.hpp"
#include "models/gltf_materials.hpp"
#include "models/gltf_outline.hpp"

#include <tiny_gltf.h>

#include <glm/vec3.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace vedute::models::gltf {

struct PrimData {
    const std::vector<glm::vec3>* pos = nullptr;
    std::vector<uint32_t> tris;      // 3 position indices per triangle
    std::vector<uint32_t> features;  // per triangle (empty: no feature IDs)
    int propertyTable = -1;          // EXT_structural_metadata table of the feature IDs
    uint8_t hint = 0;                // colour hint (CityMesh::hintColors), 0: none
    FileEdges fileEdges;             // the edges the file names (gltf_outline), if any
    // Per triangle, Vedute's own _VEDUTE_SURFACE attribute (gltf_export.hpp:
    // city::SurfaceClass, landmark in bit 7) of its first vertex; empty when
    // the primitive has none (or an unusable one): classes are guessed.
    std::vector<uint8_t> surfaces;
};

struct MeshData {
    std::vector<PrimData> prims;
    uint64_t triangles = 0;
    bool hasFeatures = false;
};

// Primitives skipped so far, for warnings.
struct SkippedPrimitives {
    uint64_t pointLine = 0, noPosition = 0, unknownMode = 0;
    uint64_t tooFewVertices = 0;  // triangle primitives with fewer than 3 vertices (indices)
    uint64_t noPrimitives = 0;    // meshes whose "primitives" gave none (empty, or not an array)
};

class Meshes {
public:
    Meshes(const Ctx& c, const tinygltf::Model& m, Accessors& acc, MaterialHints& hints)
        : c_(c), m_(m), acc_(acc), hints_(hints), cache_(m.meshes.size()) {}

    // Mesh `mi` (an index checked by the caller), decoded on first use.
    const MeshData& get(int mi);
    const SkippedPrimitives& skipped() const { return skipped_; }

private:
    // Primitive `pi` of mesh `mi` into `pd`; false when it is skipped.
    bool readPrimitive(int mi, size_t pi, PrimData& pd, bool& hasFeatures);

    const Ctx& c_;
    const tinygltf::Model& m_;
    Accessors& acc_;
    MaterialHints& hints_;
    std::vector<std::unique_ptr<MeshData>> cache_;
    SkippedPrimitives skipped_;
};

}  // namespace vedute::models::gltf
