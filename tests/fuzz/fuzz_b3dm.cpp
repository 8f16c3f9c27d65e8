// 3D Tiles 1.0 b3dm: header, feature and batch tables, the embedded GLB.
#include "fuzz_common.hpp"

#include "models/b3dm.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return vedute::fuzz::loadBytes(data, size, ".b3dm", vedute::models::loadB3dm);
}
