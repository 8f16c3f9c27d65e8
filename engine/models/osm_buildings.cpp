#include "models/osm_buildings.hpp"

#include "city/extrude.hpp"
#include "city/geometry.hpp"
#include "models/osm_footprints.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

namespace vedute::models::osm {

namespace {

constexpr double kLevelHeight = 3.0;   // metres per building level
constexpr double kDefaultWalls = 9.0;  // wall height without height or levels
constexpr double kDefaultPitchDeg = 30.0;
constexpr double kRightAngleTolDeg = 15.0;
constexpr double kPi = 3.14159265358979323846;

using Footprint = std::vector<std::vector<glm::dvec2>>;  // outer ring, then holes

city::RoofStyle roofStyle(const Tags& tags, BuildCounts& counts) {
    city::RoofStyle style = city::RoofStyle::Flat;
    if (auto shape = tag(tags, "roof:shape")) {
        const std::string v = lower(trim(*shape));
        if (v == "gabled" || v == "gable") style = city::RoofStyle::Gable;
        else if (v == "hipped" || v == "hip") style = city::RoofStyle::Hip;
        else if (v == "pyramidal" || v == "pyramid") style = city::RoofStyle::Pyramid;
        else if (v != "flat") {
            ++counts.unsupportedRoofs[v];
            ++counts.unsupportedCount;
        }
    }
    return style;
}

// Footprint pieces: each outer ring with the holes inside it.
std::vector<Footprint> footprintPieces(const Candidate& c) {
    std::vector<Footprint> pieces;
    for (auto& r : c.outerXY) pieces.push_back({r});
    for (auto& h : c.innerXY) {
        if (h.empty()) continue;
        size_t owner = 0;
        for (size_t k = 0; k < c.outerXY.size(); ++k)
            if (inside(h[0], c.outerXY[k])) {
                owner = k;
                break;
            }
        pieces[owner].push_back(h);
    }
    return pieces;
}

// A sloped roof needs one near-rectangular 4-corner outer ring, no holes;
// `rect` receives it cleaned.
bool rectangularFootprint(const std::vector<Footprint>& pieces, Footprint& rect) {
    bool ok = pieces.size() == 1 && pieces[0].size() == 1;
    if (ok) {
        rect = city::cleanFootprint(pieces[0]);
        ok = rect.size() == 1 && rect[0].size() == 4;
    }
    if (ok) {
        const auto& q = rect[0];
        for (int i = 0; i < 4 && ok; ++i) {
            const glm::dvec2 d0 = glm::normalize(q[(i + 1) % 4] - q[i]);
            const glm::dvec2 d1 = glm::normalize(q[(i + 2) % 4] - q[(i + 1) % 4]);
            ok = std::abs(glm::dot(d0, d1)) < std::sin(kRightAngleTolDeg * kPi / 180.0) &&
                 glm::length(q[(i + 1) % 4] - q[i]) > 0.5;
        }
    }
    return ok;
}

// A gabled, hipped or pyramidal roof over the rectangle `q`, by the mesher.
Built buildSloped(const Candidate& c, const Heights& h, city::RoofStyle style, const std::vector<glm::dvec2>& q,
                  double bottom, double walls, uint32_t object, city::CityMesh& mesh) {
    const double l0 = glm::length(q[1] - q[0]), l1 = glm::length(q[2] - q[1]);
    // The ridge runs along the longer side unless roof:orientation=across
    // (gables); the pitch is measured over the side across the ridge.
    const bool across = style == city::RoofStyle::Gable && lower(tag(c.tags, "roof:orientation").value_or("")) == "across";
    const double span = across ? std::max(l0, l1) : std::min(l0, l1);
    double rise = h.roofHeight ? *h.roofHeight
                  : h.roofLevels ? *h.roofLevels * kLevelHeight
                                 : 0.5 * span * std::tan(kDefaultPitchDeg * kPi / 180.0);
    double eave = walls;
    if (h.height) {
        if (*h.height <= bottom) return Built::NoHeight;
        rise = std::min(rise, 0.5 * (*h.height - bottom));
        eave = *h.height - rise;
    }
    city::Building b;
    b.footprint.count = 4;
    for (int i = 0; i < 4; ++i) b.footprint.pts[i] = glm::vec2(q[i]);
    b.axis = glm::vec2(glm::normalize((l0 >= l1) != across ? q[1] - q[0] : q[2] - q[1]));
    b.height = static_cast<float>(eave - bottom);
    b.floorHeight = static_cast<float>(kLevelHeight);
    b.roof = style;
    b.roofPitchDeg = static_cast<float>(std::atan2(2.0 * rise, span) * 180.0 / kPi);
    const size_t firstVertex = mesh.vertices.size(), firstEdge = mesh.edges.size();
    city::meshBuilding(b, object, mesh);
    mesh.buildings.pop_back();  // the range is the loader's
    const auto dz = static_cast<float>(bottom);
    for (size_t k = firstVertex; k < mesh.vertices.size(); ++k) mesh.vertices[k].pos.z += dz;
    for (size_t k = firstEdge; k < mesh.edges.size(); ++k) {
        mesh.edges[k].p0.z += dz;
        mesh.edges[k].p1.z += dz;
    }
    return mesh.vertices.size() > firstVertex ? Built::Drawn : Built::Degenerate;
}

// A flat roof: every piece extruded from the bottom to the top.
Built buildFlat(const Candidate& c, const std::vector<Footprint>& pieces, double bottom, double top, uint32_t object,
                city::CityMesh& mesh, BuildCounts& counts) {
    if (top <= bottom) return Built::NoHeight;
    bool drawn = false, open = false;
    for (auto& piece : pieces) {
        city::Extrusion e;
        e.rings = piece;
        e.bottom = static_cast<float>(bottom);
        e.top = static_cast<float>(top);
        const city::ExtrudeResult res = city::appendExtrusion(e, object, mesh);
        drawn = drawn || res != city::ExtrudeResult::Failed;
        open = open || res == city::ExtrudeResult::Open;
    }
    if (drawn && open) counts.withGaps.push_back(c.name);
    return drawn ? Built::Drawn : Built::Degenerate;
}

}  // namespace

Built buildBuilding(const Candidate& c, uint32_t object, city::CityMesh& mesh, BuildCounts& counts) {
    const Heights h = readHeights(c.tags, counts.badTags);
    const double bottom = h.minHeight ? *h.minHeight : h.minLevel ? *h.minLevel * kLevelHeight : 0.0;
    city::RoofStyle style = roofStyle(c.tags, counts);
    const std::vector<Footprint> pieces = footprintPieces(c);
    Footprint rect;
    if (style != city::RoofStyle::Flat && !rectangularFootprint(pieces, rect)) {
        ++counts.notRectangular;
        style = city::RoofStyle::Flat;
    }
    double walls = h.levels && *h.levels > 0.0 ? *h.levels * kLevelHeight : kDefaultWalls;
    if (walls <= bottom) walls = bottom + kLevelHeight;
    if (style != city::RoofStyle::Flat) return buildSloped(c, h, style, rect[0], bottom, walls, object, mesh);
    return buildFlat(c, pieces, bottom, h.height ? *h.height : walls, object, mesh, counts);
}

}  // namespace vedute::models::osm
