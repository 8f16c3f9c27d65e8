// Per-object records on the GPU (bounds, index and edge ranges, landmark
// flag), uploaded once; the cull pass reads them every frame.
#pragma once

#include "render/geometry_lod.hpp"
#include "render/object_clusters.hpp"
#include "vk/buffer.hpp"

#include "shared_types.h"

#include <vector>

namespace vedute::city { struct CityMesh; }
namespace vedute::vk { class Context; }

namespace vedute::render {

// Whether a part is culled by its own bounds (clusters as the unit of
// culling) or by its object's (every part of an object drawn or none: the
// same frame as culling per object, for comparison).
enum class PartBounds { Own, Object };

// One record per object of the mesh (GpuObject::identity its index), then
// one per part of the objects `cut` split. clusters: when given, also
// receives the records' clusters (clusterRecords of the result), which set
// each record's `cluster`. coarse: the records' coarse ranges
// (coarseGeometry(mesh, cut), computed here when not given).
std::vector<gpu::GpuObject> objectRecords(const city::CityMesh& mesh, const ObjectCut& cut,
                                          std::vector<gpu::GpuCluster>* clusters = nullptr,
                                          PartBounds partBounds = PartBounds::Own,
                                          const CoarseGeometry* coarse = nullptr);
// The same with the scene's cut (cutObjects(mesh)).
std::vector<gpu::GpuObject> objectRecords(const city::CityMesh& mesh,
                                          std::vector<gpu::GpuCluster>* clusters = nullptr);
// Runs of consecutive objects, cut where the patch changes and at
// CULL_GROUP_SIZE objects: the synthetic city's patches (buildings are
// stored patch by patch), and blocks of neighbouring objects elsewhere.
std::vector<gpu::GpuCluster> clusterRecords(const std::vector<gpu::GpuObject>& objects);

// The object records and their clusters.
class ObjectBuffer {
public:
    ObjectBuffer(vk::Context& ctx, const city::CityMesh& mesh, const ObjectCut& cut, PartBounds bounds,
                 const CoarseGeometry* coarse = nullptr);
    // Pools of `records` object and `clusters` cluster records, every
    // record `vacant` and every cluster empty (a streamed scene's;
    // SceneBuffers::placeTile fills ranges of them).
    ObjectBuffer(vk::Context& ctx, uint32_t records, uint32_t clusters, const gpu::GpuObject& vacant);
    vk::Buffer& recordPool() { return buffer_; }
    vk::Buffer& clusterPool() { return clusters_; }
    VkBuffer get() const { return buffer_.get(); }
    // The records' device address (the tone and edge passes read floor
    // heights and height-scaling bounds through it).
    VkDeviceAddress address() const { return buffer_.address(); }
    uint32_t count() const { return count_; }  // records: objects, then parts
    uint32_t objectCount() const { return objects_; }
    uint32_t partCount() const { return parts_; }
    VkBuffer clusters() const { return clusters_.get(); }
    uint32_t clusterCount() const { return clusterCount_; }
    VkDeviceSize bytes() const { return buffer_.size() + clusters_.size(); }

private:
    vk::Buffer buffer_, clusters_;
    uint32_t count_ = 0, clusterCount_ = 0, objects_ = 0, parts_ = 0;
};

}  // namespace vedute::render
