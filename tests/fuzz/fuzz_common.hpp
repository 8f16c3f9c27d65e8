// Shared by the loader fuzz targets: the loaders take a file path, so each
// input is written to one temp file per process (its extension picks the
// format) and loaded from there. vedute::Error is the loaders' documented
// answer to bad input; anything else escaping (another exception, a
// sanitizer report, a crash, a hang, an unbounded allocation) is a bug.
#pragma once

#include "models/model.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

namespace vedute::fuzz {

// Larger inputs are ignored: the loaders' size limits are far above this,
// and big inputs only slow the fuzzer down.
inline constexpr size_t kMaxInputBytes = size_t(1) << 20;

using LoadFn = models::LoadedModel (*)(const std::string&, const models::LoadOptions&);

// Writes the input to this process's temp file "input<ext>" (ext with its
// dot) and calls load on it, swallowing vedute::Error. Always returns 0.
int loadBytes(const uint8_t* data, size_t size, const char* ext, LoadFn load);

}  // namespace vedute::fuzz
