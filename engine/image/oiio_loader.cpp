#include "image/oiio_loader.hpp"

#include "core/error.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <vector>

#ifndef VEDUTE_IMAGE_OIIO_BUILD_PATH
#define VEDUTE_IMAGE_OIIO_BUILD_PATH ""
#endif

namespace fs = std::filesystem;

namespace vedute::image {

namespace {

constexpr const char* kModuleFile = "libvedute_image_oiio.so";

struct Module {
    const VeduteOiioApi* api = nullptr;
    std::string path;  // where it was loaded from
    std::string why;   // why it was not, when api is null
};

std::vector<std::string> candidates() {
    if (const char* forced = std::getenv("VEDUTE_IMAGE_OIIO_MODULE"); forced && *forced) return {forced};
    std::vector<std::string> out;
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        out.push_back((exe.parent_path() / kModuleFile).string());
        out.push_back((exe.parent_path() / ".." / "lib" / "vedute" / kModuleFile).lexically_normal().string());
    }
    if (*VEDUTE_IMAGE_OIIO_BUILD_PATH) out.push_back(VEDUTE_IMAGE_OIIO_BUILD_PATH);
    return out;
}

std::string lastDlError() {
    const char* e = dlerror();
    std::string s = e ? e : "unknown dlopen failure";
    for (char& c : s)
        if (c == '\n' || c == '\r') c = ' ';
    return s;
}

// Tries one file; fills m.why with the reason when it is not a usable module.
bool tryLoad(const std::string& file, Module& m) {
    void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        m.why = lastDlError();
        return false;
    }
    auto entry = reinterpret_cast<VeduteOiioApiFn>(dlsym(handle, "vedute_image_oiio_api"));
    const VeduteOiioApi* api = entry ? entry() : nullptr;
    if (!api || api->abiVersion != VEDUTE_OIIO_ABI_VERSION) {
        m.why = file + ": " +
                (api ? "built for interface version " + std::to_string(api->abiVersion) + ", not " +
                           std::to_string(int(VEDUTE_OIIO_ABI_VERSION))
                     : "not a Vedute image module (" + lastDlError() + ")");
        dlclose(handle);
        return false;
    }
    m.api = api;
    m.path = file;
    return true;
}

// The first candidate that loads. A file that exists but fails to load
// gives the reason reported (say, OpenImageIO itself missing); when none
// exists, the first candidate's "No such file" does.
Module load() {
    Module m;
    std::string firstWhy, existingWhy;
    for (const std::string& file : candidates()) {
        if (tryLoad(file, m)) return m;
        if (firstWhy.empty()) firstWhy = m.why;
        if (existingWhy.empty() && ::access(file.c_str(), F_OK) == 0) existingWhy = m.why;
    }
    m.why = !existingWhy.empty() ? existingWhy : !firstWhy.empty() ? firstWhy : std::string(kModuleFile) + " not found";
    return m;
}

std::mutex gMutex;
bool gTried = false;
Module gModule;

const Module& module() {
    std::lock_guard lock(gMutex);
    if (!gTried) {
        gModule = load();
        gTried = true;
    }
    return gModule;
}

}  // namespace

const VeduteOiioApi& oiioModule(const std::string& what, int exitCode) {
    const Module& m = module();
    if (!m.api) throw Error(what + ": OpenImageIO support is missing (" + m.why + ")", exitCode);
    return *m.api;
}

std::string oiioModulePath() {
    std::lock_guard lock(gMutex);
    return gModule.path;
}

}  // namespace vedute::image
