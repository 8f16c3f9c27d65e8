// OpenStreetMap XML building extracts.
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return vedute::fuzz::loadBytes(data, size, ".osm", vedute::models::loadOsm);
}
