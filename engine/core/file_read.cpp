#include "core/file_read.hpp"

#include "core/error.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace vedute {

std::string readSmallFile(const std::string& path, const std::string& kind, uint64_t maxBytes) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::is_directory(path, ec)) throw Error(path + ": is a directory, not a " + kind + " file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path + ": cannot read " + kind + ": " + std::strerror(errno));
    const std::string tooLarge = path + ": larger than " + std::to_string(maxBytes >> 20) + " MiB, not a " + kind +
                                 " file (they are a few KB)";
    if (fs::is_regular_file(path, ec) && fs::file_size(path, ec) > maxBytes && !ec) throw Error(tooLarge);
    std::string text;
    char chunk[1 << 16];
    while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
        text.append(chunk, size_t(in.gcount()));
        if (text.size() > maxBytes) throw Error(tooLarge);
    }
    if (in.bad()) throw Error(path + ": cannot read " + kind + ": " + std::strerror(errno));
    return text;
}

}  // namespace vedute
