// Naming the cause when tinygltf refuses a file (its own messages are often
// vague): JSON syntax, glTF version, required extensions we cannot honour,
// buffers that are missing or too short. Internal to engine/models.
#pragma once

#include "models/gltf_common.hpp"
#include "models/gltf_container.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace vedute::models::gltf {

// Fails on the first required extension we cannot load correctly (naming
// the compressed-geometry ones, which need decompressing first).
void checkRequiredExtensions(const Ctx& c, const std::vector<std::string>& required);

// tinygltf's error text as one line: repeated lines dropped, three at most.
std::string tinyError(const std::string& err);

// After tinygltf refused a file: the JSON, parsed again (a syntax error is
// reported here), checked for the causes we can name clearly; returned when
// none applies. `glb` is the container of a binary file, null for .gltf.
nlohmann::json diagnoseParseFailure(const Ctx& c, const std::string& jsonText, const std::filesystem::path& baseDir,
                                    const GlbParts* glb);

}  // namespace vedute::models::gltf
