// A generated city's buildings as one object without patches or landmarks,
// as a glTF file with a single mesh and no feature IDs loads (the ground
// stays separate: it only keeps the frame readable). The scene build cuts
// it into parts (clusters).
#pragma once

#include "small_city.hpp"

#include "city/mesh.hpp"

namespace vedute::test {

inline city::CityMesh oneMeshOf(const city::CityMesh& m) {
    city::CityMesh out;
    out.vertices = m.vertices;
    for (city::MeshVertex& v : out.vertices) v.landmark = false;
    out.indices.assign(m.indices.begin() + m.groundFirstIndex,
                       m.indices.begin() + m.groundFirstIndex + m.groundIndexCount);
    out.groundFirstIndex = 0;
    out.groundIndexCount = m.groundIndexCount;
    city::BuildingRange one;
    one.firstIndex = uint32_t(out.indices.size());
    for (const city::BuildingRange& r : m.buildings) {
        if (r.trees || r.generalized) continue;
        for (uint32_t k = r.firstIndex; k < r.firstIndex + r.indexCount; ++k) {
            out.indices.push_back(m.indices[k]);
            out.vertices[m.indices[k]].building = 0;
        }
        for (uint32_t e = r.firstEdge; e < r.firstEdge + r.edgeCount; ++e) {
            out.edges.push_back(m.edges[e]);
            out.edges.back().building = 0;
        }
    }
    one.indexCount = uint32_t(out.indices.size()) - one.firstIndex;
    one.edgeCount = uint32_t(out.edges.size());
    out.buildings.push_back(one);
    out.boundsMin = m.boundsMin;
    out.boundsMax = m.boundsMax;
    return out;
}

}  // namespace vedute::test
