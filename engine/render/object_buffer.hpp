// Per-object records on the GPU (bounds, index and edge ranges, landmark
// flag), uploaded once; the cull pass reads them every frame.
#pragma once

#include "vk/buffer.hpp"

#include "shared_types.h"

#include <vector>

namespace vedute::city { struct CityMesh; }
namespace vedute::vk { class Context; }

namespace vedute::render {

std::vector<gpu::GpuObject> objectRecords(const city::CityMesh& mesh);

class ObjectBuffer {
public:
    ObjectBuffer(vk::Context& ctx, const city::CityMesh& mesh);
    VkBuffer get() const { return buffer_.get(); }
    uint32_t count() const { return count_; }
    VkDeviceSize bytes() const { return buffer_.size(); }

private:
    vk::Buffer buffer_;
    uint32_t count_ = 0;
};

}  // namespace vedute::render
