#include "job_key.hpp"

#include "common/work_manifest.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <vector>

namespace fs = std::filesystem;

namespace vedute::capture {

namespace {

std::string hex(uint64_t v) {
    static const char* digits = "0123456789abcdef";
    std::string s(16, '0');
    for (int i = 15; i >= 0; --i, v >>= 4) s[size_t(i)] = digits[v & 15];
    return s;
}

// What a named file contributes: its bytes' hash, or (for models) size and
// modification time; "missing" when it is not a file (a built-in style).
std::string fileFacts(const std::string& path, bool contents) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) return "missing";
    if (contents) {
        try {
            return "fnv1a64:" + hex(cli::fileChecksum(path));
        } catch (const std::exception&) {
            return "unreadable";
        }
    }
    const auto size = fs::file_size(path, ec);
    const auto time = fs::last_write_time(path, ec).time_since_epoch().count();
    return "size:" + std::to_string(size) + ",mtime:" + std::to_string(time);
}

}  // namespace

std::string jobKeyOf(int argc, const char* const* argv, const std::set<std::string>& ignored) {
    std::multimap<std::string, std::string> given;
    for (int i = 1; i < argc; ++i) {
        std::string name = argv[i], value;
        if (name.rfind("--", 0) != 0) continue;
        name = name.substr(2);
        if (const auto eq = name.find('='); eq != std::string::npos) {
            value = name.substr(eq + 1);
            name = name.substr(0, eq);
        } else if (i + 1 < argc && std::string(argv[i + 1]).rfind("--", 0) != 0) {
            value = argv[++i];
        }
        if (!ignored.count(name)) given.emplace(name, value);
    }
    std::string key = "vedute-capture";
    for (const auto& [name, value] : given) {
        // A camera path or style file counts by its bytes, not by how its name
        // is spelled (shards may name it relative to other folders).
        const bool byContents = name == "camera-path" || (name == "style" && fileFacts(value, true) != "missing");
        // A model by its file name, size and time (hashing a city is slow):
        // spelled relative or absolute, or copied with its time kept (rsync,
        // cp -p) to each node, it is the same model.
        if (name == "model")
            key += " --model " + std::filesystem::path(value).filename().string() + " [" + fileFacts(value, false) + "]";
        else
            key += " --" + name + " " + (byContents ? fileFacts(value, true) : value);
    }
    return key;
}

const std::set<std::string>& outputOnlyOptions() {
    static const std::set<std::string> names = {"out",      "quiet",  "shard",         "shard-count", "frames",
                                                "stats",    "device", "validate",      "export",      "assemble",
                                                "list-devices", "device-memory", "tiles-dir"};
    return names;
}

}  // namespace vedute::capture
