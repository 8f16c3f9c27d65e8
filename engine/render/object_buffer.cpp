#include "render/object_buffer.hpp"

#include "city/mesh.hpp"
#include "vk/context.hpp"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <limits>

namespace vedute::render {

namespace {

// What an object's faces say: their box (empty: lo > hi), whether any is a
// landmark's or a window surface, and the lowest roof corner.
struct FaceScan {
    glm::vec3 lo{std::numeric_limits<float>::max()}, hi{-std::numeric_limits<float>::max()};
    bool landmark = false, ownWindows = false;
    float lowestRoof = std::numeric_limits<float>::max();
};

FaceScan scanFaces(const city::CityMesh& mesh, const ObjectCut& cut, uint32_t firstIndex, uint32_t indexCount) {
    FaceScan f;
    for (uint32_t k = firstIndex; k < firstIndex + indexCount; ++k) {
        const city::MeshVertex& v = mesh.vertices[cut.index(mesh.indices, k)];
        f.lo = glm::min(f.lo, v.pos);
        f.hi = glm::max(f.hi, v.pos);
        f.landmark |= v.landmark;
        f.ownWindows |= v.surface == city::SurfaceClass::Window;
        if (v.surface == city::SurfaceClass::Roof) f.lowestRoof = std::min(f.lowestRoof, v.pos.z);
    }
    return f;
}

// The box of a range of faces and edges (strokes may lie outside the faces).
void growByEdges(const city::CityMesh& mesh, const ObjectCut& cut, uint32_t firstEdge, uint32_t edgeCount,
                 glm::vec3& lo, glm::vec3& hi) {
    for (uint32_t k = firstEdge; k < firstEdge + edgeCount; ++k) {
        const city::MeshEdge& e = mesh.edges[cut.edge(k)];
        lo = glm::min(lo, glm::min(e.p0, e.p1));
        hi = glm::max(hi, glm::max(e.p0, e.p1));
    }
    if (lo.x > hi.x) lo = hi = glm::vec3(0.0f);
}

void setBounds(gpu::GpuObject& o, glm::vec3 lo, glm::vec3 hi) {
    const glm::vec3 c = 0.5f * (lo + hi);
    o.sphere = glm::vec4(c, glm::length(hi - c));
    o.boxMin = lo;
    o.boxMax = hi;
}

gpu::GpuObject objectRecord(const city::CityMesh& mesh, const ObjectCut& cut, uint32_t b) {
    const city::BuildingRange& r = mesh.buildings[b];
    const FaceScan faces = scanFaces(mesh, cut, r.firstIndex, r.indexCount);
    glm::vec3 lo = faces.lo, hi = faces.hi;
    growByEdges(mesh, cut, r.firstEdge, r.edgeCount, lo, hi);
    gpu::GpuObject o{};
    setBounds(o, lo, hi);
    o.firstIndex = r.firstIndex;
    o.indexCount = r.indexCount;
    o.firstEdge = r.firstEdge;
    o.edgeCount = r.edgeCount;
    // Height scaling and floors: bodies from the lowest face up to the
    // lowest roof corner (the eave), or to the top without roof faces.
    const bool hasFaces = faces.lo.x <= faces.hi.x;
    o.ground = hasFaces ? faces.lo.z : lo.z;
    o.eave = hasFaces ? std::min(faces.lowestRoof, faces.hi.z) : hi.z;
    o.floorHeight = r.floorHeight;
    uint32_t flags = faces.landmark ? OBJECT_FLAG_LANDMARK : 0u;
    if (faces.ownWindows) flags |= OBJECT_FLAG_OWN_WINDOWS;
    glm::vec3 patchCentre(0.0f);
    if (r.patch != city::kNoPatch && r.patch < mesh.patchCentres.size()) {
        flags |= OBJECT_FLAG_IN_PATCH;
        patchCentre = mesh.patchCentres[r.patch];
    }
    if (r.generalized) flags |= OBJECT_FLAG_GENERALIZED;
    if (r.trees) flags |= OBJECT_FLAG_TREES;
    if (cut.isSplit(b)) flags |= OBJECT_FLAG_SPLIT;
    o.flags = flags;
    o.patchIndex = r.patch;
    o.patchCentre = patchCentre;
    o.identity = b;
    o.tile = r.tile < mesh.tiles.size() ? r.tile : GPU_NO_TILE;
    return o;
}

// A part: its own bounds (or its object's, with PartBounds::Object) and
// ranges, the rest its object's.
gpu::GpuObject partRecord(const city::CityMesh& mesh, const ObjectCut& cut, const ObjectPart& p,
                          const gpu::GpuObject& object, PartBounds bounds) {
    gpu::GpuObject o = object;
    o.flags = (object.flags & ~OBJECT_FLAG_SPLIT) | OBJECT_FLAG_PART;
    o.firstIndex = p.firstIndex;
    o.indexCount = p.indexCount;
    o.firstEdge = p.firstEdge;
    o.edgeCount = p.edgeCount;
    if (bounds == PartBounds::Own) {
        const FaceScan faces = scanFaces(mesh, cut, p.firstIndex, p.indexCount);
        glm::vec3 lo = faces.lo, hi = faces.hi;
        growByEdges(mesh, cut, p.firstEdge, p.edgeCount, lo, hi);
        setBounds(o, lo, hi);
    }
    return o;
}

// Each record's coarse range, and its patch's radius about the patch
// centre: the farthest sphere of the patch's objects (generalization by
// projected size).
void setCoarseRanges(std::vector<gpu::GpuObject>& records, const CoarseGeometry& coarse) {
    std::vector<float> radius;
    for (const gpu::GpuObject& o : records) {
        if (!(o.flags & OBJECT_FLAG_IN_PATCH) || (o.flags & OBJECT_FLAG_PART)) continue;
        if (o.patchIndex >= radius.size()) radius.resize(size_t(o.patchIndex) + 1, 0.0f);
        const float r = glm::length(glm::vec3(o.sphere) - o.patchCentre) + o.sphere.w;
        radius[o.patchIndex] = std::max(radius[o.patchIndex], r);
    }
    for (size_t i = 0; i < records.size(); ++i) {
        gpu::GpuObject& o = records[i];
        const CoarseRange c = i < coarse.ranges.size() ? coarse.ranges[i] : CoarseRange{o.firstIndex, o.indexCount};
        o.coarseFirstIndex = c.firstIndex;
        o.coarseIndexCount = c.indexCount;
        if ((o.flags & OBJECT_FLAG_IN_PATCH) && o.patchIndex < radius.size()) o.patchRadius = radius[o.patchIndex];
    }
}

}  // namespace

std::vector<gpu::GpuObject> objectRecords(const city::CityMesh& mesh, const ObjectCut& cut,
                                          std::vector<gpu::GpuCluster>* clustersOut, PartBounds partBounds,
                                          const CoarseGeometry* coarse) {
    std::vector<gpu::GpuObject> out;
    out.reserve(mesh.buildings.size() + cut.parts.size());
    for (uint32_t b = 0; b < mesh.buildings.size(); ++b) out.push_back(objectRecord(mesh, cut, b));
    for (const ObjectPart& p : cut.parts) out.push_back(partRecord(mesh, cut, p, out[p.object], partBounds));
    setCoarseRanges(out, coarse ? *coarse : coarseGeometry(mesh, cut));
    // Each object knows its cluster (the cull pass marks clusters with objects drawn early).
    std::vector<gpu::GpuCluster> clusters = clusterRecords(out);
    for (uint32_t c = 0; c < clusters.size(); ++c)
        for (uint32_t i = clusters[c].firstObject; i < clusters[c].firstObject + clusters[c].objectCount; ++i)
            out[i].cluster = c;
    if (clustersOut) *clustersOut = std::move(clusters);
    return out;
}

std::vector<gpu::GpuObject> objectRecords(const city::CityMesh& mesh, std::vector<gpu::GpuCluster>* clusters) {
    return objectRecords(mesh, cutObjects(mesh), clusters);
}

std::vector<gpu::GpuCluster> clusterRecords(const std::vector<gpu::GpuObject>& objects) {
    std::vector<gpu::GpuCluster> out;
    gpu::GpuCluster c{};
    auto close = [&] {
        if (c.boxMin.x > c.boxMax.x) c.boxMin = c.boxMax = glm::vec3(0.0f);  // split objects only: nothing drawn
        glm::vec3 centre = 0.5f * (c.boxMin + c.boxMax);
        c.sphere = glm::vec4(centre, glm::length(c.boxMax - centre));
        out.push_back(c);
    };
    for (uint32_t i = 0; i < objects.size(); ++i) {
        const gpu::GpuObject& o = objects[i];
        // Prisms (one per patch, stored after all buildings) group by position in the list.
        const bool prism = (o.flags & OBJECT_FLAG_GENERALIZED) != 0u;
        // A tileset's tiles too (their objects come and go together).
        const bool samePatch = i > 0 && (prism || objects[i - 1].patchIndex == o.patchIndex) &&
                               ((objects[i - 1].flags & OBJECT_FLAG_GENERALIZED) != 0u) == prism &&
                               objects[i - 1].tile == o.tile;
        if (i == 0 || c.objectCount == CULL_GROUP_SIZE || !samePatch) {
            if (i > 0) close();
            c = gpu::GpuCluster{};
            c.boxMin = glm::vec3(std::numeric_limits<float>::max());
            c.boxMax = glm::vec3(-std::numeric_limits<float>::max());
            c.base = std::numeric_limits<float>::max();
            c.firstObject = i;
        }
        if (o.flags & OBJECT_FLAG_SPLIT) {  // never drawn: its parts' clusters hold its bounds
            ++c.splitObjects;
            ++c.objectCount;
            continue;
        }
        // The box of the object's sphere too: landmarks are tested by their sphere.
        glm::vec3 sc(o.sphere), r(o.sphere.w);
        glm::vec3 lo = glm::min(o.boxMin, sc - r), hi = glm::max(o.boxMax, sc + r);
        c.boxMin = glm::min(c.boxMin, lo);
        c.maxObjectRadius = std::max(c.maxObjectRadius, o.sphere.w);
        c.boxMax = glm::max(c.boxMax, hi);
        if (o.flags & OBJECT_FLAG_LANDMARK) c.hasLandmark = 1u;
        // Shadows count heights from the object's base, a part's too (cull_common.glsl).
        const gpu::GpuObject& whole = o.identity < objects.size() ? objects[o.identity] : o;
        c.base = std::min(c.base, std::min(whole.boxMin.z, o.boxMin.z));
        // Generalizable as a whole only if every object is a building of one patch.
        const bool building = (o.flags & OBJECT_FLAG_IN_PATCH) != 0u && !prism;
        if (c.objectCount == 0) c.patchCentre = o.patchCentre;
        c.wholePatch = ((c.objectCount == 0 || c.wholePatch) && building) ? 1u : 0u;
        ++c.objectCount;
    }
    if (!objects.empty()) close();
    return out;
}

ObjectBuffer::ObjectBuffer(vk::Context& ctx, const city::CityMesh& mesh, const ObjectCut& cut, PartBounds bounds,
                           const CoarseGeometry* coarse) {
    std::vector<gpu::GpuCluster> clusters;
    const std::vector<gpu::GpuObject> records = objectRecords(mesh, cut, &clusters, bounds, coarse);
    objects_ = uint32_t(mesh.buildings.size());
    parts_ = uint32_t(cut.parts.size());
    count_ = uint32_t(records.size());
    VkDeviceSize bytes = std::max<size_t>(records.size(), 1) * sizeof(gpu::GpuObject);
    buffer_ = vk::Buffer(ctx, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                                        VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT |
                                        VK_BUFFER_USAGE_TRANSFER_SRC_BIT,  // read back by CpuCuller
                         vk::MemoryUse::DeviceLocal, "object buffer");
    vk::uploadBuffer(ctx, buffer_, records.data(), records.size() * sizeof(gpu::GpuObject));
    clusterCount_ = uint32_t(clusters.size());
    clusters_ = vk::Buffer(ctx, std::max<size_t>(clusters.size(), 1) * sizeof(gpu::GpuCluster),
                           VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                           vk::MemoryUse::DeviceLocal, "cluster buffer");
    vk::uploadBuffer(ctx, clusters_, clusters.data(), clusters.size() * sizeof(gpu::GpuCluster));
}

ObjectBuffer::ObjectBuffer(vk::Context& ctx, uint32_t records, uint32_t clusters, const gpu::GpuObject& vacant)
    : count_(records), clusterCount_(clusters), objects_(records) {
    buffer_ = vk::Buffer(ctx, std::max<VkDeviceSize>(records, 1) * sizeof(gpu::GpuObject),
                         VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                             VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                         vk::MemoryUse::DeviceLocal, "object pool");
    vk::uploadGenerated(ctx, buffer_, records, sizeof(gpu::GpuObject), [&](size_t, size_t n, void* out) {
        std::fill_n(static_cast<gpu::GpuObject*>(out), n, vacant);
    });
    clusters_ = vk::Buffer(ctx, std::max<VkDeviceSize>(clusters, 1) * sizeof(gpu::GpuCluster),
                           VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                           vk::MemoryUse::DeviceLocal, "cluster pool");
    vk::uploadGenerated(ctx, clusters_, clusters, sizeof(gpu::GpuCluster), [&](size_t, size_t n, void* out) {
        std::fill_n(static_cast<gpu::GpuCluster*>(out), n, gpu::GpuCluster{});
    });
}

}  // namespace vedute::render
