#include "city/street_network.hpp"

#include <algorithm>

namespace vedute::city {
namespace {

// Half-edge h runs along street h / 2: from a to b when h is even, b to a when odd.
uint32_t origin(std::span<const StreetEdge> edges, uint32_t h) {
    return (h & 1u) ? edges[h >> 1].b : edges[h >> 1].a;
}
uint32_t target(std::span<const StreetEdge> edges, uint32_t h) { return origin(edges, h ^ 1u); }

// Angular order of directions, counter-clockwise from +x, using exact
// comparisons (no atan2, so every platform sorts alike).
bool angleLess(glm::dvec2 d0, glm::dvec2 d1) {
    const bool lower0 = d0.y < 0.0 || (d0.y == 0.0 && d0.x < 0.0);
    const bool lower1 = d1.y < 0.0 || (d1.y == 0.0 && d1.x < 0.0);
    if (lower0 != lower1) return !lower0;
    return d0.x * d1.y - d0.y * d1.x > 0.0;
}

}  // namespace

FaceSet extractFaces(std::span<const StreetNode> nodes, std::span<const StreetEdge> edges) {
    const auto halfCount = static_cast<uint32_t>(edges.size() * 2);

    // Outgoing half-edges per node (compressed rows), sorted by angle.
    std::vector<uint32_t> rowStart(nodes.size() + 1, 0);
    for (uint32_t h = 0; h < halfCount; ++h) ++rowStart[origin(edges, h) + 1];
    for (size_t v = 0; v < nodes.size(); ++v) rowStart[v + 1] += rowStart[v];
    std::vector<uint32_t> outgoing(halfCount);
    {
        std::vector<uint32_t> fill(rowStart.begin(), rowStart.end() - 1);
        for (uint32_t h = 0; h < halfCount; ++h) outgoing[fill[origin(edges, h)]++] = h;
    }
    std::vector<uint32_t> slot(halfCount);  // position of a half-edge in its node's row
    for (size_t v = 0; v < nodes.size(); ++v) {
        const auto first = outgoing.begin() + rowStart[v], last = outgoing.begin() + rowStart[v + 1];
        const glm::dvec2 p = nodes[v].pos;
        std::sort(first, last, [&](uint32_t h0, uint32_t h1) {
            const glm::dvec2 d0 = nodes[target(edges, h0)].pos - p;
            const glm::dvec2 d1 = nodes[target(edges, h1)].pos - p;
            if (angleLess(d0, d1)) return true;
            if (angleLess(d1, d0)) return false;
            return h0 < h1;  // overlapping streets: any fixed order
        });
        for (uint32_t k = rowStart[v]; k < rowStart[v + 1]; ++k) slot[outgoing[k]] = k;
    }

    // next(u->v) = the outgoing half-edge of v just clockwise of v->u, which
    // keeps the face on the left.
    auto next = [&](uint32_t h) {
        const uint32_t twin = h ^ 1u;
        const uint32_t v = origin(edges, twin);
        const uint32_t k = slot[twin];
        return outgoing[k == rowStart[v] ? rowStart[v + 1] - 1 : k - 1];
    };

    FaceSet faces;
    faces.nodes.reserve(halfCount);
    faces.edges.reserve(halfCount);
    std::vector<uint8_t> visited(halfCount, 0);
    for (uint32_t start = 0; start < halfCount; ++start) {
        if (visited[start]) continue;
        const size_t first = faces.nodes.size();
        double twiceArea = 0.0;
        const glm::dvec2 o = nodes[origin(edges, start)].pos;  // local origin for precision
        uint32_t h = start;
        do {
            visited[h] = 1;
            faces.nodes.push_back(origin(edges, h));
            faces.edges.push_back(h >> 1);
            const glm::dvec2 a = nodes[origin(edges, h)].pos - o, b = nodes[target(edges, h)].pos - o;
            twiceArea += a.x * b.y - a.y * b.x;
            h = next(h);
        } while (h != start);
        if (twiceArea > 1e-9) {
            faces.offsets.push_back(static_cast<uint32_t>(faces.nodes.size()));
        } else {  // the outer face (clockwise) or a degenerate sliver
            faces.nodes.resize(first);
            faces.edges.resize(first);
        }
    }
    return faces;
}

}  // namespace vedute::city
