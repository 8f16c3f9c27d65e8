// Per-object records on the GPU (bounds, index and edge ranges, landmark
// flag), uploaded once; the cull pass reads them every frame.
#pragma once

#include "vk/buffer.hpp"

#include "shared_types.h"

#include <vector>

namespace vedute::city { struct CityMesh; }
namespace vedute::vk { class Context; }

namespace vedute::render {

// clusters: when given, also receives the objects' clusters (clusterRecords
// of the result), which set each object's info.z.
std::vector<gpu::GpuObject> objectRecords(const city::CityMesh& mesh,
                                          std::vector<gpu::GpuCluster>* clusters = nullptr);
// Runs of consecutive objects, cut where the patch changes and at
// CULL_GROUP_SIZE objects: the synthetic city's patches (buildings are
// stored patch by patch), and blocks of neighbouring objects elsewhere.
std::vector<gpu::GpuCluster> clusterRecords(const std::vector<gpu::GpuObject>& objects);

// The object records and their clusters.
class ObjectBuffer {
public:
    ObjectBuffer(vk::Context& ctx, const city::CityMesh& mesh);
    VkBuffer get() const { return buffer_.get(); }
    // The records' device address (the tone and edge passes read floor
    // heights and height-scaling bounds through it).
    VkDeviceAddress address() const { return buffer_.address(); }
    uint32_t count() const { return count_; }
    VkBuffer clusters() const { return clusters_.get(); }
    uint32_t clusterCount() const { return clusterCount_; }
    VkDeviceSize bytes() const { return buffer_.size() + clusters_.size(); }

private:
    vk::Buffer buffer_, clusters_;
    uint32_t count_ = 0, clusterCount_ = 0;
};

}  // namespace vedute::render
