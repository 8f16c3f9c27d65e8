// How a footprint carries its roof: shared by roofRise (city.cpp) and the
// mesher so that the rise and the meshed roof always agree.
#pragma once

#include "city/city.hpp"

namespace vedute::city {

// A rectangle footprint seen from its roof: corners q0..q3 are
// footprint[(first + i) % 4], counter-clockwise; the edge q0 -> q1 runs along
// the ridge with `length`, the edge q1 -> q2 across it with `span`.
struct RoofFrame {
    int first = 0;
    float length = 0.0f;
    float span = 0.0f;
};

// The roof the mesher builds. Sloped roofs need a 4-corner footprint and a
// pitch of at least half a degree (anything else is built flat); a hip roof on
// a square is a pyramid.
RoofStyle effectiveRoof(const Building& b);

// The frame for effectiveRoof(b): a gable ridge follows Building::axis, a hip
// ridge the longer side, and a pyramid's span is the shorter side.
RoofFrame roofFrame(const Building& b);

// Pitch the mesher uses, in degrees (clamped to keep roofs finite).
float effectivePitchDeg(const Building& b);

}  // namespace vedute::city
