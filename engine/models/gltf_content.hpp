// A glTF held in memory (the GLB inside a b3dm or i3dm) loaded as loadGltf
// loads a file, with a hook between parsing and building where the
// container changes the parsed model (its RTC_CENTER as CESIUM_RTC, its
// instances). Defined at the end of gltf_loader.cpp. Internal to engine/models.
#pragma once

#include "models/gltf_common.hpp"
#include "models/model.hpp"

#include <tiny_gltf.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace vedute::models::gltf {

// Called with the parsed model and the output's warnings.
using ModelAdjust = std::function<void(tinygltf::Model&, std::vector<std::string>&)>;

// `bytes` parsed (buffer files looked up in `baseDir`), adjusted, built;
// with opts.batchIdObjects split by batch ids. Errors: "<c.file>: ...".
LoadedModel loadGltfContent(const Ctx& c, std::vector<uint8_t> bytes, const std::string& baseDir,
                            const LoadOptions& opts, const ModelAdjust& adjust);

}  // namespace vedute::models::gltf
