// Subtree files of 3D Tiles 1.1 implicit tiling: the binary form (a 24-byte
// header "subt", version 1, JSON and binary chunk lengths; then the JSON,
// then the binary chunk) or plain JSON; buffers (the binary chunk, or
// external files next to the subtree), buffer views and the three kinds of
// availability. Every length is checked against what the file holds.
#include "models/tileset_implicit.hpp"

#include "core/error.hpp"
#include "core/file_read.hpp"

#include <cstring>
#include <filesystem>

namespace vedute::models::tiles {

namespace fs = std::filesystem;
using json_checks::json;

namespace {

inline constexpr uint64_t kMaxSubtreeBytes = uint64_t(256) << 20;

uint64_t readU64(const std::string& s, size_t at) {
    uint64_t v = 0;
    std::memcpy(&v, s.data() + at, 8);
    return v;  // little-endian, as the hosts we build for
}

uint64_t integer(const json_checks::Ctx& c, const json& j, const std::string& path, uint64_t hi) {
    if (!j.is_number_integer() || j.get<int64_t>() < 0 || uint64_t(j.get<int64_t>()) > hi)
        c.fail(path, "must be an integer from 0 to " + std::to_string(hi));
    return j.get<uint64_t>();
}

const json& member(const json_checks::Ctx& c, const json& j, const char* key, const std::string& path) {
    if (!j.is_object()) c.fail(path, std::string("expected an object, got ") + j.type_name());
    if (!j.contains(key)) c.fail(path + "/" + key, "missing");
    return j[key];
}

}  // namespace

struct SubtreeParser {
    json_checks::Ctx c;
    std::vector<std::string> buffers;
    struct View {
        size_t buffer;
        uint64_t offset, length;
    };
    std::vector<View> views;

    void readBuffers(const json& doc, const std::string& binary) {
        bool binaryUsed = false;
        if (!doc.contains("buffers")) return;
        const json& list = doc["buffers"];
        if (!list.is_array()) c.fail("/buffers", "expected an array");
        for (size_t k = 0; k < list.size(); ++k) {
            const std::string at = "/buffers/" + std::to_string(k);
            const uint64_t length = integer(c, member(c, list[k], "byteLength", at), at + "/byteLength", kMaxSubtreeBytes);
            std::string data;
            if (list[k].contains("uri")) {
                const std::string uri = json_checks::string(c, list[k]["uri"], at + "/uri");
                data = readSmallFile((fs::path(c.origin).parent_path() / uri).string(), "subtree buffer", kMaxSubtreeBytes);
            } else if (!binaryUsed) {
                data = binary;
                binaryUsed = true;
            }
            if (data.size() < length)
                c.fail(at + "/byteLength", std::to_string(length) + " bytes, but its data has " +
                                               std::to_string(data.size()) + " (truncated)");
            buffers.push_back(std::move(data));
        }
    }

    void readViews(const json& doc) {
        if (!doc.contains("bufferViews")) return;
        const json& list = doc["bufferViews"];
        if (!list.is_array()) c.fail("/bufferViews", "expected an array");
        for (size_t k = 0; k < list.size(); ++k) {
            const std::string at = "/bufferViews/" + std::to_string(k);
            View v{};
            v.buffer = size_t(integer(c, member(c, list[k], "buffer", at), at + "/buffer", buffers.size() ? buffers.size() - 1 : 0));
            if (v.buffer >= buffers.size()) c.fail(at + "/buffer", "no such buffer");
            v.offset = list[k].contains("byteOffset") ? integer(c, list[k]["byteOffset"], at + "/byteOffset", kMaxSubtreeBytes) : 0;
            v.length = integer(c, member(c, list[k], "byteLength", at), at + "/byteLength", kMaxSubtreeBytes);
            if (v.offset + v.length > buffers[v.buffer].size())
                c.fail(at, "bytes " + std::to_string(v.offset) + ".." + std::to_string(v.offset + v.length) +
                               " lie outside buffer " + std::to_string(v.buffer) + " (" +
                               std::to_string(buffers[v.buffer].size()) + " bytes)");
            views.push_back(v);
        }
    }

    Subtree::Availability availability(const json& j, const std::string& path, uint64_t bits) {
        if (!j.is_object()) c.fail(path, std::string("expected an object, got ") + j.type_name());
        Subtree::Availability a;
        if (j.contains("constant")) {
            a.value = integer(c, j["constant"], path + "/constant", 1) == 1;
            return a;
        }
        const char* key = j.contains("bitstream") ? "bitstream" : j.contains("bufferView") ? "bufferView" : nullptr;
        if (!key) c.fail(path, "has neither \"bitstream\" nor \"constant\"");
        const std::string at = path + "/" + key;
        const uint64_t k = integer(c, j[key], at, views.empty() ? 0 : views.size() - 1);
        if (k >= views.size()) c.fail(at, "no such buffer view");
        const View& v = views[k];
        const uint64_t need = (bits + 7) / 8;
        if (v.length < need)
            c.fail(at, "bitstream of " + std::to_string(v.length) + " bytes, needs " + std::to_string(need) + " for " +
                           std::to_string(bits) + " tiles (truncated)");
        a.constant = false;
        a.bits.assign(buffers[v.buffer].begin() + ptrdiff_t(v.offset), buffers[v.buffer].begin() + ptrdiff_t(v.offset + need));
        return a;
    }
};

Subtree::Subtree(const std::string& file, const ImplicitTiling& t) {
    std::error_code ec;  // a name the system refuses (too long) is just missing
    if (!fs::exists(file, ec)) throw Error(file + ": no such file");
    const std::string bytes = readSmallFile(file, "subtree", kMaxSubtreeBytes);
    SubtreeParser p{json_checks::Ctx{file}, {}, {}};
    std::string jsonText = bytes, binary;
    if (bytes.size() >= 4 && bytes.compare(0, 4, "subt") == 0) {
        if (bytes.size() < 24) throw Error(file + ": subtree header truncated (" + std::to_string(bytes.size()) + " bytes of 24)");
        const uint64_t jsonLength = readU64(bytes, 8), binLength = readU64(bytes, 16);
        if (jsonLength > bytes.size() - 24 || binLength > bytes.size() - 24 - jsonLength)
            throw Error(file + ": subtree chunks (JSON " + std::to_string(jsonLength) + " bytes, binary " +
                        std::to_string(binLength) + ") run past the file's " + std::to_string(bytes.size()) +
                        " bytes (truncated)");
        jsonText = bytes.substr(24, size_t(jsonLength));
        binary = bytes.substr(size_t(24 + jsonLength), size_t(binLength));
    }
    const json doc = json_checks::parse(jsonText, file);
    if (!doc.is_object()) p.c.fail("/", "a subtree must be a JSON object");
    p.readBuffers(doc, binary);
    p.readViews(doc);
    const uint64_t n = t.octree ? 8 : 4;
    uint64_t levelTiles = 1, tilesInSubtree = 0;
    for (int l = 0; l < t.subtreeLevels; ++l, levelTiles *= n) tilesInSubtree += levelTiles;
    tiles_ = p.availability(member(p.c, doc, "tileAvailability", ""), "/tileAvailability", tilesInSubtree);
    children_ = p.availability(member(p.c, doc, "childSubtreeAvailability", ""), "/childSubtreeAvailability", levelTiles);
    if (doc.contains("contentAvailability")) {
        const json& ca = doc["contentAvailability"];
        if (ca.is_array()) {
            for (size_t k = 0; k < std::min(ca.size(), t.contentUris.size()); ++k)  // the rest name no content
                content_.push_back(p.availability(ca[k], "/contentAvailability/" + std::to_string(k), tilesInSubtree));
        } else {  // the draft's single object
            content_.push_back(p.availability(ca, "/contentAvailability", tilesInSubtree));
        }
    }
}

}  // namespace vedute::models::tiles
