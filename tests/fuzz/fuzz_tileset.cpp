// 3D Tiles tileset.json (the tree, transforms, refinement, implicit tiling
// parameters): the input is the tileset; the files it names mostly do not
// exist, which must stay warnings and one-line errors.
#include "fuzz_common.hpp"

#include "models/tileset_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return vedute::fuzz::loadBytes(data, size, ".json", vedute::models::loadTileset);
}
