// A tileset opened for streaming (see tileset_stream.hpp): the tile table of
// the whole tree in one frame chosen from the root's bounding volume (not
// from the vertices, as the whole load does: no content is there yet), and
// each tile's contents loaded on their own into that frame with the whole
// load's per-content merge (tiles::appendTileContent).
#include "models/tileset_stream.hpp"

#include "core/error.hpp"
#include "models/geo_frame.hpp"
#include "models/gltf_common.hpp"
#include "models/tileset_content.hpp"
#include "models/tileset_table.hpp"
#include "models/tileset_tree.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

#include <array>
#include <limits>
#include <new>
#include <type_traits>

namespace vedute::models {

namespace {

using tiles::BoundingVolume;

// Bounds of points, in double.
struct DBox {
    glm::dvec3 lo{std::numeric_limits<double>::max()}, hi{-std::numeric_limits<double>::max()};
    void add(const glm::dvec3& p) { lo = glm::min(lo, p), hi = glm::max(hi, p); }
};

// A region's middle (longitude, latitude and height) in ECEF.
glm::dvec3 regionCentre(const std::array<double, 12>& r) {
    return geodeticToEcef(glm::degrees(0.5 * (r[1] + r[3])), glm::degrees(0.5 * (r[0] + r[2])), 0.5 * (r[4] + r[5]));
}

// The centre of a volume in the tileset's coordinates (a box or sphere
// through its tile's transform; a region, which no transform moves, in ECEF).
glm::dvec3 volumeCentre(const BoundingVolume& b, const glm::dmat4& tileTransform) {
    if (b.kind == BoundingVolume::Kind::Region) return regionCentre(b.v);
    if (b.kind == BoundingVolume::Kind::Box)
        return glm::dvec3(tileTransform * glm::dvec4(b.v[0], b.v[1], b.v[2], 1.0));
    return tiles::boundingSphere(b, tileTransform).centre;
}

// The volume's bounding box in the frame `toFrame` takes the tileset's
// coordinates to (a rigid motion): a box's corners; a sphere's centre plus
// and minus its radius; a region's grid of points (its corners, the lowest
// points in a frame upright at its middle, among them).
DBox volumeBox(const BoundingVolume& b, const glm::dmat4& tileTransform, const glm::dmat4& toFrame) {
    DBox box;
    auto at = [](const glm::dmat4& m, const glm::dvec3& p) { return glm::dvec3(m * glm::dvec4(p, 1.0)); };
    if (b.kind == BoundingVolume::Kind::Box) {
        for (const glm::dvec3& p : tiles::boxCorners(b, toFrame * tileTransform)) box.add(p);
    } else if (b.kind == BoundingVolume::Kind::Sphere) {
        const tiles::Sphere s = tiles::boundingSphere(b, tileTransform);
        box.add(at(toFrame, s.centre) - s.radius);
        box.add(at(toFrame, s.centre) + s.radius);
    } else if (b.kind == BoundingVolume::Kind::Region) {
        for (const glm::dvec3& p : tiles::regionPoints(b.v)) box.add(at(toFrame, p));
    }
    return box;
}

// The model frame of the streamed tiles, as mergeTileContents chooses it
// from the vertices but from the root volume: earth-centred, east-north-up
// at the volume's centre moved down to its lowest point; else the
// tileset's own axes around its centre, its bottom at z = 0.
glm::dmat4 chooseFrame(const tiles::Tile& root, StreamedTileset& ts) {
    const glm::dvec3 centre = volumeCentre(root.volume, root.transform);
    glm::dmat4 toModel(1.0);
    if (looksGeocentric(centre)) {
        const GeoFrame enu = enuFrameAt(centre);
        const double bottom = volumeBox(root.volume, root.transform, enu.ecefToLocal).lo.z;
        // Down the ellipsoid normal: the same east, north and up there.
        ts.geoFrame = enuFrameAt(glm::dvec3(enu.localToEcef * glm::dvec4(0.0, 0.0, bottom, 1.0)));
        toModel = ts.geoFrame.ecefToLocal;
    } else {
        const double bottom = volumeBox(root.volume, root.transform, glm::dmat4(1.0)).lo.z;
        ts.origin = glm::dvec3(centre.x, centre.y, bottom);
        toModel = glm::translate(glm::dmat4(1.0), -ts.origin);
    }
    const DBox inModel = volumeBox(root.volume, root.transform, toModel);
    ts.boundsMin = glm::vec3(inModel.lo);
    ts.boundsMax = glm::vec3(inModel.hi);
    return toModel;
}

// Every tile of the tree, numbered breadth first, none of their content loaded.
void fillTable(const tiles::Tile& root, const glm::dmat4& toModel, StreamedTileset& ts) {
    std::vector<tiles::TileNode> nodes = tiles::flattenTiles(root);
    for (uint32_t k = 0; k < nodes.size(); ++k) nodes[k].keep = true, nodes[k].index = k;
    ts.tiles = tiles::tileTable(nodes, toModel);
    ts.tiles.shrink_to_fit();  // kept as long as the tileset is open
    ts.contents.reserve(nodes.size());
    ts.names.reserve(nodes.size());
    ts.tileToModel.reserve(nodes.size());
    for (uint32_t k = 0; k < nodes.size(); ++k) {
        const tiles::Tile& t = *nodes[k].tile;
        ts.tiles[k].resident = t.contents.empty();  // nothing to wait for
        ts.contents.push_back(t.contents);
        ts.names.push_back(t.name);
        ts.tileToModel.push_back(toModel * t.transform);
    }
}

// f() with the library's own exceptions (filesystem, JSON, memory) as one
// line naming `path`; a cancellation (not a std::exception) passes through.
template <class F>
auto guarded(const std::string& path, const std::string& doing, F&& f) {
    try {
        return f();
    } catch (const Error&) {
        throw;
    } catch (const std::bad_alloc&) {
        throw Error(path + ": out of memory while " + doing);
    } catch (const std::exception& e) {
        throw Error(path + ": cannot " + doing + ": " + e.what());
    }
}

// A tile's content files into `out`; the errors of those that failed, each
// "<tile name>: <file>: <why>".
std::vector<std::string> appendTileFiles(const StreamedTileset& ts, uint32_t tile, const LoadOptions& opts,
                                         LoadedModel& out, size_t& loaded) {
    std::vector<std::string> errors;
    uint64_t triangles = 0;  // the 32-bit indices of one tile's merge
    for (const std::string& file : ts.contents[tile]) {
        try {
            const tiles::TileContent c{tiles::loadTileContent(file, opts), ts.tileToModel[tile], file, tile};
            if (triangles + c.model.mesh.indices.size() / 3 > gltf::kMaxTriangles) {
                errors.push_back(ts.names[tile] + ": " + file + ": and the contents after it left out: the tile has more than " +
                                 std::to_string(gltf::kMaxTriangles) + " triangles");
                break;
            }
            triangles += c.model.mesh.indices.size() / 3;
            tiles::appendTileContent(c, glm::dmat4(1.0), out);  // tileToModel is the whole way
            ++loaded;
        } catch (const Error& e) {
            errors.push_back(ts.names[tile] + ": " + e.what());
        }
    }
    return errors;
}

// What the allocator adds to each block (glibc: a size word, 16-byte granules).
inline constexpr uint64_t kBlockOverhead = 16;

uint64_t heapBytes(const std::string& s) {
    // Short strings live inside the object; longer ones own a block (and its terminator).
    return s.capacity() > std::string().capacity() ? s.capacity() + 1 + kBlockOverhead : 0;
}

template <class T>
uint64_t heapBytes(const std::vector<T>& v) {
    uint64_t n = v.capacity() ? v.capacity() * sizeof(T) + kBlockOverhead : 0;
    if constexpr (!std::is_trivially_copyable_v<T>)
        for (const T& e : v) n += heapBytes(e);
    return n;
}

}  // namespace

uint64_t StreamedTileset::hostBytes() const {
    return sizeof(*this) + heapBytes(path) + heapBytes(tiles) + heapBytes(contents) + heapBytes(names) +
           heapBytes(tileToModel) + heapBytes(warnings);
}

StreamedTileset openStreamedTileset(const std::string& path, const LoadOptions& opts) {
    return guarded(path, "open the tileset", [&] {
        StreamedTileset ts;
        ts.path = path;
        const tiles::Tile root = tiles::readTileset(path, ts.warnings);
        if (root.volume.kind == BoundingVolume::Kind::None)
            throw Error(path + ": the root tile has no bounding volume (box, region or sphere): "
                               "no frame to stream its tiles into");
        const glm::dmat4 toModel = chooseFrame(root, ts);
        fillTable(root, toModel, ts);
        reportProgress(opts, 1.0f);
        return ts;
    });
}

LoadedModel loadStreamedTile(const StreamedTileset& ts, uint32_t tile, const LoadOptions& opts) {
    if (tile >= ts.tiles.size() || tile >= ts.contents.size() || tile >= ts.names.size() ||
        tile >= ts.tileToModel.size())
        throw Error(ts.path + ": tile " + std::to_string(tile) + " out of range (the tileset has " +
                    std::to_string(ts.tiles.size()) + " tiles)");
    return guarded(ts.path, "load " + ts.names.at(tile), [&] {
        LoadedModel out;
        out.format = "3D Tiles";
        out.origin = ts.origin;
        out.geoFrame = ts.geoFrame;
        size_t loaded = 0;
        std::vector<std::string> errors = appendTileFiles(ts, tile, opts, out, loaded);
        if (loaded == 0 && !errors.empty()) {
            const size_t more = errors.size() - 1;
            throw Error(errors.front() + (more ? " (and " + std::to_string(more) + " more content files)" : ""));
        }
        errors.insert(errors.end(), out.warnings.begin(), out.warnings.end());
        out.warnings = std::move(errors);
        tiles::boundVertices(out.mesh);
        out.mesh.groundFirstIndex = uint32_t(out.mesh.indices.size());
        out.mesh.groundIndexCount = 0;
        out.attributes.shrink();
        storeyHeightsFromAttributes(out);
        return out;
    });
}

}  // namespace vedute::models
