#include "city/street_grid.hpp"

#include "city/geometry.hpp"
#include "city/random.hpp"

#include <array>

namespace vedute::city {
namespace {

// Share of blocks that try to merge with a neighbour.
constexpr float kMergeChance = 0.3f;
// Salts keep the node, merge and other streams of one seed apart.
constexpr uint64_t kNodeSalt = 0x6e6f6465ull;   // "node"
constexpr uint64_t kMergeSalt = 0x6d657267ull;  // "merg"

uint64_t cellSeed(uint64_t seed, uint64_t salt, int x, int y) {
    return hashCombine(hashCombine(seed ^ salt, static_cast<uint64_t>(static_cast<int64_t>(x))),
                       static_cast<uint64_t>(static_cast<int64_t>(y)));
}

int floorMod(int a, int m) {
    const int r = a % m;
    return r < 0 ? r + m : r;
}

}  // namespace

StreetGrid buildStreetGrid(const GeneratorConfig& cfg, int cells) {
    const int n = cells + 1;  // nodes per side
    const int half = cells / 2;
    const double size = cfg.blockSize;
    auto node = [n](int i, int j) { return static_cast<uint32_t>(j * n + i); };
    auto arterialLine = [&](int k) { return floorMod(k - half, cfg.arterialEvery) == 0; };

    StreetGrid g;
    g.nodes.resize(static_cast<size_t>(n) * n);
    for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
            Rng rng(cellSeed(cfg.seed, kNodeSalt, i - half, j - half));
            const double jx = (2.0 * rng.uniformDouble() - 1.0) * cfg.jitter * size;
            const double jy = (2.0 * rng.uniformDouble() - 1.0) * cfg.jitter * size;
            g.nodes[node(i, j)].pos = {(i - half) * size + jx, (j - half) * size + jy};
        }
    }
    g.centre = g.nodes[node(half, half)].pos;

    // Removed interior local streets: vertical ones (on line i, between rows j
    // and j+1) and horizontal ones (on line j, between columns i and i+1).
    std::vector<uint8_t> removedV(static_cast<size_t>(n) * cells, 0), removedH(static_cast<size_t>(n) * cells, 0);
    std::vector<uint8_t> merged(static_cast<size_t>(cells) * cells, 0);
    auto pos = [&](int i, int j) { return g.nodes[node(i, j)].pos; };
    for (int j = 0; j < cells; ++j) {
        for (int i = 0; i < cells; ++i) {
            if (merged[j * cells + i]) continue;
            Rng rng(cellSeed(cfg.seed, kMergeSalt, i - half, j - half));
            if (!rng.chance(kMergeChance)) continue;
            const bool east = rng.chance(0.5f);
            const int ni = east ? i + 1 : i, nj = east ? j : j + 1;
            if (ni >= cells || nj >= cells || merged[nj * cells + ni]) continue;
            if (arterialLine(east ? i + 1 : j + 1)) continue;  // arterials stay
            std::array<glm::dvec2, 6> ring =
                east ? std::array<glm::dvec2, 6>{pos(i, j), pos(i + 1, j), pos(i + 2, j), pos(i + 2, j + 1),
                                                 pos(i + 1, j + 1), pos(i, j + 1)}
                     : std::array<glm::dvec2, 6>{pos(i, j), pos(i + 1, j), pos(i + 1, j + 1), pos(i + 1, j + 2),
                                                 pos(i, j + 2), pos(i, j + 1)};
            if (!isConvex(ring, 0.0)) continue;
            if (east)
                removedV[static_cast<size_t>(j) * n + i + 1] = 1;
            else
                removedH[static_cast<size_t>(j + 1) * cells + i] = 1;
            merged[j * cells + i] = merged[nj * cells + ni] = 1;
        }
    }

    g.streets.reserve(static_cast<size_t>(2) * n * cells);
    auto widthOf = [&](bool arterial) { return arterial ? cfg.arterialWidth : cfg.streetWidth; };
    for (int j = 0; j < n; ++j) {
        const bool arterial = arterialLine(j);
        for (int i = 0; i < cells; ++i)
            if (!removedH[static_cast<size_t>(j) * cells + i])
                g.streets.push_back({node(i, j), node(i + 1, j), widthOf(arterial), arterial});
    }
    for (int i = 0; i < n; ++i) {
        const bool arterial = arterialLine(i);
        for (int j = 0; j < cells; ++j)
            if (!removedV[static_cast<size_t>(j) * n + i])
                g.streets.push_back({node(i, j), node(i, j + 1), widthOf(arterial), arterial});
    }
    return g;
}

}  // namespace vedute::city
