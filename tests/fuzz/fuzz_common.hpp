// Shared by the fuzz targets: the readers take a file path, so each input is
// written to one temp file per process (its extension picks the format) and
// read from there. vedute::Error is the loaders' documented
// answer to bad input; anything else escaping (another exception, a
// sanitizer report, a crash, a hang, an unbounded allocation) is a bug.
#pragma once

#include "core/error.hpp"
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
// dot) and returns its path; aborts when it cannot.
std::string writeInput(const uint8_t* data, size_t size, const char* ext);

// Writes the input as writeInput does and calls load on it, swallowing
// vedute::Error. Always returns 0.
int loadBytes(const uint8_t* data, size_t size, const char* ext, LoadFn load);

// The project's rule for bad input: one line naming the file. Aborts (a
// crash for libFuzzer) when the message does not start with "<file>: " or
// holds a control character (a newline, a raw byte from the input's
// parser message).
void checkMessage(const Error& e, const std::string& file);

// Aborts with "fuzz: <what>" on stderr: a property the target checks failed.
[[noreturn]] void fail(const std::string& what);

}  // namespace vedute::fuzz
