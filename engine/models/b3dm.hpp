// 3D Tiles 1.0 Batched 3D Model (.b3dm): a GLB behind a header, a feature
// table and a batch table. One object per batch id: the GLB's primitives
// carry a _BATCHID (or BATCHID) vertex attribute, split as EXT_mesh_features
// feature IDs are (LoadOptions::batchIdObjects), and each object gets its
// row of the batch table as attributes ("batch id", then each property) and
// its name from a name- or id-like property ("batch N" without one).
//
// The header is 28 bytes (magic "b3dm", version 1, byteLength equal to the
// file's, then the feature table JSON and binary and batch table JSON and
// binary lengths); the two legacy layouts CesiumJS still reads are detected
// as it does: [batchLength][batchTableByteLength] (20 bytes) and
// [batchTableJsonByteLength][batchTableBinaryByteLength][batchLength] (24).
// Feature table: BATCH_LENGTH (required) and RTC_CENTER, each as JSON or as
// a reference into the binary body ({"byteOffset": n}: uint32, float32[3]).
// RTC_CENTER is added in the Z-up frame after the glTF's Y-up conversion,
// exactly as CESIUM_RTC (it is handed to the glTF loader as one). Batch
// table: properties as JSON arrays (one value per batch id) or binary
// references (componentType, type) into its binary body; other entries
// ("extensions", "extras") are skipped with a warning.
//
// Every length and offset is checked against the file: truncated or
// inconsistent files fail with one line "<file>: <what> (<where>)".
#pragma once

#include "models/model.hpp"

#include <glm/vec3.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vedute::models {

// One batch table property: its value per batch id as text (strings as
// they are, other values as compact JSON); shorter than the batch length
// only when the file's array is (with a warning).
struct BatchProperty {
    std::string name;
    std::vector<std::string> values;
    bool strings = false;  // every value a JSON string (names are then taken as they are)
};

struct B3dmParts {
    enum class Layout { Current, Legacy20, Legacy24 };
    Layout layout = Layout::Current;
    uint32_t version = 0;
    uint32_t byteLength = 0;
    uint32_t headerBytes = 28;  // 20 or 24 for the legacy layouts
    uint32_t featureTableJsonBytes = 0, featureTableBinaryBytes = 0;
    uint32_t batchTableJsonBytes = 0, batchTableBinaryBytes = 0;
    uint32_t batchLength = 0;              // BATCH_LENGTH (legacy: from the header)
    std::optional<glm::dvec3> rtcCenter;   // RTC_CENTER
    std::string featureTableJson, batchTableJson;  // as in the file, padding trimmed
    std::vector<BatchProperty> batchTable;         // in the file's order
    std::vector<uint8_t> glb;                      // the embedded GLB
    std::vector<std::string> warnings;
};

// The parts of a b3dm held in `bytes`; errors name `name` (the file).
B3dmParts parseB3dm(const std::vector<uint8_t>& bytes, const std::string& name);

// A .b3dm as a model (format "b3dm"): see above. Throws vedute::Error.
LoadedModel loadB3dm(const std::string& path, const LoadOptions& opts);

}  // namespace vedute::models
