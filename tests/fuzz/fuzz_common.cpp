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

std::string writeInput(const uint8_t* data, size_t size, const char* ext) {
    const fs::path file = processDir() / ("input" + std::string(ext));
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    out.close();
    if (!out) fail("cannot write " + file.string());
    return file.string();
}

int loadBytes(const uint8_t* data, size_t size, const char* ext, LoadFn load) {
    if (size > kMaxInputBytes) return 0;
    const std::string file = writeInput(data, size, ext);
    try {
        models::LoadOptions opts;
        (void)load(file, opts);
    } catch (const Error&) {
        // bad input, reported as documented
    }
    return 0;
}

namespace {

// Whether s is valid UTF-8 (no overlong forms, surrogates or code points
// beyond U+10FFFF).
bool validUtf8(const std::string& s) {
    for (size_t i = 0; i < s.size();) {
        const auto b = static_cast<unsigned char>(s[i]);
        const size_t n = b < 0x80 ? 1 : (b >> 5) == 6 ? 2 : (b >> 4) == 14 ? 3 : (b >> 3) == 30 ? 4 : 0;
        if (n == 0 || i + n > s.size()) return false;
        uint32_t cp = n == 1 ? b : b & (0x7f >> n);
        for (size_t k = 1; k < n; ++k) {
            const auto c = static_cast<unsigned char>(s[i + k]);
            if ((c >> 6) != 2) return false;
            cp = cp << 6 | (c & 0x3f);
        }
        const uint32_t least[] = {0, 0, 0x80, 0x800, 0x10000};
        if (cp < least[n] || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff)) return false;
        i += n;
    }
    return true;
}

}  // namespace

void checkMessage(const Error& e, const std::string& file) {
    const std::string msg = e.what();
    if (msg.rfind(file + ": ", 0) != 0) fail("message does not start with the file name: " + msg);
    for (unsigned char ch : msg)
        if (ch < 0x20 || ch == 0x7f) fail("message holds control character " + std::to_string(ch) + ": " + msg);
    if (!validUtf8(msg)) fail("message is not valid UTF-8: " + msg);
}

void fail(const std::string& what) {
    std::fprintf(stderr, "fuzz: %s\n", what.c_str());
    std::abort();
}

}  // namespace vedute::fuzz
