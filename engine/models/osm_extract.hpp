// An OSM XML extract read into building candidates: closed ways tagged
// building=* or building:part=*, and multipolygon relations with such a tag
// whose outer and inner member ways are joined end to end into rings
// (either direction). Deleted and invisible elements are ignored.
// Internal to engine/models.
#pragma once

#include "models/osm_tags.hpp"

#include <pugixml.hpp>

#include <glm/vec2.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace vedute::models::osm {

struct Way {
    std::vector<int64_t> refs;
    Tags tags;  // only kept for building ways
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

// A skipped-buildings warning: "3 buildings skipped: <why> (way/1, way/2, ...)".
struct SkipList {
    std::vector<std::string> names;
    void add(const std::string& n) { names.push_back(n); }
    void report(const std::string& why, std::vector<std::string>& warnings) const;
};

// Buildings skipped, by reason.
struct Skipped {
    SkipList unclosed, missing, degenerate, replaced, noHeight;
};

struct Extract {
    std::unordered_map<int64_t, glm::dvec2> nodes;  // (lon, lat)
    std::unordered_map<int64_t, Way> ways;
    std::vector<Candidate> cands;  // ways first, then relations
    size_t wayCount = 0, relationCount = 0, badNodes = 0;
    size_t ringPoints = 0;  // node refs of the candidates' rings (skipped relations not counted)
};

// The building candidates of the <osm> element `root`. Stops reading
// relations once ringPoints passes maxRingPoints (the caller fails then).
Extract readExtract(const pugi::xml_node& root, Skipped& skipped, size_t maxRingPoints);

}  // namespace vedute::models::osm
