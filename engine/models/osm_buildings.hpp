// One OSM building as faces and feature edges. Heights: `height` is the top
// of the building, roof included; without it the walls rise
// building:levels x 3 m, or 9 m when that is absent too, and a sloped roof
// sits on top. The bottom is min_height, else building:min_level x 3 m.
// Roof rise: roof:height, else roof:levels x 3 m, else a 30 degree pitch.
// roof:shape gabled/hipped/pyramidal on a 4-corner, near-rectangular
// footprint is built by the synthetic building mesher (gable ridges along
// the longer side, or the shorter with roof:orientation=across); other
// footprints and shapes get a flat roof (extruded rings).
// Internal to engine/models.
#pragma once

#include "city/mesh.hpp"
#include "models/osm_extract.hpp"

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace vedute::models::osm {

// What the buildings' tags and footprints made the loader do, for warnings.
struct BuildCounts {
    std::map<std::string, size_t> unsupportedRoofs;  // roof:shape -> count
    size_t unsupportedCount = 0, notRectangular = 0, badTags = 0;
    std::vector<std::string> withGaps;  // drawn, but not closed
};

enum class Built { Drawn, NoHeight, Degenerate };

// Appends the faces and edges of candidate `c` as object `object`.
Built buildBuilding(const Candidate& c, uint32_t object, city::CityMesh& mesh, BuildCounts& counts);

}  // namespace vedute::models::osm
