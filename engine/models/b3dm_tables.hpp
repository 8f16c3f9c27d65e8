// The feature and batch tables of the 3D Tiles 1.0 containers (b3dm, i3dm):
// JSON headers with binary bodies, every reference checked against its
// body, and the batch table turned into object names and attributes.
// Internal to engine/models.
#pragma once

#include "models/b3dm.hpp"
#include "models/gltf_common.hpp"

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include <glm/vec3.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vedute::models::tiles10 {

// A table's binary body within the file's bytes.
struct Body {
    const uint8_t* data = nullptr;
    uint64_t size = 0;
};

// The next `len` bytes of the file from `at` (advanced past them), checked
// to end within it; `field` names the header field that gave `len`.
Body section(const gltf::Ctx& c, const std::vector<uint8_t>& b, uint64_t& at, uint32_t len, const char* what,
             const char* field);
std::string bodyText(const Body& body);

// The container's RTC_CENTER as the glTF's CESIUM_RTC (added to one it has
// already), so the glTF loader adds it after the Y-up conversion.
void addRtcCenter(tinygltf::Model& m, glm::dvec3 centre, std::vector<std::string>& warnings);

// The start of `bytes` bytes at ref["byteOffset"] within `body`, checked.
const uint8_t* referenced(const gltf::Ctx& c, const nlohmann::ordered_json& ref, const Body& body, uint64_t bytes,
                          const std::string& where);

// One little-endian uint32 at `p`.
uint32_t readU32(const uint8_t* p);

// The start every 3D Tiles 1.0 container shares, checked: at least
// `headerBytes` bytes (else the first missing field of `fields` is named),
// the 4-byte `magic` ("b3dm", "i3dm"), version 1, and a byteLength equal to
// the file's size. Returns the version and byteLength read.
struct CommonHeader {
    uint32_t version = 0, byteLength = 0;
};
CommonHeader checkCommonHeader(const gltf::Ctx& c, const std::vector<uint8_t>& b, const char* magic,
                               uint32_t headerBytes, const char* const* fields);

// `text` (padding of spaces or zero bytes trimmed) parsed as a JSON object;
// empty text is an empty object. `where`: "feature table JSON", ...
nlohmann::ordered_json parseTableJson(const gltf::Ctx& c, const std::string& text, const std::string& where);

// A feature table global: JSON value or {"byteOffset"} into `body`.
// uint32 (BATCH_LENGTH, INSTANCES_LENGTH); nullopt when absent.
std::optional<uint32_t> globalU32(const gltf::Ctx& c, const nlohmann::ordered_json& table, const Body& body,
                                  const char* key, uint32_t max);
// float32[3] (RTC_CENTER), finite and within the loader's coordinate range.
std::optional<glm::dvec3> globalVec3(const gltf::Ctx& c, const nlohmann::ordered_json& table, const Body& body,
                                     const char* key);

// The batch table's properties for `batchLength` batch ids.
std::vector<BatchProperty> batchProperties(const gltf::Ctx& c, const nlohmann::ordered_json& table, const Body& body,
                                           uint32_t batchLength, std::vector<std::string>& warnings);

// The property to name objects by (name- or id-like), or -1.
int nameProperty(const std::vector<BatchProperty>& props);
// The name of batch `batch` by property `named`: a string as it is, a
// number as "<property> <value>"; `fallback` without one.
std::string batchName(const std::vector<BatchProperty>& props, int named, uint32_t batch, const std::string& fallback);

// Objects with a "feature id" attribute (the batch id, as the glTF loader
// writes it) get "batch id" instead, their batch table row, and a name from
// the table's name- or id-like property, else "batch N".
void applyBatchTable(const std::vector<BatchProperty>& props, uint32_t batchLength, LoadedModel& model);

}  // namespace vedute::models::tiles10
