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

constexpr int kFloat = 5126, kUInt = 5125, kUByte = 5121;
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

// One node (or feature) per building, named, then the ground.
struct Part {
    std::string name;
    uint32_t first, count;
    ObjectFacts facts;  // cls filled in; height < 0: measured from the vertices
    float storeyHeight = 0.0f;  // the range's floorHeight (0: unknown)
};

std::vector<Part> partsOf(const city::CityMesh& mesh, const std::vector<std::string>& names,
                          const std::vector<ObjectFacts>& facts) {
    std::vector<Part> parts;
    for (size_t i = 0; i < mesh.buildings.size(); ++i) {
        const auto& b = mesh.buildings[i];
        if (b.generalized) continue;  // a render-time stand-in for a patch's buildings, not a building
        const std::string fallback = (b.trees ? "trees " : "building ") + std::to_string(i);
        Part part{i < names.size() && !names[i].empty() ? names[i] : fallback, b.firstIndex, b.indexCount,
                  i < facts.size() ? facts[i] : ObjectFacts{}};
        if (part.facts.cls.empty()) part.facts.cls = b.trees ? "trees" : "building";
        part.storeyHeight = b.floorHeight;
        parts.push_back(std::move(part));
    }
    if (mesh.groundIndexCount > 0) parts.push_back({"ground", mesh.groundFirstIndex, mesh.groundIndexCount, {"ground", -1.0f, {}}});
    return parts;
}

// The binary chunk: views appended at 8-byte boundaries (what
// EXT_structural_metadata asks of property table views; more than the
// 4 bytes vertex attributes need).
struct BinWriter {
    std::vector<uint8_t> bin;
    ojson views = ojson::array();
    size_t add(const std::vector<uint8_t>& data, int target = 0, int stride = 0) {
        bin.resize((bin.size() + 7) & ~size_t(7), 0);
        ojson v = {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", data.size()}};
        if (stride) v["byteStride"] = stride;
        if (target) v["target"] = target;
        append(bin, data.data(), data.size());
        views.push_back(v);
        return views.size() - 1;
    }
};

// A STRING property column: values and UINT32 offsets (values of at least one
// byte: glTF has no empty buffer views).
ojson stringColumn(BinWriter& w, const std::vector<std::string>& values) {
    std::vector<uint8_t> text, offsets;
    for (const std::string& v : values) {
        putU32(offsets, uint32_t(text.size()));
        append(text, v.data(), v.size());
    }
    putU32(offsets, uint32_t(text.size()));
    const size_t tv = w.add(text.empty() ? std::vector<uint8_t>{0} : text), ov = w.add(offsets);
    return {{"values", tv}, {"stringOffsets", ov}, {"stringOffsetType", "UINT32"}};
}

// The scene being written: binary data (positions, normals, surface
// classes, feature IDs, indices; each part's vertices once) and the JSON
// arrays that refer to them.
class SceneWriter {
public:
    SceneWriter(const std::string& path, const city::CityMesh& mesh, glm::dvec3 origin, bool features)
        : path_(path), mesh_(mesh), features_(features),
          remap_(mesh.vertices.size(), std::numeric_limits<uint32_t>::max()) {
        ojson root = {{"name", "city"}};
        if (origin != glm::dvec3(0.0)) root["translation"] = {origin.x, origin.z, -origin.y};
        nodes_.push_back(root);
    }

    void addPart(const Part& part) {
        uint64_t end = uint64_t(part.first) + part.count;
        if (end > mesh_.indices.size() || part.count % 3 != 0)
            fail(path_, "the range of \"" + part.name + "\" lies outside the mesh's indices");
        if (features_) return addFeature(part, end);
        children_.push_back(nodes_.size());
        ojson node = {{"name", part.name}};
        if (part.count == 0) {
            nodes_.push_back(node);
            return;
        }
        const uint32_t firstVertex = vertexCount(), firstIndex = uint32_t(idx_.size() / 4);
        glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
        appendVertices(part, end, lo, hi, 0, 0.0f);
        node["mesh"] = meshes_.size();
        meshes_.push_back({{"name", part.name}, {"primitives", ojson::array({primitive(firstVertex, firstIndex, lo, hi)})}});
        nodes_.push_back(node);
    }

    // The glTF JSON; `bin` receives the buffer (empty when nothing has faces).
    ojson document(bool binary, const fs::path& target, std::vector<uint8_t>& bin) {
        if (features_ && !featureNames_.empty() && !idx_.empty()) finishFeatures();
        nodes_[0]["children"] = children_;
        ojson j;
        j["asset"] = {{"version", "2.0"}, {"generator", "Vedute"}};
        if (features_ && !meshes_.empty()) j["extensionsUsed"] = {"EXT_mesh_features", "EXT_structural_metadata"};
        j["scene"] = 0;
        j["scenes"] = ojson::array({{{"nodes", {0}}}});
        j["nodes"] = nodes_;
        if (meshes_.empty()) return j;
        j["meshes"] = meshes_;
        j["accessors"] = accessors_;
        BinWriter w;
        w.add(pos_, kArrayBuffer, 12);
        w.add(nrm_, kArrayBuffer, 12);
        w.add(srf_, kArrayBuffer, 4);
        w.add(idx_, kElementArrayBuffer);
        if (features_) {
            w.add(fid_, kArrayBuffer, 4);
            j["extensions"]["EXT_structural_metadata"] = propertyTable(w);
        }
        bin = std::move(w.bin);
        j["bufferViews"] = w.views;
        ojson buffer = {{"byteLength", bin.size()}};
        if (!binary) buffer["uri"] = uriEncode(target.stem().string() + ".bin");
        j["buffers"] = ojson::array({buffer});
        return j;
    }

private:
    static constexpr int kPosView = 0, kNrmView = 1, kSurfaceView = 2, kIndexView = 3, kFeatureView = 4;

    uint32_t vertexCount() const { return uint32_t(pos_.size() / 12); }

    // Accessors of the vertices from firstVertex on and the indices from firstIndex on.
    ojson primitive(uint32_t firstVertex, uint32_t firstIndex, glm::vec3 lo, glm::vec3 hi) {
        const size_t a = accessors_.size(), nv = vertexCount() - firstVertex, ni = idx_.size() / 4 - firstIndex;
        auto vertexAccessor = [&](int view, uint32_t bytes, int type, const char* shape) {
            accessors_.push_back({{"bufferView", view}, {"byteOffset", size_t(firstVertex) * bytes},
                                  {"componentType", type}, {"count", nv}, {"type", shape}});
        };
        vertexAccessor(kPosView, 12, kFloat, "VEC3");
        accessors_.back()["min"] = {lo.x, lo.y, lo.z};
        accessors_.back()["max"] = {hi.x, hi.y, hi.z};
        vertexAccessor(kNrmView, 12, kFloat, "VEC3");
        vertexAccessor(kSurfaceView, 4, kUByte, "SCALAR");
        accessors_.push_back({{"bufferView", kIndexView}, {"byteOffset", size_t(firstIndex) * 4},
                              {"componentType", kUInt}, {"count", ni}, {"type", "SCALAR"}});
        ojson attributes = {{"POSITION", a}, {"NORMAL", a + 1}, {kSurfaceAttribute, a + 2}};
        ojson prim = {{"attributes", attributes}, {"indices", a + 3}, {"mode", 4}};
        if (features_) {
            vertexAccessor(kFeatureView, 4, kFloat, "SCALAR");
            prim["attributes"]["_FEATURE_ID_0"] = a + 4;
            prim["extensions"]["EXT_mesh_features"]["featureIds"] =
                ojson::array({{{"featureCount", featureNames_.size()}, {"attribute", 0}, {"propertyTable", 0}}});
        }
        return prim;
    }

    // A part as the next feature of the one primitive.
    void addFeature(const Part& part, uint64_t end) {
        if (featureNames_.size() >= (size_t(1) << 24))
            fail(path_, "more than 2^24 objects in one content (float feature IDs)");
        glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
        appendVertices(part, end, lo, hi, vertexCount(), float(featureNames_.size()));
        if (lo.x <= hi.x) {
            lo_ = glm::min(lo_, lo);
            hi_ = glm::max(hi_, hi);
        }
        featureNames_.push_back(part.name);
        featureClasses_.push_back(part.facts.cls);
        featureRoofs_.push_back(part.facts.roof);
        const float h = part.facts.height >= 0.0f ? part.facts.height : lo.x <= hi.x ? hi.y - lo.y : 0.0f;  // Y up
        append(heights_, &h, sizeof h);
        const float storey = part.storeyHeight > 0.0f ? part.storeyHeight : -1.0f;
        append(storeyHeights_, &storey, sizeof storey);
        anyStorey_ = anyStorey_ || storey > 0.0f;
    }

    void finishFeatures() {
        children_.push_back(nodes_.size());
        nodes_.push_back({{"name", "objects"}, {"mesh", meshes_.size()}});
        meshes_.push_back({{"name", "objects"}, {"primitives", ojson::array({primitive(0, 0, lo_, hi_)})}});
    }

    ojson propertyTable(BinWriter& w) {
        ojson stringProp = {{"type", "STRING"}}, optionalString = {{"type", "STRING"}, {"noData", ""}};
        ojson schema = {{"id", "vedute"},
                        {"classes",
                         {{"object",
                           {{"properties",
                             {{"name", stringProp},
                              {"class", optionalString},
                              {"height", {{"type", "SCALAR"}, {"componentType", "FLOAT32"}, {"noData", -1.0}}},
                              {"roof", optionalString},
                              {"storey_height", {{"type", "SCALAR"}, {"componentType", "FLOAT32"}, {"noData", -1.0}}}}}}}}}};
        ojson props;
        props["name"] = stringColumn(w, featureNames_);
        props["class"] = stringColumn(w, featureClasses_);
        props["height"] = {{"values", w.add(heights_)}};
        // A column of noData only is left out (optional; and glTF has no empty buffer views).
        if (std::any_of(featureRoofs_.begin(), featureRoofs_.end(), [](const std::string& r) { return !r.empty(); }))
            props["roof"] = stringColumn(w, featureRoofs_);
        if (anyStorey_) props["storey_height"] = {{"values", w.add(storeyHeights_)}};  // read back as BuildingRange::floorHeight
        return {{"schema", schema},
                {"propertyTables", ojson::array({{{"class", "object"}, {"count", featureNames_.size()}, {"properties", props}}})}};
    }

    // The part's vertices (each once, Y-up, `base` added to its indices;
    // with features their feature ID) and its indices; lo/hi receive the
    // positions' bounds.
    void appendVertices(const Part& part, uint64_t end, glm::vec3& lo, glm::vec3& hi, uint32_t base, float feature) {
        used_.clear();
        for (uint64_t k = part.first; k < end; ++k) {
            uint32_t v = mesh_.indices[size_t(k)];
            if (v >= mesh_.vertices.size()) fail(path_, "index " + std::to_string(v) + " of \"" + part.name + "\" out of range");
            if (remap_[v] == std::numeric_limits<uint32_t>::max()) {
                remap_[v] = uint32_t(used_.size());
                used_.push_back(v);
                const city::MeshVertex& mv = mesh_.vertices[v];
                glm::vec3 p = toYUp(mv.pos);
                glm::vec3 n = toYUp(mv.normal);
                lo = glm::min(lo, p);
                hi = glm::max(hi, p);
                append(pos_, &p, sizeof p);
                append(nrm_, &n, sizeof n);
                const uint8_t surface[4] = {uint8_t(uint8_t(mv.surface) | (mv.landmark ? kSurfaceLandmarkBit : 0)), 0, 0, 0};
                append(srf_, surface, 4);
                if (features_) append(fid_, &feature, sizeof feature);
            }
            uint32_t local = base + remap_[v];
            append(idx_, &local, sizeof local);
        }
        for (uint32_t v : used_) remap_[v] = std::numeric_limits<uint32_t>::max();
    }

    const std::string& path_;
    const city::CityMesh& mesh_;
    const bool features_;
    std::vector<uint8_t> pos_, nrm_, srf_, fid_, idx_;
    ojson nodes_ = ojson::array(), meshes_ = ojson::array(), accessors_ = ojson::array();
    ojson children_ = ojson::array();
    std::vector<uint32_t> remap_;  // mesh vertex -> the current part's vertex
    std::vector<uint32_t> used_;   // the current part's mesh vertices
    // With features: the one primitive's bounds and the property table's columns.
    glm::vec3 lo_{std::numeric_limits<float>::max()}, hi_{-std::numeric_limits<float>::max()};
    std::vector<std::string> featureNames_, featureClasses_, featureRoofs_;
    std::vector<uint8_t> heights_, storeyHeights_;
    bool anyStorey_ = false;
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
               const std::vector<std::string>& names, const GltfExportOptions& opts) {
    fs::path target(path);
    const bool binary = checkTarget(path, target, origin);
    const std::vector<Part> parts = partsOf(mesh, names, opts.facts);
    SceneWriter scene(path, mesh, origin, opts.features);
    for (const auto& part : parts) scene.addPart(part);
    std::vector<uint8_t> bin;
    const ojson j = scene.document(binary, target, bin);
    if (bin.size() > 0xFFFFFF00ull) fail(path, "more than 4 GiB of geometry");
    if (binary) writeGlb(path, target, j, bin);
    else writeGltfFiles(path, target, j, bin);
}

}  // namespace vedute::models
