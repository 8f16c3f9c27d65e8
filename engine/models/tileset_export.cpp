#include "models/tileset_export.hpp"

#include "core/error.hpp"
#include "models/gltf_export.hpp"

#include <glm/common.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <unordered_map>

namespace vedute::models {

namespace {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

struct Box {
    glm::vec3 lo{std::numeric_limits<float>::max()}, hi{-std::numeric_limits<float>::max()};
    void grow(glm::vec3 p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    void grow(const Box& b) {
        lo = glm::min(lo, b.lo);
        hi = glm::max(hi, b.hi);
    }
    bool empty() const { return lo.x > hi.x; }
    glm::vec3 centre() const { return 0.5f * (lo + hi); }
};

// The quadtree: a node covers an xy square; leaves hold objects, the
// deepest inner nodes the prisms whose centres they cover.
struct Node {
    int level = 0;
    uint32_t x = 0, y = 0;
    std::vector<uint32_t> objects, prisms;
    std::vector<Node> children;
    Box bounds;        // of what it and its children hold
    float tallest = 0; // the tallest object under it (m)
};

struct Builder {
    const city::CityMesh& mesh;
    const TilesetExportOptions& opts;
    std::vector<Box> objectBox;

    void split(Node& n, glm::vec2 lo, glm::vec2 hi) {
        for (uint32_t o : n.objects) {
            n.bounds.grow(objectBox[o]);
            n.tallest = std::max(n.tallest, objectBox[o].hi.z - objectBox[o].lo.z);
        }
        if (n.objects.size() <= opts.maxObjectsPerTile || n.level >= opts.maxDepth) return;
        const glm::vec2 mid = 0.5f * (lo + hi);
        n.children.resize(4);
        for (int k = 0; k < 4; ++k) {
            Node& c = n.children[size_t(k)];
            c.level = n.level + 1;
            c.x = 2 * n.x + uint32_t(k & 1);
            c.y = 2 * n.y + uint32_t(k >> 1);
        }
        for (uint32_t o : n.objects) {
            const glm::vec3 c = objectBox[o].centre();
            n.children[size_t((c.x >= mid.x ? 1 : 0) + (c.y >= mid.y ? 2 : 0))].objects.push_back(o);
        }
        n.objects.clear();
        for (int k = 0; k < 4; ++k) {
            const glm::vec2 clo((k & 1) ? mid.x : lo.x, (k & 2) ? mid.y : lo.y);
            const glm::vec2 chi((k & 1) ? hi.x : mid.x, (k & 2) ? hi.y : mid.y);
            split(n.children[size_t(k)], clo, chi);
        }
        // Empty quadrants are not tiles.
        std::erase_if(n.children, [](const Node& c) { return c.objects.empty() && c.children.empty(); });
    }

    // A prism goes to the deepest inner node whose square holds its centre;
    // the boxes on the way grow to hold it.
    static void placePrism(Node& n, uint32_t p, const Box& box, glm::vec2 lo, glm::vec2 hi) {
        if (n.children.empty()) return;  // a leaf: its objects are drawn, no stand-in needed
        n.bounds.grow(box);
        const glm::vec3 c = box.centre();
        const glm::vec2 mid = 0.5f * (lo + hi);
        const uint32_t qx = c.x >= mid.x ? 1 : 0, qy = c.y >= mid.y ? 1 : 0;
        for (Node& ch : n.children)
            if (ch.x == 2 * n.x + qx && ch.y == 2 * n.y + qy && !ch.children.empty())
                return placePrism(ch, p, box, {qx ? mid.x : lo.x, qy ? mid.y : lo.y}, {qx ? hi.x : mid.x, qy ? hi.y : mid.y});
        n.prisms.push_back(p);
    }
};

Box rangeBox(const city::CityMesh& m, const city::BuildingRange& r) {
    Box b;
    for (uint32_t k = r.firstIndex; k < r.firstIndex + r.indexCount; ++k) b.grow(m.vertices[m.indices[k]].pos);
    return b;
}

ojson boxVolume(const Box& b) {
    const glm::vec3 c = b.centre(), h = glm::max(0.5f * (b.hi - b.lo), glm::vec3(0.01f));
    return {{"box", {c.x, c.y, c.z, h.x, 0, 0, 0, h.y, 0, 0, 0, h.z}}};
}

ojson matrixJson(const glm::dmat4& m) {
    ojson a = ojson::array();
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) a.push_back(m[c][r]);
    return a;
}

struct Writer {
    const city::CityMesh& mesh;
    const std::vector<std::string>& names;
    fs::path dir;
    TilesetExportSummary summary;

    // Names stay unique across tiles: the source's, else by the object's own index.
    std::string nameOf(uint32_t r) const {
        if (r < names.size() && !names[r].empty()) return names[r];
        const city::BuildingRange& b = mesh.buildings[r];
        return std::string(b.generalized ? "block " : b.trees ? "trees " : "building ") + std::to_string(r);
    }

    std::string writeContent(const std::string& stem, const std::vector<uint32_t>& ranges, bool ground) {
        const city::CityMesh part = subMesh(mesh, ranges, ground);
        std::vector<std::string> partNames;
        for (uint32_t r : ranges) partNames.push_back(nameOf(r));
        const std::string uri = "content/" + stem + ".glb";
        writeGltf((dir / uri).string(), part, glm::dvec3(0.0), partNames);
        ++summary.contentFiles;
        return uri;
    }

    ojson tile(const Node& n) {
        ++summary.tiles;
        summary.depth = std::max(summary.depth, n.level);
        ojson t;
        t["boundingVolume"] = boxVolume(n.bounds);
        t["geometricError"] = n.children.empty() ? 0.0 : double(n.tallest);
        const std::string stem = std::to_string(n.level) + "_" + std::to_string(n.x) + "_" + std::to_string(n.y);
        if (!n.objects.empty()) {
            t["content"] = {{"uri", writeContent(stem, n.objects, false)}};
            summary.leafObjects += uint32_t(n.objects.size());
        } else if (!n.prisms.empty()) {
            t["content"] = {{"uri", writeContent(stem, n.prisms, false)}};
            summary.prisms += uint32_t(n.prisms.size());
        }
        if (!n.children.empty()) {
            t["refine"] = "REPLACE";
            t["children"] = ojson::array();
            for (const Node& c : n.children) t["children"].push_back(tile(c));
        }
        return t;
    }
};

void writeJsonAtomically(const fs::path& path, const std::string& text) {
    static std::atomic<uint32_t> counter{0};
    std::random_device rd;
    const std::string tmp = path.string() + ".tmp-" + std::to_string(rd()) + "-" + std::to_string(counter++);
    {
        std::ofstream out(tmp, std::ios::trunc);
        if (!out) throw Error(path.string() + ": cannot write: " + std::strerror(errno), kExitOutput);
        out << text;
        out.close();
        if (!out) {
            std::error_code ec;
            fs::remove(tmp, ec);
            throw Error(path.string() + ": cannot write: write error (disk full?)", kExitOutput);
        }
    }
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throw Error(path.string() + ": cannot write: " + ec.message(), kExitOutput);
    }
}

}  // namespace

city::CityMesh subMesh(const city::CityMesh& mesh, const std::vector<uint32_t>& ranges, bool withGround) {
    city::CityMesh out;
    out.hintColors = mesh.hintColors;
    out.closedShells = mesh.closedShells;
    std::unordered_map<uint32_t, uint32_t> remap;
    auto copyIndices = [&](uint32_t first, uint32_t count, uint32_t building) {
        for (uint32_t k = first; k < first + count; ++k) {
            const uint32_t v = mesh.indices[k];
            auto [it, fresh] = remap.try_emplace(v, uint32_t(out.vertices.size()));
            if (fresh) {
                city::MeshVertex mv = mesh.vertices[v];
                mv.building = building;
                out.vertices.push_back(mv);
            }
            out.indices.push_back(it->second);
        }
    };
    bool first = true;
    auto grow = [&](glm::vec3 p) {
        out.boundsMin = first ? p : glm::min(out.boundsMin, p);
        out.boundsMax = first ? p : glm::max(out.boundsMax, p);
        first = false;
    };
    for (uint32_t r : ranges) {
        city::BuildingRange b = mesh.buildings.at(r);
        const uint32_t index = uint32_t(out.buildings.size());
        remap.clear();  // a vertex belongs to one object
        const uint32_t firstIndex = uint32_t(out.indices.size()), firstEdge = uint32_t(out.edges.size());
        copyIndices(b.firstIndex, b.indexCount, index);
        for (uint32_t e = b.firstEdge; e < b.firstEdge + b.edgeCount; ++e) {
            city::MeshEdge me = mesh.edges[e];
            me.building = index;
            out.edges.push_back(me);
        }
        b.firstIndex = firstIndex;
        b.firstEdge = firstEdge;
        b.generalized = false;
        out.buildings.push_back(b);
    }
    for (const auto& v : out.vertices) grow(v.pos);
    out.groundFirstIndex = uint32_t(out.indices.size());
    if (withGround && mesh.groundIndexCount > 0) {
        remap.clear();
        copyIndices(mesh.groundFirstIndex, mesh.groundIndexCount, city::kNoBuilding);
        for (uint32_t k = out.groundFirstIndex; k < out.indices.size(); ++k) grow(out.vertices[out.indices[k]].pos);
    }
    out.groundIndexCount = uint32_t(out.indices.size()) - out.groundFirstIndex;
    return out;
}

TilesetExportSummary writeTileset(const std::string& tilesetPath, const city::CityMesh& mesh, glm::dvec3 origin,
                                  const GeoFrame& frame, const std::vector<std::string>& names,
                                  const TilesetExportOptions& opts) {
    const fs::path path(tilesetPath);
    if (path.extension() != ".json") throw Error(tilesetPath + ": a tileset is written as a .json file", kExitOutput);
    if (opts.maxObjectsPerTile == 0) throw Error(tilesetPath + ": at least one object a tile", kExitUsage);
    const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
    std::error_code ec;
    fs::create_directories(dir / "content", ec);
    if (ec) throw Error(tilesetPath + ": cannot write: " + (dir / "content").string() + ": " + ec.message(), kExitOutput);

    Builder b{mesh, opts, {}};
    Node root;
    std::vector<uint32_t> prisms;
    glm::vec2 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    b.objectBox.resize(mesh.buildings.size());
    for (uint32_t i = 0; i < mesh.buildings.size(); ++i) {
        b.objectBox[i] = rangeBox(mesh, mesh.buildings[i]);
        if (b.objectBox[i].empty()) continue;
        (mesh.buildings[i].generalized ? prisms : root.objects).push_back(i);
        lo = glm::min(lo, glm::vec2(b.objectBox[i].centre()));
        hi = glm::max(hi, glm::vec2(b.objectBox[i].centre()));
    }
    if (root.objects.empty()) throw Error(tilesetPath + ": nothing to write (no objects)", kExitUsage);
    const float side = std::max(hi.x - lo.x, hi.y - lo.y) * 1.0001f + 1e-3f;  // a square, every centre inside
    hi = lo + glm::vec2(side);
    b.split(root, lo, hi);
    for (uint32_t p : prisms) Builder::placePrism(root, p, b.objectBox[p], lo, hi);

    Writer w{mesh, names, dir, {}};
    ojson objects = w.tile(root);
    // The ground under everything: an ADD root, always drawn.
    Box ground;
    for (uint32_t k = mesh.groundFirstIndex; k < mesh.groundFirstIndex + mesh.groundIndexCount; ++k)
        ground.grow(mesh.vertices[mesh.indices[k]].pos);
    Box all = root.bounds;
    if (!ground.empty()) all.grow(ground);
    ojson top;
    top["boundingVolume"] = boxVolume(all);
    top["geometricError"] = std::max(double(root.tallest), double(glm::length(all.hi - all.lo)) / 16.0);
    top["refine"] = "ADD";
    glm::dmat4 transform = glm::translate(glm::dmat4(1.0), origin);
    if (frame.geocentric) transform = frame.localToEcef * transform;
    top["transform"] = matrixJson(transform);
    if (!ground.empty()) top["content"] = {{"uri", w.writeContent("ground", {}, true)}};
    top["children"] = ojson::array({objects});
    ++w.summary.tiles;

    ojson ts;
    ts["asset"] = {{"version", "1.1"}, {"generator", "Vedute"}};
    ts["geometricError"] = double(top["geometricError"]) * 2.0;
    ts["root"] = top;
    writeJsonAtomically(path, ts.dump(1) + "\n");
    return w.summary;
}

}  // namespace vedute::models
