// The tile tree as a city::MeshTile table (see tileset_table.hpp).
#include "models/tileset_table.hpp"

namespace vedute::models::tiles {

std::vector<TileNode> flattenTiles(const Tile& root) {
    std::vector<TileNode> nodes{{&root, city::kNoTile, 0}};
    for (size_t k = 0; k < nodes.size(); ++k)
        for (const Tile& c : nodes[k].tile->children) nodes.push_back({&c, uint32_t(k), nodes[k].depth + 1});
    return nodes;
}

std::vector<city::MeshTile> tileTable(const std::vector<TileNode>& nodes, const glm::dmat4& toModel) {
    std::vector<city::MeshTile> table;
    for (const TileNode& n : nodes) {
        if (!n.keep) continue;
        city::MeshTile t;
        t.parent = n.parent == city::kNoTile ? city::kNoTile : nodes[n.parent].index;
        t.depth = n.depth;
        t.add = n.tile->add;
        t.geometricError = float(n.tile->geometricError);
        const Sphere s = boundingSphere(n.tile->volume, n.tile->transform);
        t.centre = glm::vec3(toModel * glm::dvec4(s.centre, 1.0));
        t.radius = float(s.radius);  // < 0: no volume (always refined)
        if (t.parent != city::kNoTile) {
            city::MeshTile& p = table[t.parent];
            if (p.childCount++ == 0) p.firstChild = n.index;
        }
        table.push_back(t);
    }
    return table;
}

}  // namespace vedute::models::tiles
