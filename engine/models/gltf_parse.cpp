#include "models/gltf_parse.hpp"

#include "models/gltf_container.hpp"
#include "models/gltf_diagnose.hpp"

#include "core/json_checks.hpp"

#include <nlohmann/json.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>

namespace vedute::models::gltf {

namespace {

namespace fs = std::filesystem;

// tinygltf file system callbacks: no path expansion, regular files only, size cap.
bool fsFileExists(const std::string& path, void*) {
    std::error_code ec;
    return fs::is_regular_file(path, ec);
}
std::string fsExpand(const std::string& path, void*) { return path; }
bool fsReadWhole(std::vector<unsigned char>* out, std::string* err, const std::string& path, void*) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
        if (err) *err += "File not found : " + path + "\n";
        return false;
    }
    uint64_t size = fs::file_size(path, ec);
    if (ec || size > kMaxFileBytes) {
        if (err) *err += "File too large or unreadable : " + path + "\n";
        return false;
    }
    std::ifstream in(path, std::ios::binary);
    out->resize(size_t(size));
    if (size > 0) in.read(reinterpret_cast<char*>(out->data()), std::streamsize(size));
    if (!in) {
        if (err) *err += "File read error : " + path + "\n";
        return false;
    }
    return true;
}
bool fsWriteWhole(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    if (err) *err += "writing is disabled\n";
    return false;
}
bool noImageLoader(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
                   void*) {
    return true;  // images are not used: never decode them, never fail on them
}

// The file split into what tinygltf parses: the JSON text, and for a GLB
// its checked container (whose BIN chunk points into `bytes`).
struct Source {
    std::vector<uint8_t> bytes;
    bool binary = false;
    GlbParts parts;
    std::string jsonText;
    std::string base;  // folder for relative buffer files
};

// `bytes` split: a GLB (by `binary`, or its magic) or a .gltf's JSON text.
Source sourceFrom(const Ctx& c, std::vector<uint8_t> bytes, bool binary, const std::string& baseDir,
                  std::vector<std::string>& warnings) {
    Source s;
    s.bytes = std::move(bytes);
    s.binary = binary || (s.bytes.size() >= 4 && std::memcmp(s.bytes.data(), "glTF", 4) == 0);
    s.base = baseDir.empty() ? std::string(".") : baseDir;
    if (s.binary) {
        s.parts = splitGlb(c, s.bytes, warnings);
        s.jsonText = s.parts.json;
    } else {
        s.jsonText.assign(s.bytes.begin(), s.bytes.end());
        s.bytes.clear();
        s.bytes.shrink_to_fit();
        if (s.jsonText.find_first_not_of(" \t\r\n") == std::string::npos) c.fail("empty file");
    }
    return s;
}

Source readSource(const Ctx& c, const std::string& path, std::vector<std::string>& warnings) {
    std::string ext = lower(fs::path(path).extension().string());
    return sourceFrom(c, readFile(c, path), ext == ".glb", fs::path(path).parent_path().string(), warnings);
}

// One tinygltf run over `json` (with the source's BIN chunk for a GLB).
bool runTinygltf(const Source& s, const std::string& json, tinygltf::Model& model, std::string& err) {
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(noImageLoader, nullptr);
    loader.SetFsCallbacks(tinygltf::FsCallbacks{fsFileExists, fsExpand, fsReadWhole, fsWriteWhole, nullptr});
    std::string warn;
    model = tinygltf::Model();
    if (!s.binary) return loader.LoadASCIIFromString(&model, &err, &warn, json.data(), unsigned(json.size()), s.base);
    GlbParts clean = s.parts;
    clean.json = json;
    std::vector<uint8_t> glb = rebuildGlb(clean);
    return loader.LoadBinaryFromMemory(&model, &err, &warn, glb.data(), unsigned(glb.size()), s.base);
}

// The source parsed into `model` (see parseGltf).
void parseSource(const Ctx& c, const Source& s, tinygltf::Model& model, std::vector<std::string>& warnings) {
    // tinygltf's JSON parser recurses once per level: a few KB of nested
    // arrays overflow the stack, so refuse deep nesting before it runs.
    json_checks::checkJsonDepth(s.jsonText, c.file, json_checks::kMaxJsonDepth, s.binary ? "GLB JSON chunk" : "");
    std::string err;
    if (runTinygltf(s, s.jsonText, model, err)) return;
    nlohmann::json j = diagnoseParseFailure(c, s.jsonText, fs::path(s.base), s.binary ? &s.parts : nullptr);
    // Sections we never use may be what tinygltf refused: retry without them.
    std::string dropped;
    for (const char* key : {"animations", "skins", "cameras", "images", "textures", "samplers", "materials"})
        if (j.erase(key)) dropped += (dropped.empty() ? "" : ", ") + std::string(key);
    std::string err2;
    if (dropped.empty() || !runTinygltf(s, j.dump(), model, err2)) c.fail(tinyError(err), "glTF parser");
    warnings.push_back("ignored " + dropped + " (not used here), which did not parse: " + tinyError(err));
}

}  // namespace

void parseGltf(const Ctx& c, const std::string& path, tinygltf::Model& model, std::vector<std::string>& warnings) {
    parseSource(c, readSource(c, path, warnings), model, warnings);
}

void parseGltfBytes(const Ctx& c, std::vector<uint8_t> bytes, const std::string& baseDir, tinygltf::Model& model,
                    std::vector<std::string>& warnings) {
    if (bytes.empty()) c.fail("empty glTF content");
    parseSource(c, sourceFrom(c, std::move(bytes), false, baseDir, warnings), model, warnings);
}

}  // namespace vedute::models::gltf
