// Where each wall vertex lies along its wall, for the procedural windows
// (tone.frag): window columns are spaced to fill each wall exactly, so the
// face shader needs the wall's width and the fragment's place across it,
// which no single vertex knows. Computed once at upload: a wall is a set of
// wall-class triangles joined by shared vertices (a face polygon: the
// mesher and the loaders give every face its own vertices).
#pragma once

#include <cstdint>
#include <vector>

namespace vedute::city { struct CityMesh; }

namespace vedute::render {

// One per vertex, 4 bytes (a second vertex stream of the tone pass).
struct WallVertex {
    uint16_t along;  // unorm16: the vertex's place from the wall's start, as a fraction of its width
    uint16_t width;  // float16: the wall's width (m); 0 for vertices of no vertical wall
};
static_assert(sizeof(WallVertex) == 4);

// Places along each wall's horizontal direction (its outward normal turned
// a quarter counter-clockwise seen from above: left to right seen from
// outside); faces of other classes and walls that are not near vertical get width 0.
std::vector<WallVertex> wallCoordinates(const city::CityMesh& mesh);

// The decoded values (for tests): fraction in [0, 1] and width in metres.
float wallAlong(const WallVertex& v);
float wallWidth(const WallVertex& v);

}  // namespace vedute::render
