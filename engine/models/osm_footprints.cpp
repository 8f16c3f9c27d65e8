#include "models/osm_footprints.hpp"

#include "city/geometry.hpp"

#include <glm/common.hpp>

#include <algorithm>
#include <cmath>
#include <span>
#include <utility>

namespace vedute::models::osm {

namespace {

constexpr double kPi = 3.14159265358979323846;

// The centroids of the building:part rings, sorted by x.
std::vector<std::pair<double, glm::dvec2>> partCentres(const std::vector<Candidate>& cands) {
    std::vector<std::pair<double, glm::dvec2>> centres;
    for (const Candidate& c : cands)
        if (!c.skip && c.part)
            for (const auto& r : c.outerXY) {
                const glm::dvec2 m = city::centroid(std::span<const glm::dvec2>(r));
                centres.push_back({m.x, m});
            }
    std::sort(centres.begin(), centres.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    return centres;
}

// Whether a part's centroid lies in an outer ring of `c`, outside its holes.
bool containsPart(const Candidate& c, const std::vector<std::pair<double, glm::dvec2>>& centres) {
    bool hasPart = false;
    for (const auto& r : c.outerXY) {
        glm::dvec2 rlo(1e300), rhi(-1e300);
        for (glm::dvec2 p : r) {
            rlo = glm::min(rlo, p);
            rhi = glm::max(rhi, p);
        }
        auto it = std::lower_bound(centres.begin(), centres.end(), rlo.x,
                                   [](const auto& x, double v) { return x.first < v; });
        for (; it != centres.end() && it->first <= rhi.x && !hasPart; ++it) {
            const glm::dvec2 m = it->second;
            if (m.y < rlo.y || m.y > rhi.y || !inside(m, r)) continue;
            bool inHole = false;
            for (const auto& h : c.innerXY) inHole = inHole || inside(m, h);
            hasPart = !inHole;
        }
    }
    return hasPart;
}

}  // namespace

bool inside(glm::dvec2 p, const std::vector<glm::dvec2>& ring) {
    return city::pointInPolygon(p, std::span<const glm::dvec2>(ring));
}

glm::dvec2 resolveFootprints(Extract& ex, Skipped& skipped) {
    glm::dvec2 lo(1e300), hi(-1e300);
    auto resolve = [&](const std::vector<int64_t>& ring, std::vector<glm::dvec2>& out) {
        out.clear();
        for (int64_t id : ring) {
            auto it = ex.nodes.find(id);
            if (it == ex.nodes.end()) return false;
            out.push_back(it->second);
        }
        return true;
    };
    for (Candidate& c : ex.cands) {
        if (c.skip) continue;
        bool ok = true;
        for (const auto& r : c.outer) ok = ok && resolve(r, c.outerXY.emplace_back());
        for (const auto& r : c.inner) ok = ok && resolve(r, c.innerXY.emplace_back());
        if (!ok) {
            c.skip = true;
            skipped.missing.add(c.name);
            continue;
        }
        for (const auto& r : c.outerXY)
            for (glm::dvec2 p : r) {
                lo = glm::min(lo, p);
                hi = glm::max(hi, p);
            }
    }
    const bool any = std::any_of(ex.cands.begin(), ex.cands.end(), [](const Candidate& c) { return !c.skip; });
    glm::dvec2 centre(0.0);
    if (any) centre = 0.5 * (lo + hi);
    return centre;
}

void projectFootprints(std::vector<Candidate>& cands, glm::dvec2 centre) {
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
}

void dropOutlinesWithParts(std::vector<Candidate>& cands, SkipList& replaced) {
    const auto centres = partCentres(cands);
    for (Candidate& c : cands) {
        if (c.skip || c.part || centres.empty()) continue;
        if (containsPart(c, centres)) {
            c.skip = true;
            replaced.add(c.name);
        }
    }
}

}  // namespace vedute::models::osm
