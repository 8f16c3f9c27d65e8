// Whole small text files (styles, camera paths) read with a size cap, so
// that `--style /dev/zero` or a multi-gigabyte file by mistake ends with one
// line instead of reading until memory runs out.
#pragma once

#include <cstdint>
#include <string>

namespace vedute {

// What a style or camera path file may hold: real ones are a few KB.
inline constexpr uint64_t kMaxSmallFileBytes = uint64_t(16) << 20;

// The file's bytes, or vedute::Error naming the file and `kind` ("style",
// "camera path"): a folder, an unreadable file, or more than maxBytes
// (pipes and devices included, counted as read).
std::string readSmallFile(const std::string& path, const std::string& kind, uint64_t maxBytes = kMaxSmallFileBytes);

}  // namespace vedute
