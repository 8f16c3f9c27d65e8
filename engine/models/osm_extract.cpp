#include "models/osm_extract.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <set>
#include <string_view>
#include <unordered_set>

namespace vedute::models::osm {

namespace {

constexpr size_t kMaxRingPoints = 100'000;  // corners of one building's rings, all members together

bool live(const pugi::xml_node& n) {
    return std::string_view(n.attribute("action").as_string()) != "delete" &&
           std::string_view(n.attribute("visible").as_string("true")) != "false";
}

Tags tagsOf(const pugi::xml_node& e) {
    Tags tags;
    for (const pugi::xml_node& t : e.children("tag")) tags[t.attribute("k").as_string()] = t.attribute("v").as_string();
    return tags;
}

// Joins way node lists into closed rings; false when one stays open. A ring
// grows by the first unused way (in list order) with an end on one of its
// ends, found through an index of the ways' end nodes (scanning every way
// at every step is quadratic: 4.4 s under ASan for 10,000 member ways).
bool joinRings(const std::vector<std::vector<int64_t>>& ways, std::vector<std::vector<int64_t>>& rings) {
    constexpr size_t kNone = SIZE_MAX;
    std::unordered_map<int64_t, std::set<size_t>> byEnd;  // node -> unused ways that end there
    for (size_t k = 0; k < ways.size(); ++k)
        if (!ways[k].empty()) {
            byEnd[ways[k].front()].insert(k);
            byEnd[ways[k].back()].insert(k);
        }
    auto firstAt = [&](int64_t node) {
        auto it = byEnd.find(node);
        return it == byEnd.end() || it->second.empty() ? kNone : *it->second.begin();
    };
    std::vector<bool> used(ways.size(), false);
    auto take = [&](size_t k) {
        used[k] = true;
        byEnd[ways[k].front()].erase(k);
        byEnd[ways[k].back()].erase(k);
    };
    for (size_t s = 0; s < ways.size(); ++s) {
        if (used[s] || ways[s].empty()) continue;
        take(s);
        std::deque<int64_t> ring(ways[s].begin(), ways[s].end());
        while (ring.size() < 2 || ring.front() != ring.back()) {
            const size_t k = std::min(firstAt(ring.back()), firstAt(ring.front()));
            if (k == kNone) return false;
            const auto& w = ways[k];
            if (w.front() == ring.back()) {
                ring.insert(ring.end(), w.begin() + 1, w.end());
            } else if (w.back() == ring.back()) {
                ring.insert(ring.end(), w.rbegin() + 1, w.rend());
            } else if (w.back() == ring.front()) {
                ring.insert(ring.begin(), w.begin(), w.end() - 1);
            } else {  // w.front() == ring.front()
                ring.insert(ring.begin(), w.rbegin(), w.rend() - 1);
            }
            take(k);
        }
        if (ring.size() < 4) return false;
        rings.emplace_back(ring.begin(), ring.end());
    }
    return true;
}

// Nodes (lon, lat) with valid coordinates; the others counted.
void readNodes(const pugi::xml_node& root, Extract& ex) {
    for (const pugi::xml_node& n : root.children("node")) {
        if (!live(n)) continue;
        const pugi::xml_attribute lat = n.attribute("lat"), lon = n.attribute("lon"), id = n.attribute("id");
        const double la = lat.as_double(NAN), lo = lon.as_double(NAN);
        if (!id || !(la >= -90.0 && la <= 90.0) || !(lo >= -180.0 && lo <= 180.0)) {
            ++ex.badNodes;
            continue;
        }
        ex.nodes[id.as_llong()] = {lo, la};
    }
}

// Every way (for relation members); building ways become candidates.
void readWays(const pugi::xml_node& root, Extract& ex) {
    for (const pugi::xml_node& w : root.children("way")) {
        if (!live(w)) continue;
        ++ex.wayCount;
        Way way;
        for (const pugi::xml_node& nd : w.children("nd")) way.refs.push_back(nd.attribute("ref").as_llong());
        Tags tags = tagsOf(w);
        const int64_t id = w.attribute("id").as_llong();
        const bool building = isBuildingValue(tags, "building"), part = isBuildingValue(tags, "building:part");
        if (building || part) {
            Candidate c;
            c.name = "way/" + std::to_string(id);
            c.part = part && !building;
            c.tags = tags;
            c.outer.push_back(way.refs);
            ex.ringPoints += way.refs.size();
            ex.cands.push_back(std::move(c));
        }
        ex.ways[id] = std::move(way);
    }
}

// Building ways must be closed rings of at least three corners.
void checkWayRings(std::vector<Candidate>& cands, Skipped& skipped) {
    for (Candidate& c : cands) {
        const auto& r = c.outer[0];
        if (r.size() < 2 || r.front() != r.back()) {
            c.skip = true;
            skipped.unclosed.add(c.name);
        } else if (r.size() < 4) {
            c.skip = true;
            skipped.degenerate.add(c.name);
        }
    }
}

// A multipolygon's member ways joined into rings; skipped when members are
// missing, rings stay open or are absurdly long.
void addRelationRings(const pugi::xml_node& r, const Extract& ex, Candidate& c, Skipped& skipped) {
    std::vector<std::vector<int64_t>> outerWays, innerWays;
    bool complete = true;
    std::unordered_set<long long> seenMembers;  // a way listed twice is one ring, not two
    size_t ringPoints = 0;
    for (const pugi::xml_node& m : r.children("member")) {
        if (std::string_view(m.attribute("type").as_string()) != "way") continue;
        if (!seenMembers.insert(m.attribute("ref").as_llong()).second) continue;
        auto it = ex.ways.find(m.attribute("ref").as_llong());
        if (it == ex.ways.end()) {
            complete = false;
            continue;
        }
        const std::string_view role = m.attribute("role").as_string();
        ringPoints += it->second.refs.size();
        (role == "inner" ? innerWays : outerWays).push_back(it->second.refs);
    }
    if (ringPoints > kMaxRingPoints) {  // no building has this many corners: don't join or triangulate it
        c.skip = true;
        skipped.unclosed.add(c.name);
        return;
    }
    if (!complete) {
        c.skip = true;
        skipped.missing.add(c.name);
    } else if (outerWays.empty() || !joinRings(outerWays, c.outer) || !joinRings(innerWays, c.inner)) {
        c.skip = true;
        skipped.unclosed.add(c.name);
    }
}

// Building multipolygons; stops once the candidates' ring points pass
// maxRingPoints (the loader then fails).
void readRelations(const pugi::xml_node& root, Extract& ex, Skipped& skipped, size_t maxRingPoints) {
    for (const pugi::xml_node& r : root.children("relation")) {
        if (!live(r)) continue;
        ++ex.relationCount;
        Tags tags = tagsOf(r);
        const bool building = isBuildingValue(tags, "building"), part = isBuildingValue(tags, "building:part");
        if (!(building || part) || tags["type"] != "multipolygon") continue;
        Candidate c;
        c.name = "relation/" + std::to_string(r.attribute("id").as_llong());
        c.part = part && !building;
        c.tags = tags;
        addRelationRings(r, ex, c, skipped);
        if (!c.skip)
            for (const auto* rings : {&c.outer, &c.inner})
                for (const auto& ring : *rings) ex.ringPoints += ring.size();
        ex.cands.push_back(std::move(c));
        if (ex.ringPoints > maxRingPoints) return;
    }
}

}  // namespace

void SkipList::report(const std::string& why, std::vector<std::string>& warnings) const {
    if (names.empty()) return;
    std::string s = std::to_string(names.size()) + (names.size() == 1 ? " building" : " buildings") +
                    " skipped: " + why + " (";
    for (size_t k = 0; k < names.size() && k < 5; ++k) s += (k ? ", " : "") + names[k];
    if (names.size() > 5) s += ", ...";
    warnings.push_back(s + ")");
}

Extract readExtract(const pugi::xml_node& root, Skipped& skipped, size_t maxRingPoints) {
    Extract ex;
    readNodes(root, ex);
    readWays(root, ex);
    checkWayRings(ex.cands, skipped);  // before the relations join theirs
    readRelations(root, ex, skipped, maxRingPoints);
    return ex;
}

}  // namespace vedute::models::osm
