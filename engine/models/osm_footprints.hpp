// Building footprints in metres: node ids resolved to lon/lat, projected
// around the centre of the used nodes' lon/lat box (east and north metres
// from the WGS84 ellipsoid's radii of curvature at the centre latitude;
// equirectangular, good to well under 0.1% over a city), and outlines that
// contain a building:part dropped (Simple 3D Buildings: the parts draw
// them). Internal to engine/models.
#pragma once

#include "models/osm_extract.hpp"

#include <glm/vec2.hpp>

#include <vector>

namespace vedute::models::osm {

// Rings of node ids to lon/lat (missing nodes skip the building); returns
// the centre of the box of what is used ((0, 0) when nothing is).
glm::dvec2 resolveFootprints(Extract& ex, Skipped& skipped);
// East/north metres around `centre`; rings lose their closing point.
void projectFootprints(std::vector<Candidate>& cands, glm::dvec2 centre);
// Outlines containing (the centroid of) a building:part are skipped.
void dropOutlinesWithParts(std::vector<Candidate>& cands, SkipList& replaced);

// Whether p lies inside the ring.
bool inside(glm::dvec2 p, const std::vector<glm::dvec2>& ring);

}  // namespace vedute::models::osm
