#include "fuzz_common.hpp"

#include "core/error.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <system_error>

#include <unistd.h>

namespace vedute::fuzz {

namespace {

namespace fs = std::filesystem;

// $VEDUTE_FUZZ_TMP (scripts/fuzz.sh points it into build-fuzz), else the
// system temp folder; one subfolder per process, so parallel jobs never
// share a file and relative glTF buffer URIs resolve inside it. At exit it
// removes only what this process wrote: its input files and its folder.
struct ProcessDir {
    fs::path dir;
    ProcessDir() {
        std::error_code ec;
        const char* env = std::getenv("VEDUTE_FUZZ_TMP");
        fs::path base = env && *env ? fs::path(env) : fs::temp_directory_path(ec);
        if (base.empty()) base = "/tmp";
        dir = base / ("vedute-fuzz-" + std::to_string(::getpid()));
        fs::create_directories(dir, ec);
        if (ec) {
            std::fprintf(stderr, "fuzz: cannot create %s: %s\n", dir.c_str(), ec.message().c_str());
            std::abort();
        }
    }
    ~ProcessDir() {
        std::error_code ec;
        for (const char* ext : {".glb", ".gltf", ".json", ".osm"}) fs::remove(dir / ("input" + std::string(ext)), ec);
        fs::remove(dir, ec);  // only when empty
    }
};

const fs::path& processDir() {
    static const ProcessDir d;
    return d.dir;
}

}  // namespace

int loadBytes(const uint8_t* data, size_t size, const char* ext, LoadFn load) {
    if (size > kMaxInputBytes) return 0;
    const fs::path file = processDir() / ("input" + std::string(ext));
    {
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
        if (!out) {
            std::fprintf(stderr, "fuzz: cannot write %s\n", file.c_str());
            std::abort();
        }
    }
    try {
        models::LoadOptions opts;
        (void)load(file.string(), opts);
    } catch (const Error&) {
        // bad input, reported as documented
    }
    return 0;
}

}  // namespace vedute::fuzz
