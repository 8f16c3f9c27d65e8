// glTF 2.0: text that starts with '{' (after whitespace) is loaded as .gltf
// (JSON, data: URI buffers), everything else as .glb.
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    size_t i = 0;
    while (i < size && (data[i] == ' ' || data[i] == '\t' || data[i] == '\r' || data[i] == '\n')) ++i;
    const bool text = i < size && data[i] == '{';
    return vedute::fuzz::loadBytes(data, size, text ? ".gltf" : ".glb", vedute::models::loadGltf);
}
