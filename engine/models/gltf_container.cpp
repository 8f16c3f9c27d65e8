#include "models/gltf_container.hpp"

#include <cstring>
#include <filesystem>
#include <fstream>

namespace vedute::models::gltf {

namespace {

namespace fs = std::filesystem;

constexpr uint32_t kChunkJson = 0x4E4F534Au;  // "JSON"
constexpr uint32_t kChunkBin = 0x004E4942u;   // "BIN\0"

uint32_t readU32(const uint8_t* p) {
    return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

// The 12-byte header checked; the GLB's length (at most the file's).
uint64_t glbLength(const Ctx& c, const std::vector<uint8_t>& b, std::vector<std::string>& warnings) {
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
    return length;
}

// One chunk's contents into `parts`: JSON must be chunk 0, BIN is taken as
// chunk 1 only, anything else is ignored (but cannot come first).
void takeChunk(const Ctx& c, int chunk, uint32_t type, const uint8_t* data, uint64_t len, const std::string& where,
               GlbParts& parts, bool& hasJson, std::vector<std::string>& warnings) {
    if (type == kChunkJson) {
        if (chunk != 0) c.fail("the JSON chunk must be the first chunk", where);
        parts.json.assign(reinterpret_cast<const char*>(data), size_t(len));
        hasJson = true;
    } else if (type == kChunkBin) {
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
}

}  // namespace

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

GlbParts splitGlb(const Ctx& c, const std::vector<uint8_t>& b, std::vector<std::string>& warnings) {
    const uint64_t length = glbLength(c, b, warnings);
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
        takeChunk(c, chunk, type, b.data() + off + 8, len, where, parts, hasJson, warnings);
        off += 8 + len;
    }
    if (!hasJson) c.fail("GLB without a JSON chunk", "GLB header");
    if (parts.json.find_first_not_of(" \t\r\n") == std::string::npos) c.fail("empty JSON chunk", "GLB chunk 0");
    return parts;
}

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
    put(16, kChunkJson);
    std::memcpy(out.data() + 20, p.json.data(), p.json.size());
    std::memset(out.data() + 20 + p.json.size(), ' ', size_t(jsonLen - p.json.size()));
    if (bin) {
        const size_t at = size_t(20 + jsonLen);
        put(at, uint32_t(binLen));
        put(at + 4, kChunkBin);
        std::memcpy(out.data() + at + 8, p.bin, size_t(p.binSize));
    }
    return out;
}

}  // namespace vedute::models::gltf
