// 3D Tiles 1.0 i3dm: header, feature table instances, batch table, the embedded GLB.
#include "fuzz_common.hpp"

#include "models/i3dm.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return vedute::fuzz::loadBytes(data, size, ".i3dm", vedute::models::loadI3dm);
}
