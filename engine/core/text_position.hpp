// Line and column (both from 1) of a byte offset in a text, for parser
// messages that point into a file.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace vedute {

// "line L, column C" of text[offset].
inline std::string lineAndColumn(std::string_view text, size_t offset) {
    size_t line = 1, lineStart = 0;
    for (size_t i = 0; i < offset && i < text.size(); ++i)
        if (text[i] == '\n') {
            ++line;
            lineStart = i + 1;
        }
    return "line " + std::to_string(line) + ", column " + std::to_string(offset - lineStart + 1);
}

}  // namespace vedute
