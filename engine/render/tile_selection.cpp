// Tile records and the CPU reference of cull_tiles.comp (tile_selection.hpp).
#include "render/tile_selection.hpp"

#include "city/mesh.hpp"

#include <glm/geometric.hpp>

#include <cmath>
#include <limits>

namespace vedute::render {

std::vector<gpu::GpuTile> tileRecords(const city::CityMesh& mesh) {
    std::vector<gpu::GpuTile> out;
    out.reserve(mesh.tiles.size());
    for (const city::MeshTile& t : mesh.tiles) {
        gpu::GpuTile g{};
        g.sphere = glm::vec4(t.centre, t.radius);
        g.geometricError = t.geometricError;
        g.parent = t.parent;
        g.firstChild = t.firstChild;
        g.childCount = t.childCount;
        g.flags = (t.add ? TILE_FLAG_ADD : 0u) | (t.objectCount > 0 ? TILE_FLAG_CONTENT : 0u) |
                  (t.resident ? TILE_FLAG_RESIDENT : 0u);
        g.depth = t.depth;
        g.firstObject = t.firstObject;
        g.objectCount = t.objectCount;
        out.push_back(g);
    }
    return out;
}

float tileScreenSpaceError(const gpu::GpuTile& t, const gpu::CullUniforms& u) {
    if (t.sphere.w < 0.0f) return std::numeric_limits<float>::infinity();
    if (u.flags & CULL_FLAG_ORTHO) return t.geometricError * u.pixelsPerMetre;
    const float d = glm::length(glm::vec3(t.sphere) - u.eye) - t.sphere.w;
    if (d <= 0.0f) return std::numeric_limits<float>::infinity();
    return t.geometricError * u.pixelsPerMetre / d;
}

namespace {

bool hasContent(const gpu::GpuTile& t) { return (t.flags & TILE_FLAG_CONTENT) != 0u; }
bool resident(const gpu::GpuTile& t) { return (t.flags & TILE_FLAG_RESIDENT) != 0u; }

bool childrenResident(std::span<const gpu::GpuTile> tiles, const gpu::GpuTile& t) {
    for (uint32_t c = t.firstChild; c < t.firstChild + t.childCount; ++c)
        if (!resident(tiles[c])) return false;  // a tile without content: resident once all its children are
    return true;
}

bool nearThreshold(const gpu::GpuTile& t, const gpu::CullUniforms& u) {
    if (!hasContent(t) || t.childCount == 0) return false;  // its error decides nothing
    const float sse = tileScreenSpaceError(t, u);
    return std::isfinite(sse) && std::abs(sse - u.maxScreenSpaceError) <= 1e-4f * u.maxScreenSpaceError + 1e-6f;
}

}  // namespace

bool tileRefines(std::span<const gpu::GpuTile> tiles, uint32_t i, const gpu::CullUniforms& u) {
    const gpu::GpuTile& t = tiles[i];
    if (t.childCount == 0 || !childrenResident(tiles, t)) return false;
    return !hasContent(t) || tileScreenSpaceError(t, u) > u.maxScreenSpaceError;
}

TileSelection selectTiles(std::span<const gpu::GpuTile> tiles, const gpu::CullUniforms& u) {
    TileSelection s;
    s.selected.assign(tiles.size(), 0);
    s.borderline.assign(tiles.size(), 0);
    // Breadth first: a parent's verdicts are known before its children's.
    std::vector<uint8_t> reached(tiles.size(), 0), near(tiles.size(), 0);  // every ancestor refines
    for (uint32_t i = 0; i < tiles.size(); ++i) {
        const gpu::GpuTile& t = tiles[i];
        const uint32_t p = t.parent;
        const bool root = p == GPU_NO_TILE;
        reached[i] = root || (reached[p] && tileRefines(tiles, p, u));
        near[i] = nearThreshold(t, u) || (!root && near[p]);
        const bool refines = tileRefines(tiles, i, u);
        s.selected[i] = reached[i] && hasContent(t) && resident(t) && ((t.flags & TILE_FLAG_ADD) || !refines);
        s.borderline[i] = near[i];
        s.count += s.selected[i];
    }
    return s;
}

}  // namespace vedute::render
