// A small generated city, meshed and uploaded to the test device: for the
// tests that want a few streets of real buildings (picking, the UI, style
// round trips), made once per test file through a function-local static.
#pragma once

#include "test_support.hpp"

#include "city/generator.hpp"
#include "city/mesh.hpp"
#include "render/scene_buffers.hpp"

#include <cstdint>

namespace vedute::test {

inline city::City generatedCity(uint32_t buildings, uint32_t seed) {
    city::GeneratorConfig cfg;
    cfg.buildings = buildings;
    cfg.seed = seed;
    return city::generateCity(cfg);
}

struct SmallCity {
    SmallCity(uint32_t buildings, uint32_t seed)
        : city(generatedCity(buildings, seed)), mesh(city::meshCity(city)), buffers(gpu(), mesh) {}
    city::City city;
    city::CityMesh mesh;
    render::SceneBuffers buffers;
};

}  // namespace vedute::test
