// 3D Tiles 1.0 Instanced 3D Model (.i3dm): one glTF (embedded GLB, or a
// URI next to the file) placed at many instances. One object per instance
// (per mesh node of the glTF), named from the batch table row of its
// BATCH_ID (the instance index without one), else "instance N"; attributes
// "instance", "batch id" and the batch table row.
//
// The header is 32 bytes (magic "i3dm", version 1, byteLength equal to the
// file's, the four table lengths, gltfFormat: 0 a URI, 1 an embedded GLB).
// Feature table (every length and reference checked, as for b3dm):
// INSTANCES_LENGTH; POSITION (float32[3]) or POSITION_QUANTIZED (uint16[3]
// in QUANTIZED_VOLUME_OFFSET/SCALE); NORMAL_UP and NORMAL_RIGHT (float32[3])
// or their _OCT32P forms (oct-encoded uint16[2]), else EAST_NORTH_UP (the
// WGS84 east-north-up frame at the instance), else no rotation; SCALE,
// SCALE_NON_UNIFORM; BATCH_ID; RTC_CENTER. As in CesiumJS, an instance's
// transform is translation * [right, up, right x up] * scale, applied in
// the Z-up frame after the glTF's Y-up conversion (none with
// LoadOptions::zUp set), RTC_CENTER last.
#pragma once

#include "models/b3dm.hpp"

#include <glm/mat4x4.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vedute::models {

struct I3dmParts {
    uint32_t version = 0, byteLength = 0;
    uint32_t gltfFormat = 1;  // 0: gltfUri, 1: glb
    uint32_t instancesLength = 0;
    std::optional<glm::dvec3> rtcCenter;
    std::vector<glm::dmat4> instances;  // Z-up frame, RTC_CENTER not included
    std::vector<uint32_t> batchIds;     // per instance
    std::vector<BatchProperty> batchTable;
    std::vector<uint8_t> glb;
    std::string gltfUri;
    std::vector<std::string> warnings;
};

// The parts of an i3dm held in `bytes`; errors name `name` (the file).
I3dmParts parseI3dm(const std::vector<uint8_t>& bytes, const std::string& name);

// A .i3dm as a model (format "i3dm"). Throws vedute::Error.
LoadedModel loadI3dm(const std::string& path, const LoadOptions& opts);

}  // namespace vedute::models
