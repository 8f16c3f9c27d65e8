#include "models/i3dm.hpp"

#include "core/error.hpp"
#include "models/b3dm_tables.hpp"
#include "models/geo_frame.hpp"
#include "models/gltf_container.hpp"
#include "models/gltf_content.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>

namespace vedute::models {

namespace {

using ojson = nlohmann::ordered_json;
using tiles10::Body;
using tiles10::readU32;

constexpr uint32_t kHeaderBytes = 32;
constexpr uint32_t kMaxInstances = 1u << 20;
constexpr const char* kFields[] = {"magic", "version", "byteLength", "featureTableJSONByteLength",
                                   "featureTableBinaryByteLength", "batchTableJSONByteLength",
                                   "batchTableBinaryByteLength", "gltfFormat"};
constexpr const char* kInstanceTag = "vedute_i3dm_instance";  // node extras: which instance a copy belongs to

void readHeader(const gltf::Ctx& c, const std::vector<uint8_t>& b, I3dmParts& parts, uint32_t lengths[4]) {
    const tiles10::CommonHeader h = tiles10::checkCommonHeader(c, b, "i3dm", kHeaderBytes, kFields);
    parts.version = h.version;
    parts.byteLength = h.byteLength;
    for (int k = 0; k < 4; ++k) lengths[k] = readU32(b.data() + 12 + 4 * k);
    parts.gltfFormat = readU32(b.data() + 28);
    if (parts.gltfFormat > 1)
        c.fail("gltfFormat " + std::to_string(parts.gltfFormat) + " is neither 0 (URI) nor 1 (GLB)", "header, gltfFormat");
}

// A per-instance property (a binary reference), or nullptr when absent.
const uint8_t* perInstance(const gltf::Ctx& c, const ojson& ft, const Body& body, const char* key, uint64_t elemBytes,
                           uint32_t n) {
    if (!ft.contains(key)) return nullptr;
    const std::string where = std::string("feature table JSON, ") + key;
    if (!ft.at(key).is_object() || !ft.at(key).contains("byteOffset"))
        c.fail("must be a binary reference {\"byteOffset\": n}", where);
    return tiles10::referenced(c, ft.at(key), body, elemBytes * n, where);
}

glm::dvec3 floats3(const uint8_t* p) {
    float f[3];
    std::memcpy(f, p, 12);
    return glm::dvec3(f[0], f[1], f[2]);
}

uint16_t u16(const uint8_t* p) { return uint16_t(p[0] | p[1] << 8); }

// CesiumJS's octDecodeInRange(x, y, 65535).
glm::dvec3 octDecode(const uint8_t* p) {
    double x = u16(p) / 65535.0 * 2.0 - 1.0, y = u16(p + 2) / 65535.0 * 2.0 - 1.0;
    double z = 1.0 - std::abs(x) - std::abs(y);
    if (z < 0.0) {
        double ox = x;
        x = (1.0 - std::abs(y)) * (ox >= 0 ? 1.0 : -1.0);
        y = (1.0 - std::abs(ox)) * (y >= 0 ? 1.0 : -1.0);
    }
    return glm::normalize(glm::dvec3(x, y, z));
}

// The instance positions: POSITION, or POSITION_QUANTIZED in the quantized volume.
std::vector<glm::dvec3> positions(const gltf::Ctx& c, const ojson& ft, const Body& body, uint32_t n) {
    std::vector<glm::dvec3> out(n);
    if (const uint8_t* p = perInstance(c, ft, body, "POSITION", 12, n)) {
        for (uint32_t i = 0; i < n; ++i) out[i] = floats3(p + 12ull * i);
    } else if (const uint8_t* q = perInstance(c, ft, body, "POSITION_QUANTIZED", 6, n)) {
        auto offset = tiles10::globalVec3(c, ft, body, "QUANTIZED_VOLUME_OFFSET");
        auto scale = tiles10::globalVec3(c, ft, body, "QUANTIZED_VOLUME_SCALE");
        if (!offset || !scale)
            c.fail("POSITION_QUANTIZED needs QUANTIZED_VOLUME_OFFSET and QUANTIZED_VOLUME_SCALE", "feature table JSON");
        for (uint32_t i = 0; i < n; ++i)
            for (int k = 0; k < 3; ++k) out[i][k] = (*offset)[k] + u16(q + 6ull * i + 2 * k) / 65535.0 * (*scale)[k];
    } else {
        c.fail("no POSITION or POSITION_QUANTIZED (one is required)", "feature table JSON");
    }
    for (const auto& p : out)
        if (!std::isfinite(p.x + p.y + p.z)) c.fail("an instance position is not finite", "feature table JSON, POSITION");
    return out;
}

// Each instance's rotation * scale (columns right, up, right x up, scaled).
std::vector<glm::dmat3> orientations(const gltf::Ctx& c, const ojson& ft, const Body& body, uint32_t n,
                                     const std::vector<glm::dvec3>& pos, const glm::dvec3& rtc,
                                     std::vector<std::string>& warnings) {
    std::vector<glm::dmat3> out(n, glm::dmat3(1.0));
    const uint8_t* up = perInstance(c, ft, body, "NORMAL_UP", 12, n);
    const uint8_t* right = perInstance(c, ft, body, "NORMAL_RIGHT", 12, n);
    const uint8_t* upOct = perInstance(c, ft, body, "NORMAL_UP_OCT32P", 4, n);
    const uint8_t* rightOct = perInstance(c, ft, body, "NORMAL_RIGHT_OCT32P", 4, n);
    const bool enu = ft.contains("EAST_NORTH_UP") && ft.at("EAST_NORTH_UP").is_boolean() && ft.at("EAST_NORTH_UP").get<bool>();
    bool notGeocentric = false;
    for (uint32_t i = 0; i < n; ++i) {
        if (up && right) {
            glm::dvec3 u = floats3(up + 12ull * i), r = floats3(right + 12ull * i);
            out[i] = glm::dmat3(r, u, glm::cross(r, u));
        } else if (upOct && rightOct) {
            glm::dvec3 u = octDecode(upOct + 4ull * i), r = octDecode(rightOct + 4ull * i);
            out[i] = glm::dmat3(r, u, glm::cross(r, u));
        } else if (enu && looksGeocentric(rtc + pos[i])) {
            out[i] = glm::dmat3(enuFrameAt(rtc + pos[i]).localToEcef);
        } else if (enu) {
            notGeocentric = true;
        }
    }
    if (notGeocentric) warnings.push_back("EAST_NORTH_UP ignored for instances that are not earth-centred");
    const uint8_t* s = perInstance(c, ft, body, "SCALE", 4, n);
    const uint8_t* s3 = perInstance(c, ft, body, "SCALE_NON_UNIFORM", 12, n);
    for (uint32_t i = 0; i < n; ++i) {
        glm::dvec3 scale(1.0);
        if (s3) scale = floats3(s3 + 12ull * i);
        if (s) {
            float f;
            std::memcpy(&f, s + 4ull * i, 4);
            scale *= double(f);
        }
        for (int k = 0; k < 3; ++k) out[i][k] *= scale[k];
        for (int k = 0; k < 3; ++k)
            if (!std::isfinite(out[i][k].x + out[i][k].y + out[i][k].z))
                c.fail("an instance orientation or scale is not finite", "feature table JSON");
    }
    return out;
}

// BATCH_ID per instance (the instance index without one).
std::vector<uint32_t> batchIds(const gltf::Ctx& c, const ojson& ft, const Body& body, uint32_t n) {
    std::vector<uint32_t> ids(n);
    for (uint32_t i = 0; i < n; ++i) ids[i] = i;
    if (!ft.contains("BATCH_ID")) return ids;
    const ojson& ref = ft.at("BATCH_ID");
    std::string type = ref.is_object() && ref.contains("componentType") && ref.at("componentType").is_string()
                           ? ref.at("componentType").get<std::string>()
                           : "UNSIGNED_SHORT";
    const int bytes = type == "UNSIGNED_BYTE" ? 1 : type == "UNSIGNED_SHORT" ? 2 : type == "UNSIGNED_INT" ? 4 : 0;
    if (!bytes) c.fail("componentType must be UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT", "feature table JSON, BATCH_ID");
    const uint8_t* p = perInstance(c, ft, body, "BATCH_ID", uint64_t(bytes), n);
    for (uint32_t i = 0; i < n; ++i)
        ids[i] = bytes == 1 ? p[i] : bytes == 2 ? u16(p + 2ull * i) : readU32(p + 4ull * i);
    return ids;
}

void readFeatureTable(const gltf::Ctx& c, const Body& json, const Body& bin, I3dmParts& parts) {
    const ojson ft = tiles10::parseTableJson(c, tiles10::bodyText(json), "feature table JSON");
    auto n = tiles10::globalU32(c, ft, bin, "INSTANCES_LENGTH", kMaxInstances);
    if (!n) c.fail("no INSTANCES_LENGTH (required)", "feature table JSON");
    parts.instancesLength = *n;
    parts.rtcCenter = tiles10::globalVec3(c, ft, bin, "RTC_CENTER");
    const auto pos = positions(c, ft, bin, *n);
    const auto rot = orientations(c, ft, bin, *n, pos, parts.rtcCenter.value_or(glm::dvec3(0.0)), parts.warnings);
    parts.instances.resize(*n);
    for (uint32_t i = 0; i < *n; ++i) {
        glm::dmat4 m(rot[i]);
        m[3] = glm::dvec4(pos[i], 1.0);
        parts.instances[i] = m;
    }
    parts.batchIds = batchIds(c, ft, bin, *n);
}

}  // namespace

I3dmParts parseI3dm(const std::vector<uint8_t>& b, const std::string& name) {
    const gltf::Ctx c{name};
    I3dmParts parts;
    uint32_t len[4];
    readHeader(c, b, parts, len);
    uint64_t at = kHeaderBytes;
    auto ftJson = tiles10::section(c, b, at, len[0], "feature table JSON", kFields[3]);
    auto ftBin = tiles10::section(c, b, at, len[1], "feature table binary", kFields[4]);
    auto btJson = tiles10::section(c, b, at, len[2], "batch table JSON", kFields[5]);
    auto btBin = tiles10::section(c, b, at, len[3], "batch table binary", kFields[6]);
    if (at == b.size()) c.fail("no glTF (the tables end at byte " + std::to_string(at) + ", the end of the file)", "glTF");
    readFeatureTable(c, ftJson, ftBin, parts);
    uint64_t batchLength = 0;
    for (uint32_t id : parts.batchIds) batchLength = std::max<uint64_t>(batchLength, uint64_t(id) + 1);
    const ojson bt = tiles10::parseTableJson(c, tiles10::bodyText(btJson), "batch table JSON");
    parts.batchTable = tiles10::batchProperties(c, bt, btBin, uint32_t(std::min<uint64_t>(batchLength, UINT32_MAX)), parts.warnings);
    if (parts.gltfFormat == 1) {
        if (b.size() - at < 4 || std::memcmp(b.data() + at, "glTF", 4) != 0)
            c.fail("the content after the tables (byte " + std::to_string(at) + ") is not a GLB (no 'glTF' magic)", "glTF");
        parts.glb.assign(b.begin() + ptrdiff_t(at), b.end());
    } else {
        std::string uri(b.begin() + ptrdiff_t(at), b.end());
        while (!uri.empty() && (uri.back() == ' ' || uri.back() == '\0')) uri.pop_back();
        if (uri.empty()) c.fail("empty glTF URI", "glTF");
        parts.gltfUri = uri;
    }
    return parts;
}

namespace {

// The scene's root nodes, every index checked (the glTF loader checks the rest later).
std::vector<int> rootNodes(const gltf::Ctx& c, const tinygltf::Model& m) {
    std::vector<int> roots;
    if (m.defaultScene >= 0 && size_t(m.defaultScene) < m.scenes.size()) {
        roots = m.scenes[size_t(m.defaultScene)].nodes;
    } else if (!m.scenes.empty()) {
        for (const auto& s : m.scenes) roots.insert(roots.end(), s.nodes.begin(), s.nodes.end());
    } else {
        std::vector<bool> child(m.nodes.size(), false);
        for (const auto& n : m.nodes)
            for (int ch : n.children)
                if (ch >= 0 && size_t(ch) < m.nodes.size()) child[size_t(ch)] = true;
        for (size_t i = 0; i < m.nodes.size(); ++i)
            if (!child[i]) roots.push_back(int(i));
    }
    for (int r : roots)
        if (r < 0 || size_t(r) >= m.nodes.size()) c.fail("root node " + std::to_string(r) + " does not exist", "glTF scene");
    return roots;
}

// Copies of the subtree at `node` for instance `k`, each mesh node tagged
// with it; fails on cycles and absurd sizes.
int copySubtree(const gltf::Ctx& c, tinygltf::Model& m, int node, uint32_t k, int depth) {
    if (node < 0 || size_t(node) >= m.nodes.size()) c.fail("child node " + std::to_string(node) + " does not exist", "glTF nodes");
    if (depth > 64) c.fail("nodes nested deeper than 64 levels (or a cycle)", "glTF nodes");
    if (m.nodes.size() > gltf::kMaxInstances)
        c.fail("too many nodes for the instances (more than " + std::to_string(gltf::kMaxInstances) + ")", "glTF nodes");
    tinygltf::Node copy = m.nodes[size_t(node)];
    for (int& ch : copy.children) ch = copySubtree(c, m, ch, k, depth + 1);
    if (copy.mesh >= 0) {
        tinygltf::Value::Object extras;
        if (copy.extras.IsObject()) extras = copy.extras.Get<tinygltf::Value::Object>();
        extras[kInstanceTag] = tinygltf::Value(std::to_string(k));
        copy.extras = tinygltf::Value(extras);
    }
    m.nodes.push_back(std::move(copy));
    return int(m.nodes.size() - 1);
}

// The scene replaced by one node per instance, whose matrix applies the
// instance in the Z-up frame: C^-1 * instance * C, C the loader's Y-up to Z-up turn.
void instanceScene(const gltf::Ctx& c, tinygltf::Model& m, const std::vector<glm::dmat4>& instances, bool yUp) {
    const std::vector<int> roots = rootNodes(c, m);
    const glm::dmat4 toZUp = yUp ? glm::dmat4(glm::dvec4(1, 0, 0, 0), glm::dvec4(0, 0, 1, 0), glm::dvec4(0, -1, 0, 0),
                                             glm::dvec4(0, 0, 0, 1))
                                 : glm::dmat4(1.0);
    const glm::dmat4 toYUp = glm::inverse(toZUp);
    tinygltf::Scene scene;
    for (uint32_t k = 0; k < instances.size(); ++k) {
        tinygltf::Node n;
        n.name = "instance " + std::to_string(k);
        const glm::dmat4 local = toYUp * instances[k] * toZUp;
        for (int col = 0; col < 4; ++col)
            for (int row = 0; row < 4; ++row) n.matrix.push_back(local[col][row]);
        for (int r : roots) n.children.push_back(copySubtree(c, m, r, k, 0));
        m.nodes.push_back(std::move(n));
        scene.nodes.push_back(int(m.nodes.size() - 1));
    }
    m.scenes = {scene};
    m.defaultScene = 0;
}

// Each object's instance (from the tag) as "instance", "batch id", its
// batch table row and its name.
void applyInstances(const I3dmParts& parts, LoadedModel& model) {
    const int named = tiles10::nameProperty(parts.batchTable);
    ObjectAttributes fresh;
    const std::string tag = std::string("extras.") + kInstanceTag;
    for (size_t o = 0; o < model.objectNames.size(); ++o) {
        fresh.beginObject();
        std::optional<uint32_t> instance;
        for (const auto& e : model.attributes.of(o)) {
            if (e.key != tag) {
                fresh.add(e.key, e.value);
                continue;
            }
            std::string_view v = e.value;
            if (!v.empty() && v.front() == '"') v = v.substr(1, v.size() >= 2 ? v.size() - 2 : 0);
            uint32_t k = 0;
            if (std::from_chars(v.data(), v.data() + v.size(), k).ec == std::errc() && k < parts.batchIds.size())
                instance = k;
        }
        if (!instance) continue;
        const uint32_t batch = parts.batchIds[*instance];
        fresh.add("instance", std::to_string(*instance));
        fresh.add("batch id", std::to_string(batch));
        for (const auto& p : parts.batchTable)
            if (batch < p.values.size()) fresh.add(p.name, p.values[batch]);
        model.objectNames[o] = tiles10::batchName(parts.batchTable, named, batch, "instance " + std::to_string(*instance));
    }
    fresh.shrink();
    model.attributes = std::move(fresh);
}

}  // namespace

LoadedModel loadI3dm(const std::string& path, const LoadOptions& opts) {
    const gltf::Ctx c{path};
    I3dmParts parts = parseI3dm(gltf::readFile(c, path), path);
    if (parts.instances.empty()) c.fail("no instances (INSTANCES_LENGTH 0), nothing to draw", "feature table JSON");
    const std::filesystem::path dir = std::filesystem::path(path).parent_path();
    std::vector<uint8_t> gltfBytes = std::move(parts.glb);
    if (parts.gltfFormat == 0) {
        if (parts.gltfUri.find("://") != std::string::npos) c.fail("glTF URI '" + parts.gltfUri + "' is not a local file", "glTF");
        const std::filesystem::path file = dir / parts.gltfUri;
        std::error_code ec;
        if (!std::filesystem::is_regular_file(file, ec))
            c.fail("its glTF '" + parts.gltfUri + "' is not a file next to it", "glTF URI");
        gltfBytes = gltf::readFile(gltf::Ctx{file.string()}, file.string());
    }
    auto adjust = [&](tinygltf::Model& m, std::vector<std::string>& warnings) {
        instanceScene(c, m, parts.instances, !opts.zUp.value_or(false));
        if (parts.rtcCenter) tiles10::addRtcCenter(m, *parts.rtcCenter, warnings);
    };
    LoadedModel out;
    try {
        out = gltf::loadGltfContent(c, std::move(gltfBytes), dir.string(), opts, adjust);
    } catch (const Error& e) {
        const std::string m = e.what(), prefix = path + ": ";
        if (m.rfind(prefix, 0) != 0) throw;
        throw Error(prefix + "glTF content: " + m.substr(prefix.size()), e.exitCode());
    }
    out.format = "i3dm";
    out.warnings.insert(out.warnings.begin(), parts.warnings.begin(), parts.warnings.end());
    applyInstances(parts, out);
    return out;
}

}  // namespace vedute::models
