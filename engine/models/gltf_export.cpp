#include "models/gltf_export.hpp"

#include "core/error.hpp"

#include <glm/common.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

namespace vedute::models {

namespace {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

constexpr int kFloat = 5126, kUInt = 5125;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

[[noreturn]] void fail(const std::string& path, const std::string& what) {
    throw Error(path + ": cannot write: " + what, kExitOutput);
}

// Z-up (ours) to glTF's Y-up: the inverse of the loader's (x, y, z) -> (x, -z, y).
glm::vec3 toYUp(glm::vec3 p) { return {p.x, p.z, -p.y}; }

void append(std::vector<uint8_t>& out, const void* p, size_t n) {
    const auto* b = static_cast<const uint8_t*>(p);
    out.insert(out.end(), b, b + n);
}
void putU32(std::vector<uint8_t>& out, uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(uint8_t(v >> (8 * i)));
}

std::string uriEncode(const std::string& s) {
    static const char* hex = "0123456789ABCDEF";
    std::string out;
    for (unsigned char ch : s) {
        if (std::isalnum(ch) || ch == '-' || ch == '_' || ch == '.' || ch == '~') out += char(ch);
        else {
            out += '%';
            out += hex[ch >> 4];
            out += hex[ch & 15];
        }
    }
    return out;
}

std::string tempName(const fs::path& p) {
    static std::atomic<uint32_t> counter{0};
    std::random_device rd;
    return p.string() + ".tmp-" + std::to_string(rd()) + "-" + std::to_string(counter++);
}

// Writes bytes to a temporary file next to `target`; returns its name.
std::string writeTemp(const std::string& reportPath, const fs::path& target, const std::vector<uint8_t>& a,
                      const std::string& b = {}) {
    std::string tmp = tempName(target);
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) fail(reportPath, "cannot create " + tmp + " (" + std::strerror(errno) + ")");
        if (!a.empty()) out.write(reinterpret_cast<const char*>(a.data()), std::streamsize(a.size()));
        if (!b.empty()) out.write(b.data(), std::streamsize(b.size()));
        out.close();
        if (!out) {
            std::error_code ec;
            fs::remove(tmp, ec);
            fail(reportPath, "write error on " + tmp + " (disk full?)");
        }
    }
    return tmp;
}

void commit(const std::string& reportPath, const std::string& tmp, const fs::path& target) {
    std::error_code ec;
    fs::rename(tmp, target, ec);
    if (ec) {
        std::error_code ec2;
        fs::remove(tmp, ec2);
        fail(reportPath, "cannot rename the temporary file into place (" + ec.message() + ")");
    }
}

// The extension says the format: true for .glb, false for .gltf.
bool checkTarget(const std::string& path, const fs::path& target, glm::dvec3 origin) {
    std::string ext = target.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
    const bool binary = ext == ".glb";
    if (!binary && ext != ".gltf") fail(path, "unknown glTF file extension \"" + ext + "\" (use .glb or .gltf)");
    if (target.filename().empty()) fail(path, "no file name");
    if (!std::isfinite(origin.x) || !std::isfinite(origin.y) || !std::isfinite(origin.z)) fail(path, "origin is not finite");
    return binary;
}

// One node per building (named), then the ground.
struct Part {
    std::string name;
    uint32_t first, count;
};

std::vector<Part> partsOf(const city::CityMesh& mesh, const std::vector<std::string>& names) {
    std::vector<Part> parts;
    for (size_t i = 0; i < mesh.buildings.size(); ++i) {
        const auto& b = mesh.buildings[i];
        if (b.generalized) continue;  // a render-time stand-in for a patch's buildings, not a building
        const std::string fallback = (b.trees ? "trees " : "building ") + std::to_string(i);
        parts.push_back({i < names.size() && !names[i].empty() ? names[i] : fallback, b.firstIndex, b.indexCount});
    }
    if (mesh.groundIndexCount > 0) parts.push_back({"ground", mesh.groundFirstIndex, mesh.groundIndexCount});
    return parts;
}

// The scene being written: binary views (positions, normals, indices; each
// part's vertices once) and the JSON arrays that refer to them.
class SceneWriter {
public:
    SceneWriter(const std::string& path, const city::CityMesh& mesh, glm::dvec3 origin)
        : path_(path), mesh_(mesh), remap_(mesh.vertices.size(), std::numeric_limits<uint32_t>::max()) {
        ojson root = {{"name", "city"}};
        if (origin != glm::dvec3(0.0)) root["translation"] = {origin.x, origin.z, -origin.y};
        nodes_.push_back(root);
    }

    void addPart(const Part& part) {
        uint64_t end = uint64_t(part.first) + part.count;
        if (end > mesh_.indices.size() || part.count % 3 != 0)
            fail(path_, "the range of \"" + part.name + "\" lies outside the mesh's indices");
        children_.push_back(nodes_.size());
        ojson node = {{"name", part.name}};
        if (part.count == 0) {
            nodes_.push_back(node);
            return;
        }
        const uint32_t posOffset = uint32_t(pos_.size()), idxOffset = uint32_t(idx_.size());
        glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
        appendVertices(part, end, lo, hi);
        const size_t a = accessors_.size();
        accessors_.push_back({{"bufferView", 0}, {"byteOffset", posOffset}, {"componentType", kFloat},
                              {"count", used_.size()}, {"type", "VEC3"},
                              {"min", {lo.x, lo.y, lo.z}}, {"max", {hi.x, hi.y, hi.z}}});
        accessors_.push_back({{"bufferView", 1}, {"byteOffset", posOffset}, {"componentType", kFloat},
                              {"count", used_.size()}, {"type", "VEC3"}});
        accessors_.push_back({{"bufferView", 2}, {"byteOffset", idxOffset}, {"componentType", kUInt},
                              {"count", part.count}, {"type", "SCALAR"}});
        node["mesh"] = meshes_.size();
        meshes_.push_back({{"name", part.name},
                           {"primitives", ojson::array({{{"attributes", {{"POSITION", a}, {"NORMAL", a + 1}}},
                                                         {"indices", a + 2},
                                                         {"mode", 4}}})}});
        nodes_.push_back(node);
    }

    // The glTF JSON; `bin` receives the buffer (empty when nothing has faces).
    ojson document(bool binary, const fs::path& target, std::vector<uint8_t>& bin) {
        nodes_[0]["children"] = children_;
        ojson j;
        j["asset"] = {{"version", "2.0"}, {"generator", "Vedute"}};
        j["scene"] = 0;
        j["scenes"] = ojson::array({{{"nodes", {0}}}});
        j["nodes"] = nodes_;
        if (meshes_.empty()) return j;
        j["meshes"] = meshes_;
        j["accessors"] = accessors_;
        // All three views are multiples of 4 bytes long (floats and uint32s).
        bin.reserve(pos_.size() + nrm_.size() + idx_.size());
        append(bin, pos_.data(), pos_.size());
        append(bin, nrm_.data(), nrm_.size());
        append(bin, idx_.data(), idx_.size());
        j["bufferViews"] = ojson::array(
            {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", pos_.size()}, {"byteStride", 12}, {"target", kArrayBuffer}},
             {{"buffer", 0}, {"byteOffset", pos_.size()}, {"byteLength", nrm_.size()}, {"byteStride", 12}, {"target", kArrayBuffer}},
             {{"buffer", 0}, {"byteOffset", pos_.size() + nrm_.size()}, {"byteLength", idx_.size()}, {"target", kElementArrayBuffer}}});
        ojson buffer = {{"byteLength", bin.size()}};
        if (!binary) buffer["uri"] = uriEncode(target.stem().string() + ".bin");
        j["buffers"] = ojson::array({buffer});
        return j;
    }

private:
    // The part's vertices (each once, Y-up) and its local indices; lo/hi
    // receive the positions' bounds.
    void appendVertices(const Part& part, uint64_t end, glm::vec3& lo, glm::vec3& hi) {
        used_.clear();
        for (uint64_t k = part.first; k < end; ++k) {
            uint32_t v = mesh_.indices[size_t(k)];
            if (v >= mesh_.vertices.size()) fail(path_, "index " + std::to_string(v) + " of \"" + part.name + "\" out of range");
            if (remap_[v] == std::numeric_limits<uint32_t>::max()) {
                remap_[v] = uint32_t(used_.size());
                used_.push_back(v);
                glm::vec3 p = toYUp(mesh_.vertices[v].pos);
                glm::vec3 n = toYUp(mesh_.vertices[v].normal);
                lo = glm::min(lo, p);
                hi = glm::max(hi, p);
                append(pos_, &p, sizeof p);
                append(nrm_, &n, sizeof n);
            }
            uint32_t local = remap_[v];
            append(idx_, &local, sizeof local);
        }
        for (uint32_t v : used_) remap_[v] = std::numeric_limits<uint32_t>::max();
    }

    const std::string& path_;
    const city::CityMesh& mesh_;
    std::vector<uint8_t> pos_, nrm_, idx_;
    ojson nodes_ = ojson::array(), meshes_ = ojson::array(), accessors_ = ojson::array();
    ojson children_ = ojson::array();
    std::vector<uint32_t> remap_;  // mesh vertex -> the current part's vertex
    std::vector<uint32_t> used_;   // the current part's mesh vertices
};

void writeGlb(const std::string& path, const fs::path& target, const ojson& j, std::vector<uint8_t>& bin) {
    std::string json = j.dump();
    json.resize((json.size() + 3) & ~size_t(3), ' ');
    size_t binLen = (bin.size() + 3) & ~size_t(3);
    bin.resize(binLen, 0);
    std::vector<uint8_t> glb;
    uint64_t total = 12 + 8 + json.size() + (bin.empty() ? 0 : 8 + bin.size());
    glb.reserve(size_t(total));
    append(glb, "glTF", 4);
    putU32(glb, 2);
    putU32(glb, uint32_t(total));
    putU32(glb, uint32_t(json.size()));
    putU32(glb, 0x4E4F534Au);  // JSON
    append(glb, json.data(), json.size());
    if (!bin.empty()) {
        putU32(glb, uint32_t(bin.size()));
        putU32(glb, 0x004E4942u);  // BIN
        append(glb, bin.data(), bin.size());
    }
    commit(path, writeTemp(path, target, glb), target);
}

// The .gltf and its .bin: both written to temporary files first, so a
// failure leaves neither half-written.
void writeGltfFiles(const std::string& path, const fs::path& target, const ojson& j, const std::vector<uint8_t>& bin) {
    std::string json = j.dump(1);
    json += '\n';
    if (bin.empty()) {
        commit(path, writeTemp(path, target, {}, json), target);
        return;
    }
    fs::path binPath = target;
    binPath.replace_filename(target.stem().string() + ".bin");
    std::string binTmp = writeTemp(path, binPath, bin);
    std::string jsonTmp;
    try {
        jsonTmp = writeTemp(path, target, {}, json);
    } catch (...) {
        std::error_code ec;
        fs::remove(binTmp, ec);
        throw;
    }
    try {
        commit(path, binTmp, binPath);
    } catch (...) {
        std::error_code ec;
        fs::remove(jsonTmp, ec);
        throw;
    }
    commit(path, jsonTmp, target);
}

}  // namespace

void writeGltf(const std::string& path, const city::CityMesh& mesh, glm::dvec3 origin,
               const std::vector<std::string>& names) {
    fs::path target(path);
    const bool binary = checkTarget(path, target, origin);
    const std::vector<Part> parts = partsOf(mesh, names);
    SceneWriter scene(path, mesh, origin);
    for (const auto& part : parts) scene.addPart(part);
    std::vector<uint8_t> bin;
    const ojson j = scene.document(binary, target, bin);
    if (bin.size() > 0xFFFFFF00ull) fail(path, "more than 4 GiB of geometry");
    if (binary) writeGlb(path, target, j, bin);
    else writeGltfFiles(path, target, j, bin);
}

}  // namespace vedute::models
