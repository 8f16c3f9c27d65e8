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

FaceScan scanFaces(const city::CityMesh& mesh, const city::BuildingRange& r) {
    FaceScan f;
    for (uint32_t k = r.firstIndex; k < r.firstIndex + r.indexCount; ++k) {
        const city::MeshVertex& v = mesh.vertices[mesh.indices[k]];
        f.lo = glm::min(f.lo, v.pos);
        f.hi = glm::max(f.hi, v.pos);
        f.landmark |= v.landmark;
        f.ownWindows |= v.surface == city::SurfaceClass::Window;
        if (v.surface == city::SurfaceClass::Roof) f.lowestRoof = std::min(f.lowestRoof, v.pos.z);
    }
    return f;
}

}  // namespace

std::vector<gpu::GpuObject> objectRecords(const city::CityMesh& mesh, std::vector<gpu::GpuCluster>* clustersOut) {
    std::vector<gpu::GpuObject> out(mesh.buildings.size());
    for (size_t b = 0; b < mesh.buildings.size(); ++b) {
        const city::BuildingRange& r = mesh.buildings[b];
        const FaceScan faces = scanFaces(mesh, r);
        glm::vec3 lo = faces.lo, hi = faces.hi;
        for (uint32_t e = r.firstEdge; e < r.firstEdge + r.edgeCount; ++e) {  // strokes may lie outside the faces
            lo = glm::min(lo, glm::min(mesh.edges[e].p0, mesh.edges[e].p1));
            hi = glm::max(hi, glm::max(mesh.edges[e].p0, mesh.edges[e].p1));
        }
        if (lo.x > hi.x) lo = hi = glm::vec3(0.0f);
        gpu::GpuObject& o = out[b];
        glm::vec3 c = 0.5f * (lo + hi);
        o.sphere = glm::vec4(c, glm::length(hi - c));
        o.boxMin = lo;
        o.boxMax = hi;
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
        o.flags = flags;
        o.patchIndex = r.patch;
        o.patchCentre = patchCentre;
    }
    // Each object knows its cluster (the cull pass marks clusters with objects drawn early).
    std::vector<gpu::GpuCluster> clusters = clusterRecords(out);
    for (uint32_t c = 0; c < clusters.size(); ++c)
        for (uint32_t i = clusters[c].firstObject; i < clusters[c].firstObject + clusters[c].objectCount; ++i)
            out[i].cluster = c;
    if (clustersOut) *clustersOut = std::move(clusters);
    return out;
}

std::vector<gpu::GpuCluster> clusterRecords(const std::vector<gpu::GpuObject>& objects) {
    std::vector<gpu::GpuCluster> out;
    gpu::GpuCluster c{};
    auto close = [&] {
        glm::vec3 centre = 0.5f * (c.boxMin + c.boxMax);
        c.sphere = glm::vec4(centre, glm::length(c.boxMax - centre));
        out.push_back(c);
    };
    for (uint32_t i = 0; i < objects.size(); ++i) {
        const gpu::GpuObject& o = objects[i];
        // Prisms (one per patch, stored after all buildings) group by position in the list.
        const bool prism = (o.flags & OBJECT_FLAG_GENERALIZED) != 0u;
        const bool samePatch = i > 0 && (prism || objects[i - 1].patchIndex == o.patchIndex) &&
                               ((objects[i - 1].flags & OBJECT_FLAG_GENERALIZED) != 0u) == prism;
        if (i == 0 || c.objectCount == CULL_GROUP_SIZE || !samePatch) {
            if (i > 0) close();
            c = gpu::GpuCluster{};
            c.boxMin = glm::vec3(std::numeric_limits<float>::max());
            c.boxMax = glm::vec3(-std::numeric_limits<float>::max());
            c.firstObject = i;
        }
        // The box of the object's sphere too: landmarks are tested by their sphere.
        glm::vec3 sc(o.sphere), r(o.sphere.w);
        glm::vec3 lo = glm::min(o.boxMin, sc - r), hi = glm::max(o.boxMax, sc + r);
        c.boxMin = glm::min(c.boxMin, lo);
        c.maxObjectRadius = std::max(c.maxObjectRadius, o.sphere.w);
        c.boxMax = glm::max(c.boxMax, hi);
        if (o.flags & OBJECT_FLAG_LANDMARK) c.hasLandmark = 1u;
        // Generalizable as a whole only if every object is a building of one patch.
        const bool building = (o.flags & OBJECT_FLAG_IN_PATCH) != 0u && !prism;
        if (c.objectCount == 0) c.patchCentre = o.patchCentre;
        c.wholePatch = ((c.objectCount == 0 || c.wholePatch) && building) ? 1u : 0u;
        ++c.objectCount;
    }
    if (!objects.empty()) close();
    return out;
}

ObjectBuffer::ObjectBuffer(vk::Context& ctx, const city::CityMesh& mesh) {
    std::vector<gpu::GpuCluster> clusters;
    const std::vector<gpu::GpuObject> records = objectRecords(mesh, &clusters);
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

}  // namespace vedute::render
