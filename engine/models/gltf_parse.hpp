// A glTF file read and parsed by tinygltf: our container checks first, no
// image decoding, file access limited to regular files next to the model;
// a refusal diagnosed (gltf_diagnose), or retried without the sections we
// never use. Internal to engine/models.
#pragma once

#include "models/gltf_common.hpp"

#include <tiny_gltf.h>

#include <cstdint>
#include <string>
#include <vector>

namespace vedute::models::gltf {

// `path` parsed into `model`; warnings for what was ignored. The file's
// bytes are released on return.
void parseGltf(const Ctx& c, const std::string& path, tinygltf::Model& model, std::vector<std::string>& warnings);

// The same for a file's bytes already in memory (a GLB, or a .gltf's JSON;
// e.g. the content of a b3dm): buffer files are looked up in `baseDir`.
void parseGltfBytes(const Ctx& c, std::vector<uint8_t> bytes, const std::string& baseDir, tinygltf::Model& model,
                    std::vector<std::string>& warnings);

}  // namespace vedute::models::gltf
