// 3D Tiles tileset.json (the tree, transforms, refinement, implicit tiling
// parameters, bounding volumes and geometric errors): the input is the
// tileset; the files it names mostly do not exist, which must stay warnings
// and one-line errors. Loaded at its finest level and by level (tileLod).
#include "fuzz_common.hpp"

#include "models/tileset_loader.hpp"

namespace {
vedute::models::LoadedModel loadByLevel(const std::string& path, const vedute::models::LoadOptions& opts) {
    vedute::models::LoadOptions o = opts;
    o.tileLod = true;
    return vedute::models::loadTileset(path, o);
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    vedute::fuzz::loadBytes(data, size, ".json", vedute::models::loadTileset);
    return vedute::fuzz::loadBytes(data, size, ".json", loadByLevel);
}
