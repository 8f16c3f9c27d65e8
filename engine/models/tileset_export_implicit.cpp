// The written quadtree as 3D Tiles 1.1 implicit tiling: one tile with
// "implicitTiling" (QUADTREE; subtreeLevels = availableLevels = the tree's
// depth + 1, so one subtree file, subtrees/0/0/0.subtree, holds it all),
// content URIs by the template content/{level}/{x}/{y}.glb. The subtree's
// tileAvailability marks the tree's nodes, its contentAvailability those
// with content (leaf objects, inner prisms or districts); childSubtreeAvailability is
// constant 0. Bitstreams: level L's tiles after those of levels 0..L-1, in
// Morton order (x in bit 0, y in bit 1 of each digit), least significant
// bit first. Tile boxes are the root square's regular subdivision (as
// implicit tiling derives them), so an object on a quadrant's border may
// reach half its size beyond its tile's box; geometric errors halve each
// level.
#include "models/tileset_export_tree.hpp"

#include "core/error.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>

namespace vedute::models::tileset_export {

namespace {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

uint64_t morton(uint32_t x, uint32_t y) {
    uint64_t m = 0;
    for (int b = 0; b < 32; ++b) m |= (uint64_t((x >> b) & 1u) << (2 * b)) | (uint64_t((y >> b) & 1u) << (2 * b + 1));
    return m;
}

struct Bits {
    std::vector<uint8_t> bytes;
    uint64_t set = 0;
    void mark(uint64_t i) {
        if (!(bytes[size_t(i / 8)] & (1u << (i % 8)))) ++set;
        bytes[size_t(i / 8)] |= uint8_t(1u << (i % 8));
    }
};

void mark(const Node& n, Bits& tiles, Bits& content) {
    const uint64_t first = ((uint64_t(1) << (2 * n.level)) - 1) / 3;  // tiles of the levels above
    const uint64_t i = first + morton(n.x, n.y);
    tiles.mark(i);
    if (n.hasContent()) content.mark(i);
    for (const Node& c : n.children) mark(c, tiles, content);
}

int depthOf(const Node& n) {
    int d = n.level;
    for (const Node& c : n.children) d = std::max(d, depthOf(c));
    return d;
}

void pad8(std::string& s, char fill) { s.resize((s.size() + 7) & ~size_t(7), fill); }

void writeFile(const fs::path& file, const std::string& bytes, const std::string& tilesetPath) {
    std::error_code ec;
    fs::create_directories(file.parent_path(), ec);
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    if (ec || !out) throw Error(tilesetPath + ": cannot write: " + file.string() + ": " + std::strerror(errno), kExitOutput);
    out.write(bytes.data(), std::streamsize(bytes.size()));
    out.close();
    if (!out) throw Error(tilesetPath + ": cannot write: " + file.string() + ": write error (disk full?)", kExitOutput);
}

// The binary subtree: header "subt", version 1, JSON and binary lengths (8-byte padded).
std::string subtreeFile(const Bits& tiles, const Bits& content) {
    std::string bin(tiles.bytes.begin(), tiles.bytes.end());
    pad8(bin, '\0');
    const size_t contentOffset = bin.size();
    bin.append(content.bytes.begin(), content.bytes.end());
    pad8(bin, '\0');
    ojson j;
    j["buffers"] = ojson::array({{{"byteLength", bin.size()}}});
    j["bufferViews"] = ojson::array({{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", tiles.bytes.size()}},
                                     {{"buffer", 0}, {"byteOffset", contentOffset}, {"byteLength", content.bytes.size()}}});
    j["tileAvailability"] = {{"bitstream", 0}, {"availableCount", tiles.set}};
    j["contentAvailability"] = ojson::array({{{"bitstream", 1}, {"availableCount", content.set}}});
    j["childSubtreeAvailability"] = {{"constant", 0}};
    std::string text = j.dump();
    pad8(text, ' ');
    std::string out = "subt";
    auto put = [&](uint64_t v, int bytes) {
        for (int b = 0; b < bytes; ++b) out.push_back(char((v >> (8 * b)) & 0xff));
    };
    put(1, 4);
    put(text.size(), 8);
    put(bin.size(), 8);
    return out + text + bin;
}

}  // namespace

ojson boxVolume(const Box& b) {
    const glm::vec3 c = b.centre(), h = glm::max(0.5f * (b.hi - b.lo), glm::vec3(0.01f));
    return {{"box", {c.x, c.y, c.z, h.x, 0, 0, 0, h.y, 0, 0, 0, h.z}}};
}

std::string fillContentTemplate(int level, uint32_t x, uint32_t y) {
    return "content/" + std::to_string(level) + "/" + std::to_string(x) + "/" + std::to_string(y) + ".glb";
}

ojson implicitRoot(const Node& root, const Box& square, const fs::path& dir, const std::string& tilesetPath) {
    const int levels = depthOf(root) + 1;
    uint64_t count = 0;
    for (int l = 0; l < levels; ++l) count += uint64_t(1) << (2 * l);
    Bits tiles{std::vector<uint8_t>(size_t((count + 7) / 8), 0)}, content{tiles.bytes};
    mark(root, tiles, content);
    writeFile(dir / "subtrees" / "0" / "0" / "0.subtree", subtreeFile(tiles, content), tilesetPath);
    ojson t;
    t["boundingVolume"] = boxVolume(square);
    t["geometricError"] = double(root.error);
    t["refine"] = "REPLACE";
    t["content"] = {{"uri", kContentTemplate}};
    t["implicitTiling"] = {{"subdivisionScheme", "QUADTREE"},
                           {"subtreeLevels", levels},
                           {"availableLevels", levels},
                           {"subtrees", {{"uri", "subtrees/{level}/{x}/{y}.subtree"}}}};
    return t;
}

}  // namespace vedute::models::tileset_export
