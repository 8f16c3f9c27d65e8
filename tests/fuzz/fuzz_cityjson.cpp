// CityJSON documents and CityJSONSeq streams (the loader reads both from any
// extension: a sequence of JSON values).
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return vedute::fuzz::loadBytes(data, size, ".json", vedute::models::loadCityJson);
}
