// glTF 2.0 (.gltf with external or data: URI buffers, .glb) into a CityMesh.
//
// Parsing is tinygltf's (Debian's shared library; images are never decoded,
// missing or broken images never fail a model). We check the GLB container
// ourselves first (and hand tinygltf a clean one: unknown chunks dropped,
// padding fixed) and, when tinygltf refuses a file, name the cause where we
// can (JSON syntax, version, required extensions, missing buffer files,
// BIN chunk); when only sections we never use (animations, skins, cameras,
// images, textures, samplers, materials) are broken, the file is parsed
// again without them and loads with a warning. Everything that reads buffer
// data is ours and checked: accessor ranges against their buffer views and
// buffers (overflow-safe), index ranges, NaN/Inf, node cycles and
// multi-parent nodes, absurd counts and sizes. Each error is one line
// "<file>: <what> (<where>)".
//
// Geometry: every mesh instance (a node with a mesh, or one instance of
// EXT_mesh_gpu_instancing) becomes one object (BuildingRange, named after the
// node, else its mesh, else "node N"); a primitive with EXT_mesh_features
// attribute feature IDs (3D Tiles: one feature per building) is split
// further into one object per feature ID, named from its
// EXT_structural_metadata property table's id-like string property when it
// has one. Triangles (TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN) get three own
// vertices each with the flat face normal of the stored (float) triangle;
// degenerate triangles are dropped with a warning; point and line
// primitives are skipped with a warning. File normals are ignored; a
// negative-determinant transform reverses the winding (as the spec says).
// Each POSITION accessor is decoded once however many primitives share it.
//
// Colours: each primitive's material baseColorFactor becomes a colour hint
// of its faces (MeshVertex::hint, CityMesh::hintColors; see materialHint),
// which the tone pass blends into the style's tones. Textures are never read.
//
// Coordinates: node transforms are accumulated in double; glTF is Y-up, so
// (x, y, z) becomes (x, -z, y) unless LoadOptions::zUp says the file is
// Z-up already. With zUp unset the file is taken as Y-up (the spec) unless
// its asset says otherwise: asset.extras.upAxis (or "up_axis", "up") equal
// to "Z", or a generator known to write Z-up coordinates (TU Delft's
// CityJSON2glTF); that guess is reported as a warning. A root-level
// CESIUM_RTC centre is added after the conversion (it is given in the Z-up
// 3D Tiles frame). LoadedModel::origin is the centre of the bounding box in
// x and y and its bottom in z, in that Z-up frame; positions are stored as
// floats relative to it.
#include "models/model.hpp"

#include "city/feature_edges.hpp"
#include "core/error.hpp"

#include <tiny_gltf.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <type_traits>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <numeric>
#include <set>
#include <unordered_map>

namespace vedute::models {

namespace {

namespace fs = std::filesystem;

constexpr uint64_t kMaxFileBytes = 0xFFFFFFF0ull;   // tinygltf takes a 32-bit length
constexpr uint64_t kMaxTriangles = 20'000'000;      // output triangles (3 vertices each)
constexpr uint64_t kMaxUnbackedCount = 1ull << 24;  // elements of an accessor without a buffer view
constexpr uint64_t kMaxInstances = 1ull << 20;      // mesh instances (nodes and EXT_mesh_gpu_instancing)

constexpr double kMaxCoordinate = 1e12;           // |position| in the output frame (metres, say)

constexpr uint32_t kNoFeature = 0xffffffffu;

std::string oneLine(std::string s) {
    for (char& ch : s)
        if (ch == '\n' || ch == '\r' || ch == '\t') ch = ' ';
    std::string out;
    out.reserve(s.size());
    for (char ch : s) {
        if (ch == ' ' && (out.empty() || out.back() == ' ')) continue;
        out += ch;
    }
    while (!out.empty() && (out.back() == ' ' || out.back() == ';')) out.pop_back();
    return out;
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
    return s;
}

struct Ctx {
    std::string file;
    [[noreturn]] void fail(const std::string& what, const std::string& where = {}) const {
        std::string m = file + ": " + what;
        if (!where.empty()) m += " (" + where + ")";
        throw Error(oneLine(m), kExitUsage);
    }
};

uint32_t readU32(const uint8_t* p) {
    return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

std::vector<uint8_t> readFile(const Ctx& c, const std::string& path) {
    std::error_code ec;
    auto st = fs::status(path, ec);
    if (ec || !fs::exists(st)) c.fail("no such file");
    if (fs::is_directory(st)) c.fail("is a directory, not a glTF file");
    uint64_t size = fs::file_size(path, ec);
    if (ec) c.fail("cannot read: " + ec.message());
    if (size == 0) c.fail("empty file");
    if (size > kMaxFileBytes) c.fail("file too large (" + std::to_string(size) + " bytes; at most 4 GiB)");
    std::ifstream in(path, std::ios::binary);
    if (!in) c.fail("cannot open for reading");
    std::vector<uint8_t> bytes(size);
    in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(size));
    if (!in || uint64_t(in.gcount()) != size) c.fail("cannot read the whole file");
    return bytes;
}

// The JSON text and BIN chunk of a GLB, checked; unknown chunks are ignored.
struct GlbParts {
    std::string json;
    const uint8_t* bin = nullptr;
    uint64_t binSize = 0;
    bool hasBin = false;
};

GlbParts splitGlb(const Ctx& c, const std::vector<uint8_t>& b, std::vector<std::string>& warnings) {
    if (b.size() < 12) c.fail("truncated GLB: " + std::to_string(b.size()) + " bytes, the header alone needs 12", "GLB header");
    if (std::memcmp(b.data(), "glTF", 4) != 0) c.fail("not a binary glTF file (no 'glTF' magic at the start)", "GLB header");
    uint32_t version = readU32(b.data() + 4);
    if (version == 1) c.fail("GLB version 1 is glTF 1.0, which is not supported (only glTF 2.0)", "GLB header");
    if (version != 2) c.fail("unsupported GLB version " + std::to_string(version) + " (only 2)", "GLB header");
    uint64_t length = readU32(b.data() + 8);
    if (length > b.size())
        c.fail("truncated GLB: the header says " + std::to_string(length) + " bytes but the file has " +
                   std::to_string(b.size()),
               "GLB header");
    if (length < b.size())
        warnings.push_back(std::to_string(b.size() - length) + " bytes after the end of the GLB ignored");
    if (length < 20) c.fail("GLB without a JSON chunk (" + std::to_string(length) + " bytes)", "GLB header");
    GlbParts parts;
    bool hasJson = false;
    uint64_t off = 12;
    for (int chunk = 0; off < length; ++chunk) {
        std::string where = "GLB chunk " + std::to_string(chunk);
        if (length - off < 8) c.fail("truncated GLB chunk header at byte " + std::to_string(off), where);
        uint64_t len = readU32(b.data() + off);
        uint32_t type = readU32(b.data() + off + 4);
        if (len > length - off - 8)
            c.fail("GLB chunk of " + std::to_string(len) + " bytes runs past the end of the file (" +
                       std::to_string(length - off - 8) + " bytes left)",
                   where);
        const uint8_t* data = b.data() + off + 8;
        if (type == 0x4E4F534Au) {  // "JSON"
            if (chunk != 0) c.fail("the JSON chunk must be the first chunk", where);
            parts.json.assign(reinterpret_cast<const char*>(data), size_t(len));
            hasJson = true;
        } else if (type == 0x004E4942u) {  // "BIN\0"
            if (chunk != 1) {
                if (chunk == 0) c.fail("the first GLB chunk must be JSON, not BIN", where);
                warnings.push_back("extra or misplaced GLB BIN chunk " + std::to_string(chunk) + " ignored");
            } else {
                parts.bin = data;
                parts.binSize = len;
                parts.hasBin = true;
            }
        } else if (chunk == 0) {
            c.fail("the first GLB chunk must be JSON", where);
        }
        off += 8 + len;
    }
    if (!hasJson) c.fail("GLB without a JSON chunk", "GLB header");
    if (parts.json.find_first_not_of(" \t\r\n") == std::string::npos) c.fail("empty JSON chunk", "GLB chunk 0");
    return parts;
}

// A clean GLB for tinygltf: header, JSON chunk padded with spaces, BIN chunk
// (when not empty) padded with zeros.
std::vector<uint8_t> rebuildGlb(const GlbParts& p) {
    const uint64_t jsonLen = (p.json.size() + 3) & ~uint64_t(3);
    const uint64_t binLen = (p.binSize + 3) & ~uint64_t(3);
    const bool bin = p.hasBin && p.binSize > 0 && p.bin;
    const uint64_t total = 12 + 8 + jsonLen + (bin ? 8 + binLen : 0);
    std::vector<uint8_t> out(size_t(total), 0);
    auto put = [&](size_t at, uint32_t v) {
        for (int i = 0; i < 4; ++i) out[at + size_t(i)] = uint8_t(v >> (8 * i));
    };
    std::memcpy(out.data(), "glTF", 4);
    put(4, 2);
    put(8, uint32_t(total));
    put(12, uint32_t(jsonLen));
    put(16, 0x4E4F534Au);
    std::memcpy(out.data() + 20, p.json.data(), p.json.size());
    std::memset(out.data() + 20 + p.json.size(), ' ', size_t(jsonLen - p.json.size()));
    if (bin) {
        const size_t at = size_t(20 + jsonLen);
        put(at, uint32_t(binLen));
        put(at + 4, 0x004E4942u);
        std::memcpy(out.data() + at + 8, p.bin, size_t(p.binSize));
    }
    return out;
}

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

// Required extensions we can load correctly: geometry ones we implement,
// and appearance-only ones (materials, textures, lights) we ignore anyway.
bool supportedRequiredExtension(const std::string& e) {
    static const std::set<std::string> kKnown = {
        "KHR_mesh_quantization", "EXT_mesh_gpu_instancing", "CESIUM_RTC", "EXT_mesh_features",
        "EXT_structural_metadata", "EXT_instance_features", "CESIUM_primitive_outline", "KHR_lights_punctual",
        "KHR_animation_pointer", "KHR_xmp_json_ld", "KHR_xmp", "KHR_implicit_shapes"};
    if (kKnown.count(e)) return true;
    for (const char* prefix : {"KHR_materials_", "KHR_texture_", "EXT_texture_", "EXT_lights_"})
        if (e.rfind(prefix, 0) == 0) return true;
    return false;
}

void checkRequiredExtensions(const Ctx& c, const std::vector<std::string>& required) {
    for (const auto& e : required)
        if (!supportedRequiredExtension(e)) {
            std::string why;
            if (e == "KHR_draco_mesh_compression" || e == "EXT_meshopt_compression" || e == "KHR_meshopt_compression")
                why = " (compressed geometry; decompress it first, e.g. with gltf-transform)";
            c.fail("requires the unsupported extension " + e + why, "extensionsRequired");
        }
}

// After tinygltf refused a file: find a clearer cause in the JSON itself.
// The tinygltf errors as one line, repeated lines dropped.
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

// After tinygltf refused a file: the JSON, parsed again (a syntax error is
// reported here), checked for the causes we can name clearly.
nlohmann::json diagnoseParseFailure(const Ctx& c, const std::string& jsonText, const fs::path& baseDir,
                                    const GlbParts* glb) {
    const bool binary = glb != nullptr;
    nlohmann::json j = nlohmann::json::parse(jsonText, nullptr, false);
    if (j.is_discarded()) {
        try {
            nlohmann::json again = nlohmann::json::parse(jsonText);
        } catch (const nlohmann::json::parse_error& e) {
            std::string msg = e.what();
            auto pos = msg.find("] ");
            c.fail("invalid JSON: " + (pos == std::string::npos ? msg : msg.substr(pos + 2)),
                   binary ? "GLB JSON chunk" : "JSON");
        }
        c.fail("invalid JSON", binary ? "GLB JSON chunk" : "JSON");
    }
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
    if (j.contains("buffers") && j["buffers"].is_array()) {
        for (size_t i = 0; i < j["buffers"].size(); ++i) {
            const auto& b = j["buffers"][i];
            if (!b.is_object()) continue;
            std::string where = "buffers[" + std::to_string(i) + "]";
            uint64_t byteLength = b.contains("byteLength") && b["byteLength"].is_number_unsigned()
                                      ? b["byteLength"].get<uint64_t>()
                                      : 0;
            if (!b.contains("uri")) {
                if (!binary) c.fail("buffer " + std::to_string(i) + " has no uri (only a .glb can carry a buffer without one)", where);
                if (i != 0) c.fail("buffer " + std::to_string(i) + " has no uri; only buffer 0 can be the GLB BIN chunk", where);
                if (!glb->hasBin || glb->binSize == 0) c.fail("buffer 0 is the GLB BIN chunk, but the file has none", where);
                if (byteLength > glb->binSize)
                    c.fail("buffer 0 needs " + std::to_string(byteLength) + " bytes but the GLB BIN chunk has " +
                               std::to_string(glb->binSize),
                           where + ".byteLength");
                continue;
            }
            if (!b["uri"].is_string()) continue;
            std::string uri = b["uri"].get<std::string>();
            if (uri.rfind("data:", 0) == 0) {
                auto comma = uri.find(',');
                if (comma == std::string::npos || uri.rfind(";base64", comma) != comma - 7)
                    c.fail("buffer " + std::to_string(i) + " has a data: URI that is not base64 (not supported)", where + ".uri");
                uint64_t n = uri.size() - comma - 1;
                uint64_t pad = n >= 1 && uri.back() == '=' ? (n >= 2 && uri[uri.size() - 2] == '=' ? 2 : 1) : 0;
                uint64_t bytes = n / 4 * 3 - (n % 4 == 0 ? pad : 0);
                if (n % 4 != 0 || bytes < byteLength)
                    c.fail("buffer " + std::to_string(i) + " data: URI holds " + std::to_string(bytes) +
                               " bytes, byteLength says " + std::to_string(byteLength),
                           where + ".uri");
                continue;
            }
            if (uri.find("://") != std::string::npos)
                c.fail("buffer " + std::to_string(i) + " refers to '" + uri + "'; only relative file names are supported", where + ".uri");
            std::error_code ec;
            if (!fs::is_regular_file(baseDir / uri, ec))
                c.fail("buffer file '" + uri + "' not found next to the glTF file", where + ".uri");
        }
    }
    return j;
}

// ---- accessors ----------------------------------------------------------

int componentSize(int ct) {
    switch (ct) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
        case TINYGLTF_COMPONENT_TYPE_INT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
        default: return 0;
    }
}

const char* componentName(int ct) {
    switch (ct) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: return "byte";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "unsigned byte";
        case TINYGLTF_COMPONENT_TYPE_SHORT: return "short";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "unsigned short";
        case TINYGLTF_COMPONENT_TYPE_INT: return "int";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "unsigned int";
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return "float";
        default: return "unknown";
    }
}

int typeComponents(int t) {
    switch (t) {
        case TINYGLTF_TYPE_SCALAR: return 1;
        case TINYGLTF_TYPE_VEC2: return 2;
        case TINYGLTF_TYPE_VEC3: return 3;
        case TINYGLTF_TYPE_VEC4: return 4;
        case TINYGLTF_TYPE_MAT2: return 4;
        case TINYGLTF_TYPE_MAT3: return 9;
        case TINYGLTF_TYPE_MAT4: return 16;
        default: return 0;
    }
}

const char* typeName(int t) {
    switch (t) {
        case TINYGLTF_TYPE_SCALAR: return "SCALAR";
        case TINYGLTF_TYPE_VEC2: return "VEC2";
        case TINYGLTF_TYPE_VEC3: return "VEC3";
        case TINYGLTF_TYPE_VEC4: return "VEC4";
        case TINYGLTF_TYPE_MAT2: return "MAT2";
        case TINYGLTF_TYPE_MAT3: return "MAT3";
        case TINYGLTF_TYPE_MAT4: return "MAT4";
        default: return "unknown";
    }
}

// One component of type T; normalized integers map to [0, 1] or [-1, 1]
// (the most negative value clamps to -1, as the spec says).
template <class T>
double component(const uint8_t* p, bool normalized) {
    T v;
    std::memcpy(&v, p, sizeof v);
    if (!normalized || std::is_floating_point_v<T>) return double(v);
    return std::max(double(v) / double(std::numeric_limits<T>::max()), -1.0);
}

double readComponent(const uint8_t* p, int ct, bool normalized) {
    switch (ct) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: return component<int8_t>(p, normalized);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return component<uint8_t>(p, normalized);
        case TINYGLTF_COMPONENT_TYPE_SHORT: return component<int16_t>(p, normalized);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return component<uint16_t>(p, normalized);
        case TINYGLTF_COMPONENT_TYPE_INT: return component<int32_t>(p, normalized);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return component<uint32_t>(p, normalized);
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return component<float>(p, false);
        default: return 0.0;
    }
}

// The unit normal of the triangle as stored (float positions relative to
// the origin), so faces, feature edges and shading agree; false when it is
// degenerate. Not inlined: GCC 12 at -O3 (SLP vectorizer) otherwise computed
// it from the unrounded double positions, off by degrees on slivers.
[[gnu::noinline]] bool faceNormal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, glm::vec3& out) {
    glm::dvec3 e1 = glm::dvec3(b) - glm::dvec3(a), e2 = glm::dvec3(c) - glm::dvec3(a), e3 = glm::dvec3(c) - glm::dvec3(b);
    glm::dvec3 n = glm::cross(e1, e2);
    double len = glm::length(n);
    double maxEdge2 = std::max({glm::dot(e1, e1), glm::dot(e2, e2), glm::dot(e3, e3)});
    if (!(len > 1e-10 * maxEdge2)) return false;
    out = glm::vec3(n / len);
    return true;
}

struct MeshData;

struct PrimData {
    const std::vector<glm::vec3>* pos = nullptr;
    std::vector<uint32_t> tris;      // 3 position indices per triangle
    std::vector<uint32_t> features;  // per triangle (empty: no feature IDs)
    int propertyTable = -1;          // EXT_structural_metadata table of the feature IDs
    uint8_t hint = 0;                // colour hint (CityMesh::hintColors), 0: none
};

struct MeshData {
    std::vector<PrimData> prims;
    uint64_t triangles = 0;
    bool hasFeatures = false;
};

struct Instance {
    glm::dmat4 world;  // file coordinates to output (Z-up, RTC applied)
    bool flip = false;  // negative determinant: reverse the winding
    int node = -1, mesh = -1;
    std::string name;
};

class Loader {
public:
    Loader(const Ctx& c, const tinygltf::Model& m, const LoadOptions& opts, LoadedModel& out)
        : c_(c), m_(m), opts_(opts), out_(out) {}

    void run();

private:
    const Ctx& c_;
    const tinygltf::Model& m_;
    const LoadOptions& opts_;
    LoadedModel& out_;

    std::unordered_map<int, std::vector<glm::vec3>> posCache_;
    std::vector<std::unique_ptr<MeshData>> meshCache_;
    // A string property of an EXT_structural_metadata property table, checked, read on demand.
    struct StringTable {
        const uint8_t* values = nullptr;
        const uint8_t* offsets = nullptr;
        uint64_t valuesLen = 0, count = 0;
        int offsetSize = 0;
        std::string get(uint64_t i) const {
            if (!values || i >= count) return {};
            auto off = [&](uint64_t k) {
                uint64_t v = 0;
                for (int b = 0; b < offsetSize; ++b) v |= uint64_t(offsets[k * uint64_t(offsetSize) + uint64_t(b)]) << (8 * b);
                return v;
            };
            uint64_t a = off(i), e = off(i + 1);
            if (a > e || e > valuesLen) return {};
            return std::string(reinterpret_cast<const char*>(values + a), size_t(e - a));
        }
    };
    std::map<int, StringTable> tableNames_;
    std::map<int, uint8_t> materialHints_;  // material index -> MeshVertex::hint
    uint64_t pointLinePrims_ = 0, noPositionPrims_ = 0, unknownModePrims_ = 0, degenerate_ = 0;

    std::string accWhere(int acc) const { return "accessor " + std::to_string(acc); }

    // Start of `count` elements of `elem` bytes at `stride` from `offset` in
    // buffer view `viewIdx`, every byte checked to lie inside the view and its buffer.
    const uint8_t* checkedRange(int viewIdx, uint64_t offset, uint64_t stride, uint64_t elem, uint64_t count,
                                const std::string& what, const std::string& where) const {
        if (viewIdx < 0 || size_t(viewIdx) >= m_.bufferViews.size())
            c_.fail(what + " refers to buffer view " + std::to_string(viewIdx) + ", which does not exist", where);
        const auto& v = m_.bufferViews[size_t(viewIdx)];
        std::string vname = "buffer view " + std::to_string(viewIdx);
        if (v.buffer < 0 || size_t(v.buffer) >= m_.buffers.size())
            c_.fail(vname + " refers to buffer " + std::to_string(v.buffer) + ", which does not exist", where);
        const auto& b = m_.buffers[size_t(v.buffer)];
        uint64_t viewEnd;
        if (__builtin_add_overflow(uint64_t(v.byteOffset), uint64_t(v.byteLength), &viewEnd) || viewEnd > b.data.size())
            c_.fail(vname + " reads past the end of buffer " + std::to_string(v.buffer) + ": needs " +
                        std::to_string(v.byteOffset) + "+" + std::to_string(v.byteLength) + " bytes, the buffer has " +
                        std::to_string(b.data.size()),
                    where);
        if (count > 0) {
            uint64_t span, need;
            if (__builtin_mul_overflow(count - 1, stride, &span) || __builtin_add_overflow(span, elem, &need) ||
                __builtin_add_overflow(need, offset, &need) || need > v.byteLength)
                c_.fail(what + " reads past the end of " + vname + ": " + std::to_string(count) + " elements of " +
                            std::to_string(elem) + " bytes (stride " + std::to_string(stride) + ") from byte " +
                            std::to_string(offset) + ", the view has " + std::to_string(v.byteLength) + " bytes",
                        where);
        } else if (offset > v.byteLength) {
            c_.fail(what + " starts past the end of " + vname, where);
        }
        return b.data.data() + v.byteOffset + offset;
    }

    // Accessor `ai` decoded to count * components values of T (normalized
    // integers scaled), sparse substitution applied.
    template <class T>
    std::vector<T> decode(int ai, const std::string& where) const {
        const auto& a = m_.accessors[size_t(ai)];
        std::string what = accWhere(ai);
        int cs = componentSize(a.componentType);
        int nc = typeComponents(a.type);
        if (cs == 0) c_.fail(what + " has an invalid component type " + std::to_string(a.componentType), where);
        if (nc == 0) c_.fail(what + " has an invalid type", where);
        if (a.type == TINYGLTF_TYPE_MAT2 || a.type == TINYGLTF_TYPE_MAT3 || a.type == TINYGLTF_TYPE_MAT4)
            c_.fail(what + " is a matrix accessor, not expected here", where);
        uint64_t elem = uint64_t(cs) * uint64_t(nc);
        uint64_t count = a.count;
        std::vector<T> out;
        if (a.bufferView < 0) {
            if (count > kMaxUnbackedCount)
                c_.fail(what + " has no buffer view and an absurd count of " + std::to_string(count), where);
            out.assign(size_t(count * uint64_t(nc)), T(0));
        } else {
            if (size_t(a.bufferView) >= m_.bufferViews.size())
                c_.fail(what + " refers to buffer view " + std::to_string(a.bufferView) + ", which does not exist", where);
            const auto& view = m_.bufferViews[size_t(a.bufferView)];
            uint64_t stride = view.byteStride ? uint64_t(view.byteStride) : elem;
            if (stride < elem)
                c_.fail("buffer view " + std::to_string(a.bufferView) + " has byteStride " + std::to_string(stride) +
                            ", smaller than one element of " + what + " (" + std::to_string(elem) + " bytes)",
                        where);
            const uint8_t* p = checkedRange(a.bufferView, a.byteOffset, stride, elem, count, what, where);
            out.resize(size_t(count * uint64_t(nc)));
            for (uint64_t i = 0; i < count; ++i)
                for (int k = 0; k < nc; ++k)
                    out[size_t(i * uint64_t(nc) + uint64_t(k))] =
                        T(readComponent(p + i * stride + uint64_t(k * cs), a.componentType, a.normalized));
        }
        if (a.sparse.isSparse) {
            const auto& s = a.sparse;
            std::string sw = what + " sparse";
            if (s.count < 0 || uint64_t(s.count) > count)
                c_.fail(sw + " count " + std::to_string(s.count) + " exceeds the accessor count " + std::to_string(count), where);
            if (s.indices.byteOffset < 0 || s.values.byteOffset < 0) c_.fail(sw + " has a negative byteOffset", where);
            int ics = componentSize(s.indices.componentType);
            if (s.indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
                s.indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
                s.indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
                c_.fail(sw + " indices have component type " + componentName(s.indices.componentType) +
                            " (expected an unsigned integer type)",
                        where);
            uint64_t n = uint64_t(s.count);
            const uint8_t* ip = checkedRange(s.indices.bufferView, uint64_t(s.indices.byteOffset), uint64_t(ics),
                                             uint64_t(ics), n, sw + " indices", where);
            const uint8_t* vp =
                checkedRange(s.values.bufferView, uint64_t(s.values.byteOffset), elem, elem, n, sw + " values", where);
            for (uint64_t i = 0; i < n; ++i) {
                uint64_t idx = uint64_t(readComponent(ip + i * uint64_t(ics), s.indices.componentType, false));
                if (idx >= count)
                    c_.fail(sw + " index " + std::to_string(idx) + " out of range (the accessor has " +
                                std::to_string(count) + " elements)",
                            where);
                for (int k = 0; k < nc; ++k)
                    out[size_t(idx * uint64_t(nc) + uint64_t(k))] =
                        T(readComponent(vp + i * elem + uint64_t(k * cs), a.componentType, a.normalized));
            }
        }
        return out;
    }

    int checkAccessorIndex(int ai, const std::string& what, const std::string& where) const {
        if (ai < 0 || size_t(ai) >= m_.accessors.size())
            c_.fail(what + " refers to accessor " + std::to_string(ai) + ", which does not exist", where);
        return ai;
    }

    const std::vector<glm::vec3>& positions(int ai, const std::string& where) {
        auto it = posCache_.find(ai);
        if (it != posCache_.end()) return it->second;
        const auto& a = m_.accessors[size_t(ai)];
        if (a.type != TINYGLTF_TYPE_VEC3)
            c_.fail("POSITION " + accWhere(ai) + " is " + typeName(a.type) + ", expected VEC3", where);
        int ct = a.componentType;
        if (ct != TINYGLTF_COMPONENT_TYPE_FLOAT && ct != TINYGLTF_COMPONENT_TYPE_BYTE &&
            ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && ct != TINYGLTF_COMPONENT_TYPE_SHORT &&
            ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT)
            c_.fail("POSITION " + accWhere(ai) + " has component type " + componentName(ct) +
                        " (expected float, or 8/16-bit integers as in KHR_mesh_quantization)",
                    where);
        std::vector<float> flat = decode<float>(ai, where);
        std::vector<glm::vec3> pos(flat.size() / 3);
        for (size_t i = 0; i < pos.size(); ++i) {
            pos[i] = {flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]};
            if (!std::isfinite(pos[i].x) || !std::isfinite(pos[i].y) || !std::isfinite(pos[i].z))
                c_.fail("POSITION " + accWhere(ai) + " vertex " + std::to_string(i) + " is NaN or infinite", where);
        }
        return posCache_.emplace(ai, std::move(pos)).first->second;
    }

    std::vector<uint32_t> indices(int ai, size_t vertexCount, const std::string& where) const {
        const auto& a = m_.accessors[size_t(ai)];
        if (a.type != TINYGLTF_TYPE_SCALAR)
            c_.fail("indices " + accWhere(ai) + " is " + typeName(a.type) + ", expected SCALAR", where);
        if (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
            a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
            a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
            c_.fail("indices " + accWhere(ai) + " has component type " + componentName(a.componentType) +
                        " (expected unsigned byte, short or int)",
                    where);
        if (a.normalized) c_.fail("indices " + accWhere(ai) + " must not be normalized", where);
        std::vector<uint32_t> idx = decode<uint32_t>(ai, where);
        for (size_t i = 0; i < idx.size(); ++i)
            if (idx[i] >= vertexCount)
                c_.fail("index " + std::to_string(idx[i]) + " out of range: POSITION has " +
                            std::to_string(vertexCount) + " vertices (element " + std::to_string(i) + " of " +
                            accWhere(ai) + ")",
                        where);
        return idx;
    }

    const StringTable& propertyTableNames(int table);
    uint8_t materialHint(int material);
    const MeshData& meshData(int mi);
    void checkNodeGraph();
    void collectInstances(std::vector<Instance>& inst);
    glm::dmat4 localTransform(int ni) const;
    void addInstancing(int ni, const Instance& base, std::vector<Instance>& inst);
    std::string instanceName(int ni) const;
};

// Names of the features of an EXT_structural_metadata property table: its
// string property named like an id (or its first string property); empty
// when there is none or it cannot be read (names are a nicety, not an error).
const Loader::StringTable& Loader::propertyTableNames(int table) {
    auto it = tableNames_.find(table);
    if (it != tableNames_.end()) return it->second;
    StringTable& names = tableNames_[table];
    auto ext = m_.extensions.find("EXT_structural_metadata");
    if (ext == m_.extensions.end() || !ext->second.IsObject()) return names;
    const auto& tables = ext->second.Get("propertyTables");
    if (!tables.IsArray() || table < 0 || size_t(table) >= tables.ArrayLen()) return names;
    const auto& t = tables.Get(table);
    if (!t.IsObject() || !t.Get("count").IsNumber() || !t.Get("properties").IsObject()) return names;
    double countD = t.Get("count").GetNumberAsDouble();
    if (!(countD >= 0 && countD < 4294967295.0)) return names;
    uint64_t count = uint64_t(countD);
    const auto& props = t.Get("properties");
    std::string chosen;
    for (const char* pref : {"identificatie", "id", "gml_id", "name", "objectid", "identifier"})
        if (props.Has(pref) && props.Get(pref).IsObject() && props.Get(pref).Has("stringOffsets") &&
            !props.Get(pref).Has("arrayOffsets")) {
            chosen = pref;
            break;
        }
    if (chosen.empty())
        for (const auto& k : props.Keys())
            if (props.Get(k).IsObject() && props.Get(k).Has("stringOffsets") && !props.Get(k).Has("arrayOffsets")) {
                chosen = k;
                break;
            }
    if (chosen.empty()) return names;
    const auto& p = props.Get(chosen);
    if (!p.Get("values").IsNumber() || !p.Get("stringOffsets").IsNumber()) return names;
    int valuesView = p.Get("values").GetNumberAsInt();
    int offsetsView = p.Get("stringOffsets").GetNumberAsInt();
    std::string offType = p.Get("stringOffsetType").IsString() ? p.Get("stringOffsetType").Get<std::string>() : "UINT32";
    int os = offType == "UINT8" ? 1 : offType == "UINT16" ? 2 : offType == "UINT32" ? 4 : offType == "UINT64" ? 8 : 0;
    if (os == 0) return names;
    try {
        std::string where = "EXT_structural_metadata property table " + std::to_string(table);
        if (valuesView < 0 || size_t(valuesView) >= m_.bufferViews.size()) return names;
        uint64_t valuesLen = m_.bufferViews[size_t(valuesView)].byteLength;
        names.values = checkedRange(valuesView, 0, 1, 1, valuesLen, "string values", where);
        names.offsets = checkedRange(offsetsView, 0, uint64_t(os), uint64_t(os), count + 1, "string offsets", where);
        names.valuesLen = valuesLen;
        names.count = count;
        names.offsetSize = os;
    } catch (const Error&) {
        names = StringTable();
    }
    return names;
}

// The colour hint of a material: its pbrMetallicRoughness.baseColorFactor
// (linear RGB; alpha ignored), an index into the mesh's hintColors. A
// baseColorTexture is not decoded: the factor alone is the hint (the
// texture's colours do not show through). KHR_materials_* are ignored.
// White, the factor's default (and what a primitive without material
// means), gives no hint: it says nothing about the colour, and hinting it
// would wash the style's tones grey. A missing or unreadable material (one
// dropped because it did not parse) gives no hint either. Distinct colours
// get entries in order of first use; beyond kMaxHintColors, a new colour
// maps to the nearest existing entry (Euclidean distance in linear RGB).
uint8_t Loader::materialHint(int material) {
    if (material < 0 || size_t(material) >= m_.materials.size()) return 0;
    auto it = materialHints_.find(material);
    if (it != materialHints_.end()) return it->second;
    uint8_t& hint = materialHints_[material];
    const std::vector<double>& f = m_.materials[size_t(material)].pbrMetallicRoughness.baseColorFactor;
    if (f.size() < 3) return hint = 0;
    glm::vec3 c;
    for (int k = 0; k < 3; ++k) {
        double v = f[size_t(k)];
        if (!std::isfinite(v)) return hint = 0;
        c[k] = float(std::clamp(v, 0.0, 1.0));
    }
    if (c == glm::vec3(1.0f)) return hint = 0;
    std::vector<glm::vec3>& table = out_.mesh.hintColors;
    for (size_t i = 0; i < table.size(); ++i)
        if (table[i] == c) return hint = uint8_t(i + 1);
    if (table.size() < city::kMaxHintColors) {
        table.push_back(c);
        return hint = uint8_t(table.size());
    }
    size_t best = 0;
    float bestD = std::numeric_limits<float>::infinity();
    for (size_t i = 0; i < table.size(); ++i) {
        glm::vec3 d = table[i] - c;
        float d2 = glm::dot(d, d);
        if (d2 < bestD) {
            bestD = d2;
            best = i;
        }
    }
    return hint = uint8_t(best + 1);
}

const MeshData& Loader::meshData(int mi) {
    if (meshCache_[size_t(mi)]) return *meshCache_[size_t(mi)];
    auto md = std::make_unique<MeshData>();
    const auto& mesh = m_.meshes[size_t(mi)];
    for (size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
        const auto& prim = mesh.primitives[pi];
        std::string where = "mesh " + std::to_string(mi) + " primitive " + std::to_string(pi);
        int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
        if (mode == TINYGLTF_MODE_POINTS || mode == TINYGLTF_MODE_LINE || mode == TINYGLTF_MODE_LINE_LOOP ||
            mode == TINYGLTF_MODE_LINE_STRIP) {
            ++pointLinePrims_;
            continue;
        }
        if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
            mode != TINYGLTF_MODE_TRIANGLE_FAN) {
            ++unknownModePrims_;
            continue;
        }
        auto posIt = prim.attributes.find("POSITION");
        if (posIt == prim.attributes.end()) {
            ++noPositionPrims_;
            continue;
        }
        int pa = checkAccessorIndex(posIt->second, "POSITION", where + ", POSITION");
        if (m_.accessors[size_t(pa)].bufferView < 0 && !m_.accessors[size_t(pa)].sparse.isSparse &&
            (prim.extensions.count("KHR_draco_mesh_compression") || prim.extensions.count("EXT_meshopt_compression")))
            c_.fail("compressed primitive (KHR_draco_mesh_compression) without uncompressed data is not supported",
                    where);
        PrimData pd;
        pd.pos = &positions(pa, where + ", POSITION");
        pd.hint = materialHint(prim.material);
        size_t nv = pd.pos->size();
        std::vector<uint32_t> idx;
        if (prim.indices >= 0) {
            int ia = checkAccessorIndex(prim.indices, "indices", where + ", indices");
            idx = indices(ia, nv, where + ", indices");
        } else {
            idx.resize(nv);
            std::iota(idx.begin(), idx.end(), 0u);
        }
        size_t n = idx.size();
        if (mode == TINYGLTF_MODE_TRIANGLES) {
            pd.tris.assign(idx.begin(), idx.begin() + ptrdiff_t(n - n % 3));
        } else if (n >= 3) {
            pd.tris.reserve((n - 2) * 3);
            for (size_t i = 0; i + 2 < n; ++i) {
                if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
                    // Every other triangle reversed so all keep the first one's winding.
                    bool odd = i % 2 == 1;
                    pd.tris.insert(pd.tris.end(), {idx[i], idx[i + (odd ? 2 : 1)], idx[i + (odd ? 1 : 2)]});
                } else {
                    pd.tris.insert(pd.tris.end(), {idx[i + 1], idx[i + 2], idx[0]});
                }
            }
        }
        // EXT_mesh_features: the first feature ID set given by a vertex attribute.
        auto fe = prim.extensions.find("EXT_mesh_features");
        if (fe != prim.extensions.end() && fe->second.IsObject() && fe->second.Get("featureIds").IsArray()) {
            const auto& ids = fe->second.Get("featureIds");
            for (size_t k = 0; k < ids.ArrayLen(); ++k) {
                const auto& f = ids.Get(int(k));
                if (!f.IsObject() || !f.Get("attribute").IsNumber()) continue;
                int attr = f.Get("attribute").GetNumberAsInt();
                auto at = prim.attributes.find("_FEATURE_ID_" + std::to_string(attr));
                if (at == prim.attributes.end()) continue;
                std::string fw = where + ", _FEATURE_ID_" + std::to_string(attr);
                int fa = checkAccessorIndex(at->second, "_FEATURE_ID_" + std::to_string(attr), fw);
                const auto& acc = m_.accessors[size_t(fa)];
                if (acc.type != TINYGLTF_TYPE_SCALAR || acc.count != nv) continue;
                std::vector<double> fid = decode<double>(fa, fw);
                double nullId = f.Get("nullFeatureId").IsNumber() ? f.Get("nullFeatureId").GetNumberAsDouble() : -1.0;
                pd.features.resize(pd.tris.size() / 3);
                for (size_t t = 0; t < pd.features.size(); ++t) {
                    double v = fid[pd.tris[3 * t]];
                    bool ok = std::isfinite(v) && v >= 0 && v < 4294967295.0 && v == std::floor(v) && v != nullId;
                    pd.features[t] = ok ? uint32_t(v) : kNoFeature;
                }
                pd.propertyTable = f.Get("propertyTable").IsNumber() ? f.Get("propertyTable").GetNumberAsInt() : -1;
                md->hasFeatures = true;
                break;
            }
        }
        md->triangles += pd.tris.size() / 3;
        md->prims.push_back(std::move(pd));
    }
    meshCache_[size_t(mi)] = std::move(md);
    return *meshCache_[size_t(mi)];
}

glm::dmat4 Loader::localTransform(int ni) const {
    const auto& n = m_.nodes[size_t(ni)];
    std::string where = "node " + std::to_string(ni);
    auto finite = [&](const std::vector<double>& v, const char* what) {
        for (double x : v)
            if (!std::isfinite(x)) c_.fail(std::string(what) + " has a NaN or infinite value", where);
    };
    if (!n.matrix.empty()) {
        if (n.matrix.size() != 16)
            c_.fail("matrix has " + std::to_string(n.matrix.size()) + " values, expected 16", where);
        finite(n.matrix, "matrix");
        return glm::make_mat4(n.matrix.data());  // column-major, as glTF
    }
    glm::dmat4 m(1.0);
    if (!n.translation.empty()) {
        if (n.translation.size() != 3) c_.fail("translation needs 3 values", where);
        finite(n.translation, "translation");
        m = glm::translate(m, glm::dvec3(n.translation[0], n.translation[1], n.translation[2]));
    }
    if (!n.rotation.empty()) {
        if (n.rotation.size() != 4) c_.fail("rotation needs 4 values", where);
        finite(n.rotation, "rotation");
        glm::dquat q(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);  // glTF: x, y, z, w
        double len = glm::length(q);
        if (len < 1e-12) c_.fail("rotation is a zero quaternion", where);
        m = m * glm::mat4_cast(q / len);
    }
    if (!n.scale.empty()) {
        if (n.scale.size() != 3) c_.fail("scale needs 3 values", where);
        finite(n.scale, "scale");
        m = glm::scale(m, glm::dvec3(n.scale[0], n.scale[1], n.scale[2]));
    }
    return m;
}

std::string Loader::instanceName(int ni) const {
    const auto& n = m_.nodes[size_t(ni)];
    if (!n.name.empty()) return n.name;
    if (n.mesh >= 0 && size_t(n.mesh) < m_.meshes.size() && !m_.meshes[size_t(n.mesh)].name.empty())
        return m_.meshes[size_t(n.mesh)].name;
    return "node " + std::to_string(ni);
}

// EXT_mesh_gpu_instancing: one instance per TRANSLATION/ROTATION/SCALE element.
void Loader::addInstancing(int ni, const Instance& base, std::vector<Instance>& inst) {
    const auto& ext = m_.nodes[size_t(ni)].extensions.at("EXT_mesh_gpu_instancing");
    std::string where = "node " + std::to_string(ni) + ", EXT_mesh_gpu_instancing";
    const auto& attrs = ext.IsObject() ? ext.Get("attributes") : tinygltf::Value();
    if (!attrs.IsObject()) c_.fail("no attributes", where);
    std::vector<double> t, r, s;
    int64_t count = -1;
    auto read = [&](const char* name, int comps, std::vector<double>& out) {
        if (!attrs.Has(name)) return;
        if (!attrs.Get(name).IsNumber()) c_.fail(std::string(name) + " is not an accessor index", where);
        int ai = checkAccessorIndex(attrs.Get(name).GetNumberAsInt(), name, where);
        const auto& a = m_.accessors[size_t(ai)];
        if (typeComponents(a.type) != comps || a.type == TINYGLTF_TYPE_MAT2)
            c_.fail(std::string(name) + " " + accWhere(ai) + " is " + typeName(a.type), where);
        if (a.count > kMaxInstances) c_.fail(std::string(name) + " has too many instances (" + std::to_string(a.count) + ")", where);
        if (count >= 0 && int64_t(a.count) != count) c_.fail("TRANSLATION, ROTATION and SCALE counts differ", where);
        count = int64_t(a.count);
        out = decode<double>(ai, where + " " + name);
        for (double v : out)
            if (!std::isfinite(v)) c_.fail(std::string(name) + " has a NaN or infinite value", where);
    };
    read("TRANSLATION", 3, t);
    read("ROTATION", 4, r);
    read("SCALE", 3, s);
    if (count < 0) c_.fail("none of TRANSLATION, ROTATION, SCALE given", where);
    if (inst.size() + uint64_t(count) > kMaxInstances)
        c_.fail("more than " + std::to_string(kMaxInstances) + " mesh instances, too many to load", where);
    for (int64_t i = 0; i < count; ++i) {
        size_t k = size_t(i);
        glm::dmat4 m(1.0);
        if (!t.empty()) m = glm::translate(m, glm::dvec3(t[3 * k], t[3 * k + 1], t[3 * k + 2]));
        if (!r.empty()) {
            glm::dquat q(r[4 * k + 3], r[4 * k], r[4 * k + 1], r[4 * k + 2]);
            double len = glm::length(q);
            if (len > 1e-12) m = m * glm::mat4_cast(q / len);
        }
        if (!s.empty()) m = glm::scale(m, glm::dvec3(s[3 * k], s[3 * k + 1], s[3 * k + 2]));
        Instance in = base;
        in.world = base.world * m;
        in.flip = glm::determinant(glm::dmat3(in.world)) < 0.0;
        in.name = base.name + " #" + std::to_string(i);
        inst.push_back(std::move(in));
    }
}

// Children must exist; no cycles; a node has one parent at most.
void Loader::checkNodeGraph() {
    const size_t nn = m_.nodes.size();
    std::vector<int> parent(nn, -1);
    for (size_t i = 0; i < nn; ++i)
        for (int ch : m_.nodes[i].children) {
            if (ch < 0 || size_t(ch) >= nn)
                c_.fail("child " + std::to_string(ch) + " does not exist", "node " + std::to_string(i));
        }
    {
        // Iterative depth-first search over all nodes: 0 new, 1 on the path, 2 done.
        std::vector<uint8_t> state(nn, 0);
        std::vector<std::pair<int, size_t>> stack;
        for (size_t s = 0; s < nn; ++s) {
            if (state[s]) continue;
            stack.push_back({int(s), 0});
            state[s] = 1;
            while (!stack.empty()) {
                auto& [node, next] = stack.back();
                const auto& ch = m_.nodes[size_t(node)].children;
                if (next < ch.size()) {
                    int child = ch[next++];
                    if (state[size_t(child)] == 1) {
                        std::string loop;
                        bool on = false;
                        for (const auto& e : stack) {
                            if (e.first == child) on = true;
                            if (on) loop += "node " + std::to_string(e.first) + " -> ";
                        }
                        c_.fail("node cycle: " + loop + "node " + std::to_string(child), "nodes");
                    }
                    if (state[size_t(child)] == 0) {
                        state[size_t(child)] = 1;
                        stack.push_back({child, 0});
                    }
                } else {
                    state[size_t(node)] = 2;
                    stack.pop_back();
                }
            }
        }
    }
    for (size_t i = 0; i < nn; ++i)
        for (int ch : m_.nodes[i].children) {
            if (parent[size_t(ch)] >= 0 && parent[size_t(ch)] != int(i))
                c_.fail("node " + std::to_string(ch) + " has two parents, nodes " + std::to_string(parent[size_t(ch)]) +
                            " and " + std::to_string(i) + " (the hierarchy must be a tree)",
                        "nodes");
            parent[size_t(ch)] = int(i);
        }

}

void Loader::collectInstances(std::vector<Instance>& inst) {
    const size_t nn = m_.nodes.size();
    std::vector<int> parent(nn, -1);
    for (size_t i = 0; i < nn; ++i)
        for (int ch : m_.nodes[i].children) parent[size_t(ch)] = int(i);

    // Roots: the default scene, else every scene, else every parentless node.
    std::vector<int> roots;
    std::string rootWhere;
    if (m_.defaultScene >= 0) {
        if (size_t(m_.defaultScene) >= m_.scenes.size())
            c_.fail("default scene " + std::to_string(m_.defaultScene) + " does not exist", "scene");
        roots = m_.scenes[size_t(m_.defaultScene)].nodes;
        rootWhere = "scene " + std::to_string(m_.defaultScene);
    } else if (!m_.scenes.empty()) {
        for (const auto& s : m_.scenes) roots.insert(roots.end(), s.nodes.begin(), s.nodes.end());
        rootWhere = "scenes";
    } else {
        for (size_t i = 0; i < nn; ++i)
            if (parent[i] < 0) roots.push_back(int(i));
        rootWhere = "nodes";
    }
    for (int r : roots)
        if (r < 0 || size_t(r) >= nn) c_.fail("root node " + std::to_string(r) + " does not exist", rootWhere);

    // Z-up output frame: the Y-up conversion and the RTC centre.
    bool zUp = opts_.zUp.value_or(false);
    if (!opts_.zUp) {
        std::string why;
        const auto& ex = m_.asset.extras;
        if (ex.IsObject())
            for (const char* k : {"upAxis", "up_axis", "up", "upaxis"}) {
                if (!ex.Get(k).IsString()) continue;
                std::string v = lower(ex.Get(k).Get<std::string>());
                if (v == "z" || v == "+z" || v == "z_up" || v == "z-up") {
                    zUp = true;
                    why = std::string("asset.extras.") + k + " says Z";
                }
            }
        if (lower(m_.asset.generator).find("cityjson2gltf") != std::string::npos) {
            zUp = true;
            why = "its generator '" + m_.asset.generator + "' writes Z-up coordinates";
        }
        if (zUp) out_.warnings.push_back("read as Z-up, not rotated: " + why + " (set the up axis to override)");
    }
    glm::dmat4 frame(1.0);
    if (!zUp) {
        // (x, y, z) -> (x, -z, y): glTF's +Y becomes +Z, +Z becomes -Y.
        frame = glm::dmat4(glm::dvec4(1, 0, 0, 0), glm::dvec4(0, 0, 1, 0), glm::dvec4(0, -1, 0, 0), glm::dvec4(0, 0, 0, 1));
    }
    auto rtc = m_.extensions.find("CESIUM_RTC");
    if (rtc != m_.extensions.end() && rtc->second.IsObject() && rtc->second.Get("center").IsArray() &&
        rtc->second.Get("center").ArrayLen() == 3) {
        glm::dvec3 centre;
        for (int k = 0; k < 3; ++k) {
            const auto& v = rtc->second.Get("center").Get(k);
            if (!v.IsNumber() || !std::isfinite(v.GetNumberAsDouble())) c_.fail("center is not 3 numbers", "CESIUM_RTC");
            centre[k] = v.GetNumberAsDouble();
        }
        frame = glm::translate(glm::dmat4(1.0), centre) * frame;
    }

    // Walk the trees (each node once: a node listed as a root and also as a
    // child is drawn once).
    std::vector<uint8_t> seen(nn, 0);
    std::vector<std::pair<int, glm::dmat4>> stack;
    std::set<int> rootSet;
    for (int r : roots) {
        if (!rootSet.insert(r).second || seen[size_t(r)]) continue;
        stack.push_back({r, frame});
        while (!stack.empty()) {
            auto [ni, parentM] = stack.back();
            stack.pop_back();
            if (seen[size_t(ni)]) continue;
            seen[size_t(ni)] = 1;
            glm::dmat4 world = parentM * localTransform(ni);
            const auto& node = m_.nodes[size_t(ni)];
            if (node.mesh >= 0) {
                if (size_t(node.mesh) >= m_.meshes.size())
                    c_.fail("mesh " + std::to_string(node.mesh) + " does not exist", "node " + std::to_string(ni));
                Instance in;
                in.world = world;
                in.flip = glm::determinant(glm::dmat3(world)) < 0.0;
                in.node = ni;
                in.mesh = node.mesh;
                in.name = instanceName(ni);
                if (node.extensions.count("EXT_mesh_gpu_instancing")) addInstancing(ni, in, inst);
                else inst.push_back(std::move(in));
                if (inst.size() > kMaxInstances)
                    c_.fail("more than " + std::to_string(kMaxInstances) + " mesh instances, too many to load",
                            "node " + std::to_string(ni));
            }
            for (auto it = node.children.rbegin(); it != node.children.rend(); ++it) stack.push_back({*it, world});
        }
    }
    // No scenes and no nodes: draw every mesh once, untransformed.
    if (m_.scenes.empty() && nn == 0)
        for (size_t mi = 0; mi < m_.meshes.size(); ++mi) {
            Instance in;
            in.world = frame;
            in.mesh = int(mi);
            in.name = m_.meshes[mi].name.empty() ? "mesh " + std::to_string(mi) : m_.meshes[mi].name;
            inst.push_back(std::move(in));
        }
}

void Loader::run() {
    if (m_.asset.version.rfind("2.", 0) != 0)
        c_.fail("glTF version " + m_.asset.version + " is not supported (only 2.x)", "asset.version");
    if (!m_.asset.minVersion.empty() && m_.asset.minVersion.rfind("2.0", 0) != 0)
        c_.fail("needs glTF " + m_.asset.minVersion + " (only 2.0 is supported)", "asset.minVersion");
    checkRequiredExtensions(c_, m_.extensionsRequired);
    checkNodeGraph();
    if (m_.meshes.empty()) c_.fail("no meshes, nothing to draw", "meshes");
    meshCache_.resize(m_.meshes.size());

    std::vector<Instance> inst;
    collectInstances(inst);
    if (inst.empty()) c_.fail("no node of the scene has a mesh, nothing to draw", "nodes");

    // Decode every used mesh once; count the output. Instancing can make a
    // small file expand without bound: besides the absolute cap, allow at
    // most 4 triangles per byte of buffer data (real models: far fewer).
    uint64_t dataBytes = 0;
    for (const auto& b : m_.buffers) dataBytes += b.data.size();
    const uint64_t limit = std::min<uint64_t>(kMaxTriangles, std::max<uint64_t>(2'000'000, 4 * (dataBytes + 4096)));
    uint64_t total = 0;
    for (const auto& in : inst) {
        total += meshData(in.mesh).triangles;
        if (total > limit)
            c_.fail("more than " + std::to_string(limit) + " triangles (" + std::to_string(inst.size()) +
                        " mesh instances), too large to load for a file of this size",
                    "node " + std::to_string(in.node));
    }
    if (pointLinePrims_) out_.warnings.push_back(std::to_string(pointLinePrims_) + " point/line primitives skipped");
    if (noPositionPrims_) out_.warnings.push_back(std::to_string(noPositionPrims_) + " primitives without POSITION skipped");
    if (unknownModePrims_)
        out_.warnings.push_back(std::to_string(unknownModePrims_) + " primitives with an unknown mode skipped");
    if (total == 0) {
        std::string why;
        if (pointLinePrims_) why += ", " + std::to_string(pointLinePrims_) + " point/line primitives";
        if (noPositionPrims_) why += ", " + std::to_string(noPositionPrims_) + " primitives without POSITION";
        if (unknownModePrims_) why += ", " + std::to_string(unknownModePrims_) + " primitives with an unknown mode";
        c_.fail("no triangles, nothing to draw" + (why.empty() ? std::string() : " (only" + why.substr(1) + ")"), "meshes");
    }

    // Pass 1: bounds in double, for the origin.
    auto xf = [](const Instance& in, glm::vec3 p) { return glm::dvec3(in.world * glm::dvec4(glm::dvec3(p), 1.0)); };
    glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    for (const auto& in : inst) {
        const MeshData& md = meshData(in.mesh);
        for (const auto& pd : md.prims)
            for (uint32_t v : pd.tris) {
                glm::dvec3 w = xf(in, (*pd.pos)[v]);
                lo = glm::min(lo, w);
                hi = glm::max(hi, w);
            }
    }
    if (!std::isfinite(lo.x + lo.y + lo.z + hi.x + hi.y + hi.z))
        c_.fail("node transforms make the positions infinite", "nodes");
    double reach = std::max(glm::length(lo), glm::length(hi));
    if (reach > kMaxCoordinate)
        c_.fail("positions reach " + std::to_string(reach) + ", beyond " + std::to_string(kMaxCoordinate) +
                    " (absurd POSITION values or node transforms)",
                "nodes");
    glm::dvec3 origin((lo.x + hi.x) * 0.5, (lo.y + hi.y) * 0.5, lo.z);
    out_.origin = origin;

    // Pass 2: objects, one per instance (or per feature of an instance).
    city::CityMesh& mesh = out_.mesh;
    mesh.vertices.reserve(size_t(total * 3));
    mesh.indices.reserve(size_t(total * 3));
    city::FeatureEdgeOptions feo;
    feo.creaseAngleDeg = opts_.creaseAngleDeg;
    std::vector<glm::vec3> objPos;
    std::vector<uint32_t> objIdx;
    bool haveBounds = false;

    struct TriRef {
        uint32_t feature;
        uint32_t prim;
        uint32_t tri;
    };
    std::vector<TriRef> refs;
    for (const auto& in : inst) {
        const MeshData& md = meshData(in.mesh);
        refs.clear();
        for (uint32_t p = 0; p < md.prims.size(); ++p) {
            const auto& pd = md.prims[p];
            for (uint32_t t = 0; t < pd.tris.size() / 3; ++t)
                refs.push_back({pd.features.empty() ? kNoFeature : pd.features[t], p, t});
        }
        if (md.hasFeatures)
            std::stable_sort(refs.begin(), refs.end(), [](const TriRef& a, const TriRef& b) { return a.feature < b.feature; });
        size_t g = 0;
        while (g < refs.size()) {
            size_t gEnd = g;
            while (gEnd < refs.size() && refs[gEnd].feature == refs[g].feature) ++gEnd;
            uint32_t feature = refs[g].feature;
            std::string name = in.name;
            if (md.hasFeatures && feature != kNoFeature) {
                const auto& pd = md.prims[refs[g].prim];
                std::string id = pd.propertyTable >= 0 ? propertyTableNames(pd.propertyTable).get(feature) : std::string();
                name = !id.empty() ? id : in.name + " feature " + std::to_string(feature);
            }
            objPos.clear();
            objIdx.clear();
            const uint32_t object = uint32_t(mesh.buildings.size());
            city::BuildingRange range;
            range.firstIndex = uint32_t(mesh.indices.size());
            for (size_t k = g; k < gEnd; ++k) {
                const auto& pd = md.prims[refs[k].prim];
                const uint32_t* t = &pd.tris[size_t(refs[k].tri) * 3];
                glm::dvec3 a = xf(in, (*pd.pos)[t[0]]) - origin;
                glm::dvec3 b = xf(in, (*pd.pos)[t[1]]) - origin;
                glm::dvec3 cc = xf(in, (*pd.pos)[t[2]]) - origin;
                if (in.flip) std::swap(b, cc);
                glm::vec3 fa(a), fb(b), fc(cc), fn;
                if (!faceNormal(fa, fb, fc, fn)) {
                    ++degenerate_;
                    continue;
                }
                city::SurfaceClass sc = guessSurface(fn);
                uint32_t base = uint32_t(mesh.vertices.size());
                uint32_t local = uint32_t(objPos.size());
                for (const glm::vec3& p : {fa, fb, fc}) {
                    mesh.vertices.push_back({p, fn, sc, false, object, pd.hint});
                    objPos.push_back(p);
                    if (!haveBounds) {
                        mesh.boundsMin = mesh.boundsMax = p;
                        haveBounds = true;
                    }
                    mesh.boundsMin = glm::min(mesh.boundsMin, p);
                    mesh.boundsMax = glm::max(mesh.boundsMax, p);
                }
                mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2});
                objIdx.insert(objIdx.end(), {local, local + 1, local + 2});
            }
            g = gEnd;
            if (objIdx.empty()) continue;
            range.indexCount = uint32_t(mesh.indices.size()) - range.firstIndex;
            range.firstEdge = uint32_t(mesh.edges.size());
            // Edges are found around the object's own centre: the weld grid's
            // cells are a fraction of the object's size, so far from the
            // model's origin their indices would overflow.
            glm::vec3 olo = objPos[0], ohi = objPos[0];
            for (const glm::vec3& p : objPos) {
                olo = glm::min(olo, p);
                ohi = glm::max(ohi, p);
            }
            const glm::vec3 centre = (olo + ohi) * 0.5f;
            for (glm::vec3& p : objPos) p -= centre;
            city::appendFeatureEdges(objPos, objIdx, object, feo, mesh.edges);
            for (size_t e = range.firstEdge; e < mesh.edges.size(); ++e) {
                mesh.edges[e].p0 += centre;
                mesh.edges[e].p1 += centre;
            }
            range.edgeCount = uint32_t(mesh.edges.size()) - range.firstEdge;
            mesh.buildings.push_back(range);
            out_.objectNames.push_back(name);
        }
    }
    if (degenerate_) out_.warnings.push_back(std::to_string(degenerate_) + " degenerate triangles skipped");
    if (mesh.indices.empty()) c_.fail("no triangles, nothing to draw (all " + std::to_string(degenerate_) + " are degenerate)", "meshes");
    mesh.groundFirstIndex = uint32_t(mesh.indices.size());
    mesh.groundIndexCount = 0;
}

}  // namespace

LoadedModel loadGltf(const std::string& path, const LoadOptions& opts) {
    Ctx c{path};
    LoadedModel out;
    out.format = "glTF";
    try {
        std::vector<uint8_t> bytes = readFile(c, path);
        fs::path baseDir = fs::path(path).parent_path();
        std::string ext = lower(fs::path(path).extension().string());
        bool binary = ext == ".glb" || (bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0);

        tinygltf::Model model;
        GlbParts parts;
        std::string jsonText;
        const std::string base = baseDir.empty() ? std::string(".") : baseDir.string();
        if (binary) {
            parts = splitGlb(c, bytes, out.warnings);
            jsonText = parts.json;
        } else {
            jsonText.assign(bytes.begin(), bytes.end());
            bytes.clear();
            bytes.shrink_to_fit();
            if (jsonText.find_first_not_of(" \t\r\n") == std::string::npos) c.fail("empty file");
        }
        auto parse = [&](const std::string& json, std::string& err) {
            tinygltf::TinyGLTF loader;
            loader.SetImageLoader(noImageLoader, nullptr);
            loader.SetFsCallbacks(tinygltf::FsCallbacks{fsFileExists, fsExpand, fsReadWhole, fsWriteWhole, nullptr});
            std::string warn;
            model = tinygltf::Model();
            if (!binary) return loader.LoadASCIIFromString(&model, &err, &warn, json.data(), unsigned(json.size()), base);
            GlbParts clean = parts;
            clean.json = json;
            std::vector<uint8_t> glb = rebuildGlb(clean);
            return loader.LoadBinaryFromMemory(&model, &err, &warn, glb.data(), unsigned(glb.size()), base);
        };
        std::string err;
        if (!parse(jsonText, err)) {
            nlohmann::json j = diagnoseParseFailure(c, jsonText, baseDir, binary ? &parts : nullptr);
            // Sections we never use may be what tinygltf refused: retry without them.
            std::string dropped;
            for (const char* key : {"animations", "skins", "cameras", "images", "textures", "samplers", "materials"})
                if (j.erase(key)) dropped += (dropped.empty() ? "" : ", ") + std::string(key);
            std::string err2;
            if (dropped.empty() || !parse(j.dump(), err2)) c.fail(tinyError(err), "glTF parser");
            out.warnings.push_back("ignored " + dropped + " (not used here), which did not parse: " + tinyError(err));
        }
        parts = GlbParts();
        bytes.clear();
        bytes.shrink_to_fit();
        jsonText.clear();
        jsonText.shrink_to_fit();
        Loader(c, model, opts, out).run();
    } catch (const Error&) {
        throw;
    } catch (const std::bad_alloc&) {
        c.fail("out of memory while loading");
    } catch (const std::exception& e) {
        c.fail(std::string("cannot load: ") + e.what());
    }
    return out;
}

}  // namespace vedute::models
