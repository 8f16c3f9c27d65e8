#include "models/gltf_diagnose.hpp"

#include "core/json_checks.hpp"

#include <algorithm>
#include <set>

namespace vedute::models::gltf {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Required extensions we can load correctly: geometry ones we implement,
// and appearance-only ones (materials, textures, lights) we ignore anyway.
bool supportedRequiredExtension(const std::string& e) {
    static const std::set<std::string> kKnown = {
        "KHR_mesh_quantization", "EXT_mesh_gpu_instancing", "CESIUM_RTC", "EXT_mesh_features",
        "EXT_structural_metadata", "EXT_instance_features", "CESIUM_primitive_outline", "KHR_lights_punctual",
        "KHR_animation_pointer", "KHR_xmp_json_ld", "KHR_xmp", "KHR_implicit_shapes"};
    if (kKnown.count(e)) return true;
    if (e == "EXT_mesh_primitive_edge_visibility") return true;  // edges the file names (gltf_outline)
    for (const char* prefix : {"KHR_materials_", "KHR_texture_", "EXT_texture_", "EXT_lights_"})
        if (e.rfind(prefix, 0) == 0) return true;
    return false;
}

// A parser message fit for a terminal: bytes outside printable ASCII (a PNG
// renamed .gltf has 0x89 first) as \xNN.
std::string printable(const std::string& s) {
    std::string out;
    for (unsigned char ch : s) {
        if (ch >= 0x20 && ch < 0x7f) {
            out += char(ch);
        } else {
            static const char* kHex = "0123456789abcdef";
            out += "\\x";
            out += kHex[ch >> 4];
            out += kHex[ch & 15];
        }
    }
    return out;
}

// The text as JSON, or the parser's reason for refusing it.
json parseOrFail(const Ctx& c, const std::string& jsonText, bool binary) {
    // parseGltf checked this text already; checked again so this parse is safe wherever it is called from.
    json_checks::checkJsonDepth(jsonText, c.file, json_checks::kMaxJsonDepth, binary ? "GLB JSON chunk" : "");
    json j = json::parse(jsonText, nullptr, false);
    if (j.is_discarded()) {
        try {
            json again = json::parse(jsonText);
        } catch (const json::exception& e) {  // parse errors, and numbers out of range (1e309)
            std::string msg = e.what();
            auto pos = msg.find("] ");
            c.fail("invalid JSON: " + printable(pos == std::string::npos ? msg : msg.substr(pos + 2)),
                   binary ? "GLB JSON chunk" : "JSON");
        }
        c.fail("invalid JSON", binary ? "GLB JSON chunk" : "JSON");
    }
    return j;
}

// The root object, asset.version and extensionsRequired.
void checkAsset(const Ctx& c, const json& j) {
    if (!j.is_object()) c.fail("the glTF JSON is not an object", "JSON root");
    if (!j.contains("asset") || !j["asset"].is_object()) c.fail("no \"asset\" object (not a glTF 2.0 file?)", "asset");
    if (j["asset"].contains("version") && j["asset"]["version"].is_string()) {
        std::string v = j["asset"]["version"].get<std::string>();
        if (v.rfind("2.", 0) != 0) c.fail("glTF version " + v + " is not supported (only 2.x)", "asset.version");
    }
    if (j.contains("extensionsRequired") && j["extensionsRequired"].is_array()) {
        std::vector<std::string> req;
        for (const auto& e : j["extensionsRequired"])
            if (e.is_string()) req.push_back(e.get<std::string>());
        checkRequiredExtensions(c, req);
    }
}

// A buffer without uri: only buffer 0 of a GLB, backed by a BIN chunk long enough.
void checkGlbBuffer(const Ctx& c, size_t i, uint64_t byteLength, const GlbParts* glb, const std::string& where) {
    if (!glb) c.fail("buffer " + std::to_string(i) + " has no uri (only a .glb can carry a buffer without one)", where);
    if (i != 0) c.fail("buffer " + std::to_string(i) + " has no uri; only buffer 0 can be the GLB BIN chunk", where);
    if (!glb->hasBin || glb->binSize == 0) c.fail("buffer 0 is the GLB BIN chunk, but the file has none", where);
    if (byteLength > glb->binSize)
        c.fail("buffer 0 needs " + std::to_string(byteLength) + " bytes but the GLB BIN chunk has " +
                   std::to_string(glb->binSize),
               where + ".byteLength");
}

// A data: URI: base64, holding at least byteLength bytes.
void checkDataUri(const Ctx& c, size_t i, const std::string& uri, uint64_t byteLength, const std::string& where) {
    auto comma = uri.find(',');
    if (comma == std::string::npos || uri.rfind(";base64", comma) != comma - 7)
        c.fail("buffer " + std::to_string(i) + " has a data: URI that is not base64 (not supported)", where + ".uri");
    // The types tinygltf decodes; any other makes it look for a file of that name.
    static const std::set<std::string> kDecoded = {"application/octet-stream", "application/gltf-buffer", "image/jpeg",
                                                   "image/png", "image/bmp", "image/gif", "text/plain"};
    const std::string mime = uri.substr(5, comma - 7 - 5);
    if (!kDecoded.count(mime))
        c.fail("buffer " + std::to_string(i) + " has a data: URI of type '" + mime +
                   "' (a buffer is application/octet-stream or application/gltf-buffer)",
               where + ".uri");
    uint64_t n = uri.size() - comma - 1;
    uint64_t pad = n >= 1 && uri.back() == '=' ? (n >= 2 && uri[uri.size() - 2] == '=' ? 2 : 1) : 0;
    uint64_t bytes = n / 4 * 3 - (n % 4 == 0 ? pad : 0);
    if (n % 4 != 0 || bytes < byteLength)
        c.fail("buffer " + std::to_string(i) + " data: URI holds " + std::to_string(bytes) +
                   " bytes, byteLength says " + std::to_string(byteLength),
               where + ".uri");
}

void checkBuffer(const Ctx& c, const json& b, size_t i, const fs::path& baseDir, const GlbParts* glb) {
    if (!b.is_object()) return;
    std::string where = "buffers[" + std::to_string(i) + "]";
    uint64_t byteLength =
        b.contains("byteLength") && b["byteLength"].is_number_unsigned() ? b["byteLength"].get<uint64_t>() : 0;
    if (!b.contains("uri")) return checkGlbBuffer(c, i, byteLength, glb, where);
    if (!b["uri"].is_string()) return;
    std::string uri = b["uri"].get<std::string>();
    if (uri.rfind("data:", 0) == 0) return checkDataUri(c, i, uri, byteLength, where);
    if (uri.find("://") != std::string::npos)
        c.fail("buffer " + std::to_string(i) + " refers to '" + uri + "'; only relative file names are supported", where + ".uri");
    std::error_code ec;
    if (!fs::is_regular_file(baseDir / uri, ec))
        c.fail("buffer file '" + uri + "' not found next to the glTF file", where + ".uri");
}

}  // namespace

void checkRequiredExtensions(const Ctx& c, const std::vector<std::string>& required) {
    for (const auto& e : required)
        if (!supportedRequiredExtension(e)) {
            std::string why;
            if (e == "KHR_draco_mesh_compression" || e == "EXT_meshopt_compression" || e == "KHR_meshopt_compression")
                why = " (compressed geometry; decompress it first, e.g. with gltf-transform)";
            c.fail("requires the unsupported extension " + e + why, "extensionsRequired");
        }
}

std::string tinyError(const std::string& err) {
    std::vector<std::string> lines;
    size_t start = 0;
    while (start <= err.size()) {
        size_t end = err.find('\n', start);
        if (end == std::string::npos) end = err.size();
        std::string line = oneLine(err.substr(start, end - start));
        if (!line.empty() && std::find(lines.begin(), lines.end(), line) == lines.end()) lines.push_back(line);
        start = end + 1;
    }
    std::string out;
    for (size_t i = 0; i < lines.size() && i < 3; ++i) out += (i ? "; " : "") + lines[i];
    return out.empty() ? "not a valid glTF file" : out;
}

json diagnoseParseFailure(const Ctx& c, const std::string& jsonText, const fs::path& baseDir, const GlbParts* glb) {
    json j = parseOrFail(c, jsonText, glb != nullptr);
    checkAsset(c, j);
    if (j.contains("buffers") && j["buffers"].is_array())
        for (size_t i = 0; i < j["buffers"].size(); ++i) checkBuffer(c, j["buffers"][i], i, baseDir, glb);
    return j;
}

}  // namespace vedute::models::gltf
