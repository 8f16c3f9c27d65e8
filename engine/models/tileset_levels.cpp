// Every level of a tileset, tagged by tile (see tileset_levels.hpp).
#include "models/tileset_levels.hpp"

#include "core/error.hpp"
#include "models/gltf_common.hpp"
#include "models/tileset_content.hpp"
#include "models/tileset_table.hpp"

namespace vedute::models::tiles {

namespace {

// Each node's contents, in node order; the triangle cap as the finest-level load has it.
std::vector<TileContent> loadContents(std::vector<TileNode>& nodes, const LoadOptions& opts,
                                      std::vector<std::string>& warnings, size_t& total) {
    std::vector<TileContent> loaded;
    total = 0;
    for (const TileNode& n : nodes) total += n.tile->contents.size();
    size_t tried = 0;
    uint64_t triangles = 0;
    bool overBudget = false;
    for (uint32_t k = 0; k < nodes.size() && !overBudget; ++k) {
        const Tile& t = *nodes[k].tile;
        for (const std::string& file : t.contents) {
            reportProgress(opts, 0.9f * float(++tried) / float(std::max<size_t>(total, 1)));
            try {
                LoadedModel m = loadTileContent(file, opts);
                if (triangles + m.mesh.indices.size() / 3 > gltf::kMaxTriangles) {
                    overBudget = true;
                    warnings.push_back(t.name + ": " + file + ": and the contents after it (finer levels) left out: " +
                                       "the tileset has more than " + std::to_string(gltf::kMaxTriangles) + " triangles");
                    break;
                }
                triangles += m.mesh.indices.size() / 3;
                loaded.push_back(TileContent{std::move(m), t.transform, file, k});
                nodes[k].loaded = true;
            } catch (const Error& e) {
                warnings.push_back(t.name + ": " + e.what());
            }
        }
    }
    return loaded;
}

// Keeps the nodes with loaded content in or below them, numbered breadth
// first, and renumbers the contents' tiles to match.
void keepLoaded(std::vector<TileNode>& nodes, std::vector<TileContent>& contents) {
    for (size_t k = nodes.size(); k-- > 0;)
        if ((nodes[k].loaded || nodes[k].keep) && nodes[k].parent != city::kNoTile) nodes[nodes[k].parent].keep = true;
    uint32_t next = 0;
    for (TileNode& n : nodes) {
        n.keep = n.keep || n.loaded;
        if (n.keep) n.index = next++;
    }
    for (TileContent& c : contents) c.tile = nodes[c.tile].index;
}

// Each tile's objects (consecutive: contents are merged in tile order).
void countObjects(LoadedModel& m) {
    for (uint32_t b = 0; b < m.mesh.buildings.size(); ++b) {
        const uint32_t t = m.mesh.buildings[b].tile;
        if (t >= m.mesh.tiles.size()) continue;
        city::MeshTile& tile = m.mesh.tiles[t];
        if (tile.objectCount++ == 0) tile.firstObject = b;
    }
}

}  // namespace

LoadedModel loadTileLevels(const Tile& root, const std::string& path, const LoadOptions& opts,
                           std::vector<std::string>& warnings) {
    std::vector<TileNode> nodes = flattenTiles(root);
    size_t total = 0;
    std::vector<TileContent> contents = loadContents(nodes, opts, warnings, total);
    if (contents.empty()) {
        const std::string first = warnings.empty() ? std::string() : " (first: " + warnings.front() + ")";
        if (total == 0) throw Error(path + ": no tile has content, nothing to draw" + first);
        throw Error(path + ": none of the " + std::to_string(total) + " content files could be loaded" + first);
    }
    keepLoaded(nodes, contents);
    glm::dmat4 toModel(1.0);
    LoadedModel model = mergeTileContents(contents, &toModel);
    model.mesh.tiles = tileTable(nodes, toModel);
    countObjects(model);
    return model;
}

}  // namespace vedute::models::tiles
