#include "models/tileset_export.hpp"

#include "core/error.hpp"
#include "models/gltf_export.hpp"
#include "models/tileset_districts.hpp"
#include "models/tileset_export_tree.hpp"
#include "models/tileset_ground.hpp"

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
using tileset_export::Box;
using tileset_export::Node;

struct Builder {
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

    // Districts over the prisms of each inner node's inner children
    // (square lo..lo+side), and the nodes' errors; returns the prisms under `n`.
    std::vector<uint32_t> addDistricts(Node& n, glm::vec2 lo, float side) const {
        std::vector<uint32_t> below;
        const float half = 0.5f * side;
        float childError = 0.0f;
        for (Node& c : n.children) {
            const glm::vec2 clo = lo + glm::vec2(float(c.x - 2 * n.x), float(c.y - 2 * n.y)) * half;
            const std::vector<uint32_t> sub = addDistricts(c, clo, half);
            below.insert(below.end(), sub.begin(), sub.end());
            childError = std::max(childError, c.error);
        }
        if (!below.empty()) n.districts = tileset_export::districtBoxes(objectBox, below, lo, side);
        if (!n.children.empty()) n.error = std::max(n.tallest, childError);
        // Twice the largest child's, not a share of the side alone: near the
        // prisms a cell is smaller than the tallest building, and levels of
        // equal error refine together (the coarser is never drawn). A deep
        // branch raises its ancestors' errors: they refine a little early.
        if (!n.districts.empty())
            n.error = std::max({n.error, 2.0f * childError, side / float(tileset_export::kDistrictGrid)});
        below.insert(below.end(), n.prisms.begin(), n.prisms.end());
        return below;
    }
};

Box rangeBox(const city::CityMesh& m, const city::BuildingRange& r) {
    Box b;
    for (uint32_t k = r.firstIndex; k < r.firstIndex + r.indexCount; ++k) b.grow(m.vertices[m.indices[k]].pos);
    return b;
}

ojson matrixJson(const glm::dmat4& m) {
    ojson a = ojson::array();
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) a.push_back(m[c][r]);
    return a;
}

size_t countContents(const Node& n) {
    size_t k = n.hasContent() ? 1 : 0;
    for (const Node& c : n.children) k += countContents(c);
    return k;
}

struct Writer {
    const TilesetSource& source;
    const city::CityMesh& groundMesh;  // the whole ground, cut along the tree (Node::ground)
    const TilesetExportOptions& opts;
    fs::path dir;
    size_t totalContents = 0;
    TilesetExportSummary summary;

    std::string nameOf(uint32_t r) const {
        std::string name = source.name(r);
        if (!name.empty()) return name;
        glm::vec3 lo, hi;
        bool prism = false;
        source.box(r, lo, hi, prism);
        return std::string(prism ? "block " : "building ") + std::to_string(r);
    }

    // The objects (and the districts and ground of `node`) as the GLB
    // `uri`, their features named.
    void writeContent(const std::string& uri, const std::vector<uint32_t>& ranges, const Node& node) {
        city::CityMesh part = source.mesh(ranges, false);
        std::vector<std::string> partNames;
        GltfExportOptions go;
        go.features = true;
        for (uint32_t r : ranges) {
            partNames.push_back(nameOf(r));
            go.facts.push_back(source.facts(r));
        }
        if (!node.districts.empty()) appendDistricts(node, part, partNames, go.facts);
        if (!node.ground.empty()) {
            tileset_export::appendGround(groundMesh, node.ground, part);
            ++summary.grounds;
        }
        writePart(uri, part, partNames, go);
    }

    void writePart(const std::string& uri, const city::CityMesh& part, const std::vector<std::string>& partNames,
                   const GltfExportOptions& go) {
        const fs::path file = dir / uri;
        std::error_code ec;
        fs::create_directories(file.parent_path(), ec);
        if (ec) throw Error(file.string() + ": cannot write: " + ec.message(), kExitOutput);
        writeGltf(file.string(), part, glm::dvec3(0.0), partNames, go);
        ++summary.contentFiles;
        if (opts.progress) opts.progress(summary.contentFiles, totalContents);
    }

    void appendDistricts(const Node& n, city::CityMesh& part, std::vector<std::string>& names,
                         std::vector<ObjectFacts>& facts) {
        const size_t first = part.buildings.size();
        tileset_export::meshDistricts(n.districts, part);
        const std::string tile = std::to_string(n.level) + "_" + std::to_string(n.x) + "_" + std::to_string(n.y);
        for (size_t k = first; k < part.buildings.size(); ++k) {
            part.buildings[k].generalized = false;  // as subMesh leaves the prisms
            names.push_back("district " + tile + " " + std::to_string(k - first));
            facts.push_back({"district", -1.0f, ""});
        }
        part.boundsMin = part.boundsMax = part.vertices.front().pos;
        for (const auto& v : part.vertices) {
            part.boundsMin = glm::min(part.boundsMin, v.pos);
            part.boundsMax = glm::max(part.boundsMax, v.pos);
        }
        summary.districts += uint32_t(n.districts.size());
    }

    // The node's own content (leaf objects, or inner prisms and districts) as `uri`; whether it has one.
    bool nodeContent(const Node& n, const std::string& uri) {
        summary.depth = std::max(summary.depth, n.level);
        if (!n.objects.empty()) {
            writeContent(uri, n.objects, n);
            summary.leafObjects += uint32_t(n.objects.size());
        } else if (!n.prisms.empty() || !n.districts.empty()) {
            writeContent(uri, n.prisms, n);
            summary.prisms += uint32_t(n.prisms.size());
        } else {
            return false;
        }
        return true;
    }

    ojson tile(const Node& n) {
        ++summary.tiles;
        ojson t;
        t["boundingVolume"] = tileset_export::boxVolume(n.bounds);
        t["geometricError"] = double(n.error);
        const std::string uri =
            "content/" + std::to_string(n.level) + "_" + std::to_string(n.x) + "_" + std::to_string(n.y) + ".glb";
        if (nodeContent(n, uri)) t["content"] = {{"uri", uri}};
        if (!n.children.empty()) {
            t["refine"] = "REPLACE";
            t["children"] = ojson::array();
            for (const Node& c : n.children) t["children"].push_back(tile(c));
        }
        return t;
    }

    // Every node's content by the implicit template; the tiles counted.
    void implicitContents(const Node& n) {
        ++summary.tiles;
        nodeContent(n, tileset_export::fillContentTemplate(n.level, n.x, n.y));
        for (const Node& c : n.children) implicitContents(c);
    }
};

// A source over a mesh already in memory (writeTileset of a CityMesh).
class MeshSource : public TilesetSource {
public:
    MeshSource(const city::CityMesh& mesh, const std::vector<std::string>& names, const std::vector<ObjectFacts>& facts)
        : mesh_(mesh), names_(names), facts_(facts) {}
    size_t objects() const override { return mesh_.buildings.size(); }
    void box(uint32_t i, glm::vec3& lo, glm::vec3& hi, bool& prism) const override {
        const Box b = rangeBox(mesh_, mesh_.buildings[i]);
        lo = b.lo;
        hi = b.hi;
        prism = mesh_.buildings[i].generalized;
    }
    city::CityMesh mesh(const std::vector<uint32_t>& objects, bool ground) const override {
        return subMesh(mesh_, objects, ground);
    }
    std::string name(uint32_t r) const override {
        if (r < names_.size() && !names_[r].empty()) return names_[r];
        const city::BuildingRange& b = mesh_.buildings[r];
        return std::string(b.generalized ? "block " : b.trees ? "trees " : "building ") + std::to_string(r);
    }
    ObjectFacts facts(uint32_t r) const override {
        ObjectFacts f = r < facts_.size() ? facts_[r] : ObjectFacts{};
        const city::BuildingRange& b = mesh_.buildings[r];
        if (f.cls.empty()) f.cls = b.generalized ? "block" : b.trees ? "trees" : "building";
        return f;
    }

private:
    const city::CityMesh& mesh_;
    const std::vector<std::string>& names_;
    const std::vector<ObjectFacts>& facts_;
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
    const MeshSource source(mesh, names, opts.facts);
    return writeTileset(tilesetPath, source, origin, frame, opts);
}

TilesetExportSummary writeTileset(const std::string& tilesetPath, const TilesetSource& source, glm::dvec3 origin,
                                  const GeoFrame& frame, const TilesetExportOptions& opts) {
    const fs::path path(tilesetPath);
    if (path.extension() != ".json") throw Error(tilesetPath + ": a tileset is written as a .json file", kExitOutput);
    if (opts.maxObjectsPerTile == 0) throw Error(tilesetPath + ": at least one object a tile", kExitUsage);
    const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
    std::error_code ec;
    fs::create_directories(dir / "content", ec);
    if (ec) throw Error(tilesetPath + ": cannot write: " + (dir / "content").string() + ": " + ec.message(), kExitOutput);

    TilesetExportOptions treeOpts = opts;
    if (opts.implicitTiling) treeOpts.maxDepth = std::min(opts.maxDepth, tileset_export::kMaxImplicitDepth);
    Builder b{treeOpts, {}};
    Node root;
    std::vector<uint32_t> prisms;
    glm::vec2 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    b.objectBox.resize(source.objects());
    for (uint32_t i = 0; i < b.objectBox.size(); ++i) {
        bool prism = false;
        source.box(i, b.objectBox[i].lo, b.objectBox[i].hi, prism);
        if (b.objectBox[i].empty()) continue;
        (prism ? prisms : root.objects).push_back(i);
        lo = glm::min(lo, glm::vec2(b.objectBox[i].centre()));
        hi = glm::max(hi, glm::vec2(b.objectBox[i].centre()));
    }
    if (root.objects.empty()) throw Error(tilesetPath + ": nothing to write (no objects)", kExitUsage);
    const float side = std::max(hi.x - lo.x, hi.y - lo.y) * 1.0001f + 1e-3f;  // a square, every centre inside
    hi = lo + glm::vec2(side);
    b.split(root, lo, hi);
    for (uint32_t p : prisms) Builder::placePrism(root, p, b.objectBox[p], lo, hi);
    b.addDistricts(root, lo, side);
    std::vector<Box>().swap(b.objectBox);

    // The ground under everything, held while the tiles are written: the
    // block surfaces go to the leaves, the rest to the ADD root (always drawn).
    const city::CityMesh groundMesh = source.mesh({}, true);
    Box ground;
    for (uint32_t k = groundMesh.groundFirstIndex; k < groundMesh.groundFirstIndex + groundMesh.groundIndexCount; ++k)
        ground.grow(groundMesh.vertices[groundMesh.indices[k]].pos);
    const std::vector<uint32_t> rootGround = tileset_export::cutGround(groundMesh, root, lo, side, opts.implicitTiling);
    Writer w{source, groundMesh, opts, dir, countContents(root) + (rootGround.empty() ? 0 : 1), {}};
    ojson objects;
    if (opts.implicitTiling) {
        Box square;  // the root square, as tall as what it holds
        square.lo = glm::vec3(lo, root.bounds.lo.z);
        square.hi = glm::vec3(hi, root.bounds.hi.z);
        objects = tileset_export::implicitRoot(root, square, dir, tilesetPath);
        w.implicitContents(root);
    } else {
        objects = w.tile(root);
    }
    Box all = root.bounds;
    if (!ground.empty()) all.grow(ground);
    ojson top;
    top["boundingVolume"] = tileset_export::boxVolume(all);
    top["geometricError"] = std::max(2.0 * double(root.error), double(glm::length(all.hi - all.lo)) / 16.0);
    top["refine"] = "ADD";
    glm::dmat4 transform = glm::translate(glm::dmat4(1.0), origin);
    if (frame.geocentric) transform = frame.localToEcef * transform;
    top["transform"] = matrixJson(transform);
    if (!rootGround.empty()) {
        city::CityMesh part = source.mesh({}, false);
        tileset_export::appendGround(groundMesh, rootGround, part);
        w.writePart("content/ground.glb", part, {}, GltfExportOptions{true, {}});
        ++w.summary.grounds;
        top["content"] = {{"uri", "content/ground.glb"}};
    }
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
