#include "models/b3dm.hpp"

#include "core/error.hpp"
#include "models/b3dm_tables.hpp"
#include "models/gltf_container.hpp"
#include "models/gltf_content.hpp"

#include <cstring>
#include <filesystem>

namespace vedute::models {

namespace {

using tiles10::readU32;

constexpr uint32_t kHeaderBytes = 28;
// CesiumJS's test for the legacy layouts: a length this large is really
// the first bytes of JSON ('"' = 0x22) or of the GLB ('g' = 0x67).
constexpr uint32_t kLegacyLength = 570425344;
constexpr uint32_t kMaxBatchLength = 1u << 26;

// The header fields in file order, for naming where a file ends.
constexpr const char* kFields[] = {"magic", "version", "byteLength", "featureTableJSONByteLength",
                                   "featureTableBinaryByteLength", "batchTableJSONByteLength",
                                   "batchTableBinaryByteLength"};

// Magic, version and byteLength checked; the layout and four lengths read.
void readHeader(const gltf::Ctx& c, const std::vector<uint8_t>& b, B3dmParts& parts) {
    const tiles10::CommonHeader h = tiles10::checkCommonHeader(c, b, "b3dm", kHeaderBytes, kFields);
    parts.version = h.version;
    parts.byteLength = h.byteLength;
    uint32_t f[4];
    for (int k = 0; k < 4; ++k) f[k] = readU32(b.data() + 12 + 4 * k);
    if (f[2] >= kLegacyLength) {  // [batchLength] [batchTableByteLength]
        parts.layout = B3dmParts::Layout::Legacy20;
        parts.headerBytes = 20;
        parts.batchLength = f[0];
        parts.batchTableJsonBytes = f[1];
    } else if (f[3] >= kLegacyLength) {  // [batchTableJsonByteLength] [batchTableBinaryByteLength] [batchLength]
        parts.layout = B3dmParts::Layout::Legacy24;
        parts.headerBytes = 24;
        parts.batchTableJsonBytes = f[0];
        parts.batchTableBinaryBytes = f[1];
        parts.batchLength = f[2];
    } else {
        parts.featureTableJsonBytes = f[0];
        parts.featureTableBinaryBytes = f[1];
        parts.batchTableJsonBytes = f[2];
        parts.batchTableBinaryBytes = f[3];
    }
    if (parts.layout != B3dmParts::Layout::Current) {
        parts.warnings.push_back("legacy b3dm header (" + std::to_string(parts.headerBytes) + " bytes), read as CesiumJS does");
        if (parts.batchLength > kMaxBatchLength)
            c.fail("batchLength " + std::to_string(parts.batchLength) + " is too large", "header, batchLength");
    }
}

// Feature table: BATCH_LENGTH (required unless a legacy header gave it) and RTC_CENTER.
void readFeatureTable(const gltf::Ctx& c, const tiles10::Body& json, const tiles10::Body& bin, B3dmParts& parts) {
    parts.featureTableJson = tiles10::bodyText(json);
    const auto table = tiles10::parseTableJson(c, parts.featureTableJson, "feature table JSON");
    if (parts.layout == B3dmParts::Layout::Current) {
        auto n = tiles10::globalU32(c, table, bin, "BATCH_LENGTH", kMaxBatchLength);
        if (!n) c.fail("no BATCH_LENGTH (required)", "feature table JSON");
        parts.batchLength = *n;
    }
    parts.rtcCenter = tiles10::globalVec3(c, table, bin, "RTC_CENTER");
}

}  // namespace

B3dmParts parseB3dm(const std::vector<uint8_t>& b, const std::string& name) {
    const gltf::Ctx c{name};
    B3dmParts parts;
    readHeader(c, b, parts);
    uint64_t at = parts.headerBytes;
    auto ftJson = tiles10::section(c, b, at, parts.featureTableJsonBytes, "feature table JSON", kFields[3]);
    auto ftBin = tiles10::section(c, b, at, parts.featureTableBinaryBytes, "feature table binary", kFields[4]);
    auto btJson = tiles10::section(c, b, at, parts.batchTableJsonBytes, "batch table JSON", kFields[5]);
    auto btBin = tiles10::section(c, b, at, parts.batchTableBinaryBytes, "batch table binary", kFields[6]);
    if (at == b.size())
        c.fail("no embedded GLB (the tables end at byte " + std::to_string(at) + ", the end of the file)", "GLB");
    if (b.size() - at < 4 || std::memcmp(b.data() + at, "glTF", 4) != 0)
        c.fail("the content after the tables (byte " + std::to_string(at) + ") is not a GLB (no 'glTF' magic)", "GLB");
    readFeatureTable(c, ftJson, ftBin, parts);
    parts.batchTableJson = tiles10::bodyText(btJson);
    const auto batchTable = tiles10::parseTableJson(c, parts.batchTableJson, "batch table JSON");
    parts.batchTable = tiles10::batchProperties(c, batchTable, btBin, parts.batchLength, parts.warnings);
    parts.glb.assign(b.begin() + ptrdiff_t(at), b.end());
    return parts;
}

LoadedModel loadB3dm(const std::string& path, const LoadOptions& opts) {
    const gltf::Ctx c{path};
    B3dmParts parts = parseB3dm(gltf::readFile(c, path), path);
    LoadOptions content = opts;
    content.batchIdObjects = true;
    const auto rtc = parts.rtcCenter;
    auto adjust = [&](tinygltf::Model& m, std::vector<std::string>& warnings) {
        if (rtc) tiles10::addRtcCenter(m, *rtc, warnings);
    };
    const std::string base = std::filesystem::path(path).parent_path().string();
    LoadedModel out;
    try {
        out = gltf::loadGltfContent(c, std::move(parts.glb), base, content, adjust);
    } catch (const Error& e) {
        // "<file>: <what>" becomes "<file>: embedded GLB: <what>".
        const std::string m = e.what(), prefix = path + ": ";
        if (m.rfind(prefix, 0) != 0) throw;
        throw Error(prefix + "embedded GLB: " + m.substr(prefix.size()), e.exitCode());
    }
    out.format = "b3dm";
    out.warnings.insert(out.warnings.begin(), parts.warnings.begin(), parts.warnings.end());
    tiles10::applyBatchTable(parts.batchTable, parts.batchLength, out);
    return out;
}

}  // namespace vedute::models
