// The glTF file as bytes, and the GLB container checked by us before
// tinygltf sees it: header, chunk lengths, JSON and BIN chunk order.
// Internal to engine/models.
#pragma once

#include "models/gltf_common.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace vedute::models::gltf {

// The whole file; fails for a missing, empty, unreadable or > 4 GiB file.
std::vector<uint8_t> readFile(const Ctx& c, const std::string& path);

// The JSON text and BIN chunk of a GLB, checked; unknown chunks are ignored.
struct GlbParts {
    std::string json;
    const uint8_t* bin = nullptr;
    uint64_t binSize = 0;
    bool hasBin = false;
};

// Bytes after the GLB's stated length and misplaced BIN chunks are warnings.
GlbParts splitGlb(const Ctx& c, const std::vector<uint8_t>& b, std::vector<std::string>& warnings);

// A clean GLB for tinygltf: header, JSON chunk padded with spaces, BIN chunk
// (when not empty) padded with zeros.
std::vector<uint8_t> rebuildGlb(const GlbParts& p);

}  // namespace vedute::models::gltf
