#include "render/tile_content.hpp"

#include "city/mesh.hpp"
#include "core/error.hpp"
#include "render/edge_buffer.hpp"
#include "render/geometry_lod.hpp"
#include "render/object_buffer.hpp"
#include "render/object_clusters.hpp"

#include <string>

namespace vedute::render {

uint64_t PreparedTile::gpuBytes() const {
    return vertices.size() * (sizeof(FaceVertex) + sizeof(WallVertex)) + indices.size() * sizeof(uint32_t) +
           edges.size() * sizeof(gpu::GpuEdge) + records.size() * sizeof(gpu::GpuObject) +
           clusters.size() * sizeof(gpu::GpuCluster);
}

uint64_t PreparedTile::hostBytes() const {
    return gpuBytes() + hintColors.size() * sizeof(glm::vec3) + sizeof(PreparedTile);
}

uint32_t streamedSeedObject(uint32_t tile, uint32_t objectInTile) {
    return tile * 2654435761u + objectInTile;  // Knuth's multiplicative hash: tiles far apart in seed space
}

namespace {

std::vector<gpu::GpuEdge> tileEdges(const city::CityMesh& mesh, const ObjectCut& cut, uint32_t tile) {
    const std::vector<uint32_t> local = edgeRunIndices(mesh);
    std::vector<gpu::GpuEdge> out(mesh.edges.size());
    for (uint32_t k = 0; k < out.size(); ++k) {
        const uint32_t i = cut.edge(k);
        out[k] = packEdge(mesh, i, local[i]);
        const uint32_t b = mesh.edges[i].building;
        if (b != city::kNoBuilding) out[k].seed = edgeSeed(streamedSeedObject(tile, b), local[i]);
    }
    return out;
}

}  // namespace

PreparedTile prepareTile(const city::CityMesh& mesh, uint32_t tile) {
    if (mesh.hintColors.size() > city::kMaxHintColors)
        throw Error("tile " + std::to_string(tile) + ": more than " + std::to_string(city::kMaxHintColors) +
                    " colour hints");
    if (mesh.indices.size() % 3 != 0) throw Error("tile " + std::to_string(tile) + ": index count is not a multiple of 3");
    PreparedTile p;
    p.tile = tile;
    const ObjectCut cut = cutObjects(mesh);
    p.vertices.reserve(mesh.vertices.size());
    for (const city::MeshVertex& v : mesh.vertices) p.vertices.push_back(faceVertex(v));
    p.walls = wallCoordinates(mesh);
    p.indices = cut.indices.empty() ? mesh.indices : cut.indices;
    p.edges = tileEdges(mesh, cut, tile);
    const CoarseGeometry none;  // streamed scenes keep no coarse forms: every range draws whole
    p.records = objectRecords(mesh, cut, &p.clusters, PartBounds::Own, &none);
    for (gpu::GpuObject& o : p.records) o.tile = tile;
    p.objects = uint32_t(mesh.buildings.size());
    p.hintColors = mesh.hintColors;
    return p;
}

}  // namespace vedute::render
