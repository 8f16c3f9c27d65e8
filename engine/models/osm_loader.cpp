// OpenStreetMap XML (.osm) building import.
//
// Behaviour:
// - Buildings are closed ways tagged building=* or building:part=* (any value
//   but "no") and relations type=multipolygon with such a tag; the outer and
//   inner member ways are joined end to end into rings (either direction).
//   Each is one object (BuildingRange, objectNames "way/<id>" or
//   "relation/<id>"; its attributes: every tag of the way or relation). A building outline that contains (the centroid of) a
//   building:part is skipped: its parts draw it (Simple 3D Buildings).
// - Skipped with a warning: unclosed rings, ways or members missing from the
//   extract, degenerate footprints, min_height at or above the top.
// - Heights: `height` (metres; "12 m", "40 ft", "12'6\"" also read) is the
//   top of the building, roof included. Without it the walls rise
//   building:levels x 3 m, or 9 m when that is absent too, and a sloped roof
//   sits on top. The bottom is min_height, else building:min_level x 3 m.
//   Roof rise: roof:height, else roof:levels x 3 m, else a 30 degree pitch.
//   Gable ridges follow the longer side, or the shorter with
//   roof:orientation=across.
// - roof:shape gabled/hipped/pyramidal (also gable/hip/pyramid) on a
//   4-corner, near-rectangular footprint (corners within 15 degrees of right
//   angles, no holes) is built by the synthetic building mesher; other
//   footprints, flat and every other shape get a flat roof (counted in
//   warnings).
// - Projection: around the centre of the used nodes' lon/lat box, east and
//   north metres from the WGS84 ellipsoid's radii of curvature at the centre
//   latitude (equirectangular; good to well under 0.1% over a city).
//   LoadedModel::origin = (centre lon, centre lat, 0) in degrees.
// - No colour hints (MeshVertex::hint stays 0; building:colour is not read).
//
// - Limits (one-line errors naming the file): files up to 1 GiB
//   (osm::kMaxFileBytes), elements nested at most 64 deep
//   (xml_checks::kMaxXmlDepth; OSM needs 3), both checked before pugixml
//   parses; building ring corners, all buildings together, at most one per
//   8 bytes of file and never fewer than 100,000 (osm::maxRingPoints:
//   relations can list one way many times); one relation's rings at most
//   100,000 corners (skipped beyond).
//
// The steps have files of their own: osm_document (reading and parsing,
// with the limits), osm_extract (the XML into building candidates),
// osm_footprints (rings in metres, outlines drawn by their parts),
// osm_buildings (faces and edges of one building) and osm_tags (tag
// values).
#include "models/model.hpp"

#include "core/error.hpp"
#include "models/osm_buildings.hpp"
#include "models/osm_document.hpp"
#include "models/osm_extract.hpp"
#include "models/osm_footprints.hpp"

#include <glm/common.hpp>
#include <pugixml.hpp>

#include <string>

namespace vedute::models {

namespace {

using namespace osm;

// Every candidate not skipped as an object of `model`.
void buildAll(const std::vector<Candidate>& cands, LoadedModel& model, Skipped& skipped, BuildCounts& counts) {
    city::CityMesh& mesh = model.mesh;
    for (const Candidate& c : cands) {
        if (c.skip) continue;
        const auto object = static_cast<uint32_t>(mesh.buildings.size());
        city::BuildingRange range;
        range.firstIndex = static_cast<uint32_t>(mesh.indices.size());
        range.firstEdge = static_cast<uint32_t>(mesh.edges.size());
        const Built built = buildBuilding(c, object, mesh, counts);
        if (built == Built::NoHeight) {
            skipped.noHeight.add(c.name);
            continue;
        }
        if (built == Built::Degenerate) {
            skipped.degenerate.add(c.name);
            continue;
        }
        range.indexCount = static_cast<uint32_t>(mesh.indices.size()) - range.firstIndex;
        range.edgeCount = static_cast<uint32_t>(mesh.edges.size()) - range.firstEdge;
        mesh.buildings.push_back(range);
        model.objectNames.push_back(c.name);
        model.attributes.beginObject();
        for (const auto& [key, value] : c.tags) model.attributes.add(key, value);
    }
}

void report(const Skipped& skipped, const BuildCounts& counts, size_t badNodes, std::vector<std::string>& warnings) {
    skipped.unclosed.report("unclosed ring", warnings);
    skipped.missing.report("nodes or member ways missing from the file", warnings);
    skipped.degenerate.report("degenerate footprint", warnings);
    skipped.noHeight.report("min_height at or above the top", warnings);
    skipped.replaced.report("outline drawn by its building:part pieces", warnings);
    if (counts.unsupportedCount > 0) {
        std::string names;
        for (const auto& [n, k] : counts.unsupportedRoofs) names += (names.empty() ? "" : ", ") + n;
        warnings.push_back(std::to_string(counts.unsupportedCount) + " roof shape" +
                           (counts.unsupportedCount == 1 ? "" : "s") + " not supported, drawn flat: " + names);
    }
    if (counts.notRectangular > 0)
        warnings.push_back(std::to_string(counts.notRectangular) +
                           " sloped roofs drawn flat: footprint not a 4-corner rectangle");
    const auto& gaps = counts.withGaps;
    if (!gaps.empty()) {
        std::string msg = std::to_string(gaps.size()) + (gaps.size() == 1 ? " building" : " buildings") +
                          " drawn with gaps in roof and bottom: self-intersecting or overlapping rings (";
        for (size_t k = 0; k < gaps.size() && k < 5; ++k) msg += (k ? ", " : "") + gaps[k];
        warnings.push_back(msg + (gaps.size() > 5 ? ", ...)" : ")"));
    }
    if (counts.badTags > 0) warnings.push_back(std::to_string(counts.badTags) + " unreadable height or level tags ignored");
    if (badNodes > 0) warnings.push_back(std::to_string(badNodes) + " nodes without valid lat/lon ignored");
}

}  // namespace

LoadedModel loadOsm(const std::string& path, const LoadOptions& opts) {
    // OSM is Z-up, has one level of detail and no creases to find: opts gives only the progress.
    const std::string text = readText(path);
    reportProgress(opts, 0.1f);
    pugi::xml_document doc;
    const pugi::xml_node root = parseDocument(path, text, doc);
    reportProgress(opts, 0.3f);
    Skipped skipped;
    const size_t maxPoints = maxRingPoints(text.size());
    Extract ex = readExtract(root, skipped, maxPoints);
    if (ex.ringPoints > maxPoints)
        throw Error(path + ": building outlines with more than " + std::to_string(maxPoints) +
                    " corners in all, too many for a file of " + std::to_string(text.size()) +
                    " bytes (member ways listed by too many relations)");
    if (ex.cands.empty())
        throw Error(path + ": no buildings (" + std::to_string(ex.wayCount) + " ways, " +
                    std::to_string(ex.relationCount) + " relations; none tagged building=* or building:part=*)");
    const glm::dvec2 centre = resolveFootprints(ex, skipped);
    projectFootprints(ex.cands, centre);
    dropOutlinesWithParts(ex.cands, skipped.replaced);

    LoadedModel model;
    model.format = "OSM";
    model.origin = glm::dvec3(centre, 0.0);
    BuildCounts counts;
    reportProgress(opts, 0.5f);
    buildAll(ex.cands, model, skipped, counts);
    reportProgress(opts, 0.95f);
    model.attributes.shrink();
    report(skipped, counts, ex.badNodes, model.warnings);

    city::CityMesh& mesh = model.mesh;
    if (mesh.buildings.empty())
        throw Error(path + ": no buildings could be drawn (" + std::to_string(ex.cands.size()) + " tagged, all skipped" +
                    (model.warnings.empty() ? std::string() : ": " + model.warnings.front()) + ")");
    mesh.boundsMin = mesh.boundsMax = mesh.vertices[0].pos;
    for (const auto& v : mesh.vertices) {
        mesh.boundsMin = glm::min(mesh.boundsMin, v.pos);
        mesh.boundsMax = glm::max(mesh.boundsMax, v.pos);
    }
    return model;
}

}  // namespace vedute::models
