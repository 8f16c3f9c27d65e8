// OpenStreetMap XML (.osm) building import.
//
// Behaviour:
// - Buildings are closed ways tagged building=* or building:part=* (any value
//   but "no") and relations type=multipolygon with such a tag; the outer and
//   inner member ways are joined end to end into rings (either direction).
//   Each is one object (BuildingRange, objectNames "way/<id>" or
//   "relation/<id>"). A building outline that contains (the centroid of) a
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
#include "models/model.hpp"

#include "city/extrude.hpp"
#include "city/geometry.hpp"
#include "core/error.hpp"

#include <glm/geometric.hpp>
#include <pugixml.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <unordered_map>
#include <unordered_set>
#include <vector>
#include <string_view>
#include <string>

namespace vedute::models {
namespace {

constexpr size_t kMaxRingPoints = 100'000;  // corners of one building's rings, all members together

constexpr double kLevelHeight = 3.0;     // metres per building level
constexpr double kDefaultWalls = 9.0;    // wall height without height or levels
constexpr double kDefaultPitchDeg = 30.0;
constexpr double kRightAngleTolDeg = 15.0;
constexpr double kPi = 3.14159265358979323846;

using Tags = std::map<std::string, std::string>;

struct Way {
    std::vector<int64_t> refs;
    Tags tags;  // only kept for building ways
};

struct Member {
    int64_t ref;
    bool inner;
};

struct Candidate {
    std::string name;  // "way/1", "relation/2"
    bool part = false;
    Tags tags;
    std::vector<std::vector<int64_t>> outer, inner;  // rings of node ids (closed: first == last)
    // Filled later:
    std::vector<std::vector<glm::dvec2>> outerXY, innerXY;
    bool skip = false;
};

std::string trim(std::string s) {
    auto sp = [](unsigned char c) { return std::isspace(c) != 0; };
    while (!s.empty() && sp(static_cast<unsigned char>(s.back()))) s.pop_back();
    size_t k = 0;
    while (k < s.size() && sp(static_cast<unsigned char>(s[k]))) ++k;
    return s.substr(k);
}

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

bool isBuildingValue(const Tags& t, const char* key) {
    auto it = t.find(key);
    return it != t.end() && !it->second.empty() && lower(it->second) != "no";
}

// A number at the start of s; rest receives what follows.
std::optional<double> leadingNumber(const std::string& s, std::string& rest) {
    std::string t = s;
    if (t.find('.') == std::string::npos) std::replace(t.begin(), t.end(), ',', '.');  // "12,5"
    const char* b = t.c_str();
    char* end = nullptr;
    const double v = std::strtod(b, &end);
    if (end == b || !std::isfinite(v)) return std::nullopt;
    rest = trim(std::string(end));
    return v;
}

// A length tag in metres: "12", "12 m", "12.5m", "40 ft", "40'", "12'6\"".
std::optional<double> parseLength(const std::string& raw) {
    std::string rest;
    auto v = leadingNumber(trim(raw), rest);
    if (!v) return std::nullopt;
    rest = lower(rest);
    double m;
    if (rest.empty() || rest == "m" || rest == "meter" || rest == "meters" || rest == "metre" || rest == "metres") {
        m = *v;
    } else if (rest == "ft" || rest == "feet" || rest == "foot" || rest == "'") {
        m = *v * 0.3048;
    } else if (rest[0] == '\'') {  // feet and inches
        std::string inchRest;
        auto inches = leadingNumber(rest.substr(1), inchRest);
        if (!inches || (inchRest != "\"" && inchRest != "in" && !inchRest.empty())) return std::nullopt;
        m = *v * 0.3048 + *inches * 0.0254;
    } else {
        return std::nullopt;
    }
    if (!(m >= 0.0) || m > 2000.0) return std::nullopt;
    return m;
}

std::optional<double> parseCount(const std::string& raw) {
    std::string rest;
    auto v = leadingNumber(trim(raw), rest);
    if (!v || !rest.empty() || *v < 0.0 || *v > 500.0) return std::nullopt;
    return *v;
}

// Joins way node lists into closed rings; false when one stays open.
bool joinRings(std::vector<std::vector<int64_t>> ways, std::vector<std::vector<int64_t>>& rings) {
    std::vector<bool> used(ways.size(), false);
    for (size_t s = 0; s < ways.size(); ++s) {
        if (used[s] || ways[s].empty()) continue;
        used[s] = true;
        std::vector<int64_t> ring = ways[s];
        while (ring.size() < 2 || ring.front() != ring.back()) {
            bool grown = false;
            for (size_t k = 0; k < ways.size() && !grown; ++k) {
                if (used[k] || ways[k].empty()) continue;
                const auto& w = ways[k];
                if (w.front() == ring.back()) {
                    ring.insert(ring.end(), w.begin() + 1, w.end());
                } else if (w.back() == ring.back()) {
                    ring.insert(ring.end(), w.rbegin() + 1, w.rend());
                } else if (w.back() == ring.front()) {
                    ring.insert(ring.begin(), w.begin(), w.end() - 1);
                } else if (w.front() == ring.front()) {
                    ring.insert(ring.begin(), w.rbegin(), w.rend() - 1);
                } else {
                    continue;
                }
                used[k] = true;
                grown = true;
            }
            if (!grown) return false;
        }
        if (ring.size() < 4) return false;
        rings.push_back(std::move(ring));
    }
    return true;
}

bool inside(glm::dvec2 p, const std::vector<glm::dvec2>& ring) {
    return city::pointInPolygon(p, std::span<const glm::dvec2>(ring));
}

std::string lineOf(const std::string& text, ptrdiff_t offset) {
    const auto end = text.begin() + std::clamp<ptrdiff_t>(offset, 0, static_cast<ptrdiff_t>(text.size()));
    return "line " + std::to_string(1 + std::count(text.begin(), end, '\n'));
}

// A skipped-buildings warning: "3 buildings skipped: <why> (way/1, way/2, ...)".
struct SkipList {
    std::vector<std::string> names;
    void add(const std::string& n) { names.push_back(n); }
    void report(const std::string& why, std::vector<std::string>& warnings) const {
        if (names.empty()) return;
        std::string s = std::to_string(names.size()) + (names.size() == 1 ? " building" : " buildings") +
                        " skipped: " + why + " (";
        for (size_t k = 0; k < names.size() && k < 5; ++k) s += (k ? ", " : "") + names[k];
        if (names.size() > 5) s += ", ...";
        warnings.push_back(s + ")");
    }
};

}  // namespace

LoadedModel loadOsm(const std::string& path, const LoadOptions& opts) {
    (void)opts;  // OSM is Z-up, has one level of detail and no creases to find
    std::string text;
    {
        std::ifstream in(path, std::ios::binary);
        if (!in) throw Error(path + ": cannot open file");
        std::ostringstream s;
        s << in.rdbuf();
        text = s.str();
    }
    pugi::xml_document doc;
    const pugi::xml_parse_result parsed = doc.load_buffer(text.data(), text.size());
    if (!parsed)
        throw Error(path + ": malformed XML: " + parsed.description() + " (" + lineOf(text, parsed.offset) + ")");
    const pugi::xml_node root = doc.child("osm");
    if (!root) {
        const pugi::xml_node first = doc.first_child();
        throw Error(path + ": not an OSM XML file (root element <" + std::string(first ? first.name() : "") +
                    ">, expected <osm>)");
    }
    auto live = [](const pugi::xml_node& n) {
        return std::string_view(n.attribute("action").as_string()) != "delete" &&
               std::string_view(n.attribute("visible").as_string("true")) != "false";
    };

    // Nodes (lon, lat) and ways.
    std::unordered_map<int64_t, glm::dvec2> nodes;
    std::unordered_map<int64_t, Way> ways;
    size_t wayCount = 0, relationCount = 0, badNodes = 0;
    std::vector<Candidate> cands;
    for (const pugi::xml_node& n : root.children("node")) {
        if (!live(n)) continue;
        const pugi::xml_attribute lat = n.attribute("lat"), lon = n.attribute("lon"), id = n.attribute("id");
        const double la = lat.as_double(NAN), lo = lon.as_double(NAN);
        if (!id || !(la >= -90.0 && la <= 90.0) || !(lo >= -180.0 && lo <= 180.0)) {
            ++badNodes;
            continue;
        }
        nodes[id.as_llong()] = {lo, la};
    }
    for (const pugi::xml_node& w : root.children("way")) {
        if (!live(w)) continue;
        ++wayCount;
        Way way;
        for (const pugi::xml_node& nd : w.children("nd")) way.refs.push_back(nd.attribute("ref").as_llong());
        Tags tags;
        for (const pugi::xml_node& t : w.children("tag")) tags[t.attribute("k").as_string()] = t.attribute("v").as_string();
        const int64_t id = w.attribute("id").as_llong();
        const bool building = isBuildingValue(tags, "building"), part = isBuildingValue(tags, "building:part");
        if (building || part) {
            Candidate c;
            c.name = "way/" + std::to_string(id);
            c.part = part && !building;
            c.tags = tags;
            c.outer.push_back(way.refs);
            cands.push_back(std::move(c));
        }
        ways[id] = std::move(way);
    }

    SkipList unclosed, missing, degenerate, replaced, noHeight;
    for (Candidate& c : cands) {  // ways: closed?
        const auto& r = c.outer[0];
        if (r.size() < 2 || r.front() != r.back()) {
            c.skip = true;
            unclosed.add(c.name);
        } else if (r.size() < 4) {
            c.skip = true;
            degenerate.add(c.name);
        }
    }

    for (const pugi::xml_node& r : root.children("relation")) {
        if (!live(r)) continue;
        ++relationCount;
        Tags tags;
        for (const pugi::xml_node& t : r.children("tag")) tags[t.attribute("k").as_string()] = t.attribute("v").as_string();
        const bool building = isBuildingValue(tags, "building"), part = isBuildingValue(tags, "building:part");
        if (!(building || part) || tags["type"] != "multipolygon") continue;
        Candidate c;
        c.name = "relation/" + std::to_string(r.attribute("id").as_llong());
        c.part = part && !building;
        c.tags = tags;
        std::vector<std::vector<int64_t>> outerWays, innerWays;
        bool complete = true;
        std::unordered_set<long long> seenMembers;  // a way listed twice is one ring, not two
        size_t ringPoints = 0;
        for (const pugi::xml_node& m : r.children("member")) {
            if (std::string_view(m.attribute("type").as_string()) != "way") continue;
            if (!seenMembers.insert(m.attribute("ref").as_llong()).second) continue;
            auto it = ways.find(m.attribute("ref").as_llong());
            if (it == ways.end()) {
                complete = false;
                continue;
            }
            const std::string_view role = m.attribute("role").as_string();
            ringPoints += it->second.refs.size();
            (role == "inner" ? innerWays : outerWays).push_back(it->second.refs);
        }
        if (ringPoints > kMaxRingPoints) {  // no building has this many corners: don't triangulate it
            c.skip = true;
            unclosed.add(c.name);
        }
        if (!complete) {
            c.skip = true;
            missing.add(c.name);
        } else if (outerWays.empty() || !joinRings(outerWays, c.outer) || !joinRings(innerWays, c.inner)) {
            c.skip = true;
            unclosed.add(c.name);
        }
        cands.push_back(std::move(c));
    }
    if (cands.empty())
        throw Error(path + ": no buildings (" + std::to_string(wayCount) + " ways, " + std::to_string(relationCount) +
                    " relations; none tagged building=* or building:part=*)");

    // Resolve node ids; the lon/lat box of what is used.
    glm::dvec2 lo(1e300), hi(-1e300);
    auto resolve = [&](const std::vector<int64_t>& ring, std::vector<glm::dvec2>& out) {
        out.clear();
        for (int64_t id : ring) {
            auto it = nodes.find(id);
            if (it == nodes.end()) return false;
            out.push_back(it->second);
        }
        return true;
    };
    for (Candidate& c : cands) {
        if (c.skip) continue;
        bool ok = true;
        for (const auto& r : c.outer) ok = ok && resolve(r, c.outerXY.emplace_back());
        for (const auto& r : c.inner) ok = ok && resolve(r, c.innerXY.emplace_back());
        if (!ok) {
            c.skip = true;
            missing.add(c.name);
            continue;
        }
        for (const auto& r : c.outerXY)
            for (glm::dvec2 p : r) {
                lo = glm::min(lo, p);
                hi = glm::max(hi, p);
            }
    }
    const bool any = std::any_of(cands.begin(), cands.end(), [](const Candidate& c) { return !c.skip; });
    glm::dvec2 centre(0.0);
    if (any) centre = 0.5 * (lo + hi);

    // Project: east/north metres around the centre (WGS84 radii of curvature).
    const double a = 6378137.0, e2 = 6.69437999014e-3;
    const double phi = centre.y * kPi / 180.0, s = std::sin(phi);
    const double w = std::sqrt(1.0 - e2 * s * s);
    const double rN = a / w, rM = a * (1.0 - e2) / (w * w * w);
    const double mPerDegX = rN * std::cos(phi) * kPi / 180.0, mPerDegY = rM * kPi / 180.0;
    auto project = [&](std::vector<glm::dvec2>& ring) {
        for (glm::dvec2& p : ring) p = {(p.x - centre.x) * mPerDegX, (p.y - centre.y) * mPerDegY};
        if (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();
    };
    for (Candidate& c : cands) {
        if (c.skip) continue;
        for (auto& r : c.outerXY) project(r);
        for (auto& r : c.innerXY) project(r);
    }

    // Outlines that contain a building:part are drawn by their parts.
    std::vector<std::pair<double, glm::dvec2>> partCentres;  // sorted by x
    for (const Candidate& c : cands)
        if (!c.skip && c.part)
            for (const auto& r : c.outerXY) {
                const glm::dvec2 m = city::centroid(std::span<const glm::dvec2>(r));
                partCentres.push_back({m.x, m});
            }
    std::sort(partCentres.begin(), partCentres.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    for (Candidate& c : cands) {
        if (c.skip || c.part || partCentres.empty()) continue;
        bool hasPart = false;
        for (const auto& r : c.outerXY) {
            glm::dvec2 rlo(1e300), rhi(-1e300);
            for (glm::dvec2 p : r) {
                rlo = glm::min(rlo, p);
                rhi = glm::max(rhi, p);
            }
            auto it = std::lower_bound(partCentres.begin(), partCentres.end(), rlo.x,
                                       [](const auto& x, double v) { return x.first < v; });
            for (; it != partCentres.end() && it->first <= rhi.x && !hasPart; ++it) {
                const glm::dvec2 m = it->second;
                if (m.y < rlo.y || m.y > rhi.y || !inside(m, r)) continue;
                bool inHole = false;
                for (const auto& h : c.innerXY) inHole = inHole || inside(m, h);
                hasPart = !inHole;
            }
        }
        if (hasPart) {
            c.skip = true;
            replaced.add(c.name);
        }
    }

    LoadedModel model;
    model.format = "OSM";
    model.origin = glm::dvec3(centre, 0.0);
    city::CityMesh& mesh = model.mesh;
    std::map<std::string, size_t> unsupportedRoofs;
    size_t unsupportedCount = 0, notRectangular = 0, badTags = 0;
    std::vector<std::string> withGaps;  // drawn, but not closed

    for (Candidate& c : cands) {
        if (c.skip) continue;
        auto tag = [&](const char* k) -> std::optional<std::string> {
            auto it = c.tags.find(k);
            if (it == c.tags.end() || trim(it->second).empty()) return std::nullopt;
            return it->second;
        };
        auto length = [&](const char* k) -> std::optional<double> {
            auto v = tag(k);
            if (!v) return std::nullopt;
            auto m = parseLength(*v);
            if (!m) ++badTags;
            return m;
        };
        auto count = [&](const char* k) -> std::optional<double> {
            auto v = tag(k);
            if (!v) return std::nullopt;
            auto m = parseCount(*v);
            if (!m) ++badTags;
            return m;
        };
        const auto height = length("height");
        const auto levels = count("building:levels");
        const auto minHeight = length("min_height");
        const auto minLevel = count("building:min_level");
        const auto roofHeightTag = length("roof:height");
        const auto roofLevels = count("roof:levels");
        const double bottom = minHeight ? *minHeight : minLevel ? *minLevel * kLevelHeight : 0.0;

        city::RoofStyle style = city::RoofStyle::Flat;
        if (auto shape = tag("roof:shape")) {
            const std::string v = lower(trim(*shape));
            if (v == "gabled" || v == "gable") style = city::RoofStyle::Gable;
            else if (v == "hipped" || v == "hip") style = city::RoofStyle::Hip;
            else if (v == "pyramidal" || v == "pyramid") style = city::RoofStyle::Pyramid;
            else if (v != "flat") {
                ++unsupportedRoofs[v];
                ++unsupportedCount;
            }
        }

        // Footprint pieces: each outer ring with the holes inside it.
        std::vector<std::vector<std::vector<glm::dvec2>>> pieces;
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

        // A sloped roof: one near-rectangular 4-corner outer ring, no holes.
        std::vector<std::vector<glm::dvec2>> rect;
        if (style != city::RoofStyle::Flat) {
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
            if (!ok) {
                ++notRectangular;
                style = city::RoofStyle::Flat;
            }
        }

        double walls = levels && *levels > 0.0 ? *levels * kLevelHeight : kDefaultWalls;
        if (walls <= bottom) walls = bottom + kLevelHeight;
        const auto object = static_cast<uint32_t>(mesh.buildings.size());
        city::BuildingRange range;
        range.firstIndex = static_cast<uint32_t>(mesh.indices.size());
        range.firstEdge = static_cast<uint32_t>(mesh.edges.size());
        bool drawn = false;

        if (style != city::RoofStyle::Flat) {
            const auto& q = rect[0];
            const double l0 = glm::length(q[1] - q[0]), l1 = glm::length(q[2] - q[1]);
            // The ridge runs along the longer side unless roof:orientation=across
            // (gables); the pitch is measured over the side across the ridge.
            const bool across = style == city::RoofStyle::Gable && lower(tag("roof:orientation").value_or("")) == "across";
            const double span = across ? std::max(l0, l1) : std::min(l0, l1);
            double rise = roofHeightTag ? *roofHeightTag
                          : roofLevels  ? *roofLevels * kLevelHeight
                                        : 0.5 * span * std::tan(kDefaultPitchDeg * kPi / 180.0);
            double eave = walls;
            if (height) {
                if (*height <= bottom) {
                    noHeight.add(c.name);
                    continue;
                }
                rise = std::min(rise, 0.5 * (*height - bottom));
                eave = *height - rise;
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
            mesh.buildings.pop_back();  // the range is this loader's (below)
            const auto dz = static_cast<float>(bottom);
            for (size_t k = firstVertex; k < mesh.vertices.size(); ++k) mesh.vertices[k].pos.z += dz;
            for (size_t k = firstEdge; k < mesh.edges.size(); ++k) {
                mesh.edges[k].p0.z += dz;
                mesh.edges[k].p1.z += dz;
            }
            drawn = mesh.vertices.size() > firstVertex;
        } else {
            const double top = height ? *height : walls;
            if (top <= bottom) {
                noHeight.add(c.name);
                continue;
            }
            bool open = false;
            for (auto& piece : pieces) {
                city::Extrusion e;
                e.rings = piece;
                e.bottom = static_cast<float>(bottom);
                e.top = static_cast<float>(top);
                const city::ExtrudeResult res = city::appendExtrusion(e, object, mesh);
                drawn = drawn || res != city::ExtrudeResult::Failed;
                open = open || res == city::ExtrudeResult::Open;
            }
            if (drawn && open) withGaps.push_back(c.name);
        }
        if (!drawn) {
            degenerate.add(c.name);
            continue;
        }
        range.indexCount = static_cast<uint32_t>(mesh.indices.size()) - range.firstIndex;
        range.edgeCount = static_cast<uint32_t>(mesh.edges.size()) - range.firstEdge;
        mesh.buildings.push_back(range);
        model.objectNames.push_back(c.name);
    }

    unclosed.report("unclosed ring", model.warnings);
    missing.report("nodes or member ways missing from the file", model.warnings);
    degenerate.report("degenerate footprint", model.warnings);
    noHeight.report("min_height at or above the top", model.warnings);
    replaced.report("outline drawn by its building:part pieces", model.warnings);
    if (unsupportedCount > 0) {
        std::string names;
        for (const auto& [n, k] : unsupportedRoofs) names += (names.empty() ? "" : ", ") + n;
        model.warnings.push_back(std::to_string(unsupportedCount) + " roof shape" + (unsupportedCount == 1 ? "" : "s") +
                                 " not supported, drawn flat: " + names);
    }
    if (notRectangular > 0)
        model.warnings.push_back(std::to_string(notRectangular) +
                                 " sloped roofs drawn flat: footprint not a 4-corner rectangle");
    if (!withGaps.empty()) {
        std::string msg = std::to_string(withGaps.size()) + (withGaps.size() == 1 ? " building" : " buildings") +
                        " drawn with gaps in roof and bottom: self-intersecting or overlapping rings (";
        for (size_t k = 0; k < withGaps.size() && k < 5; ++k) msg += (k ? ", " : "") + withGaps[k];
        model.warnings.push_back(msg + (withGaps.size() > 5 ? ", ...)" : ")"));
    }
    if (badTags > 0) model.warnings.push_back(std::to_string(badTags) + " unreadable height or level tags ignored");
    if (badNodes > 0) model.warnings.push_back(std::to_string(badNodes) + " nodes without valid lat/lon ignored");

    if (mesh.buildings.empty())
        throw Error(path + ": no buildings could be drawn (" + std::to_string(cands.size()) + " tagged, all skipped" +
                    (model.warnings.empty() ? std::string() : ": " + model.warnings.front()) + ")");
    mesh.boundsMin = mesh.boundsMax = mesh.vertices[0].pos;
    for (const auto& v : mesh.vertices) {
        mesh.boundsMin = glm::min(mesh.boundsMin, v.pos);
        mesh.boundsMax = glm::max(mesh.boundsMax, v.pos);
    }
    return model;
}

}  // namespace vedute::models
