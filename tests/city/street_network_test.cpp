#include "city/street_network.hpp"

#include "city/geometry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

using namespace vedute::city;

namespace {

// A (n+1) x (n+1) node grid with unit spacing; `skip` removes edges by index.
struct Graph {
    std::vector<StreetNode> nodes;
    std::vector<StreetEdge> edges;
};

Graph grid(int n, const std::vector<std::pair<uint32_t, uint32_t>>& skip = {}) {
    Graph g;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) g.nodes.push_back({glm::dvec2(i, j)});
    auto id = [n](int i, int j) { return static_cast<uint32_t>(j * (n + 1) + i); };
    auto add = [&](uint32_t a, uint32_t b) {
        if (std::find(skip.begin(), skip.end(), std::make_pair(a, b)) == skip.end()) g.edges.push_back({a, b});
    };
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i < n; ++i) add(id(i, j), id(i + 1, j));
    for (int i = 0; i <= n; ++i)
        for (int j = 0; j < n; ++j) add(id(i, j), id(i, j + 1));
    return g;
}

std::vector<glm::dvec2> ring(const Graph& g, const FaceSet& f, size_t face) {
    std::vector<glm::dvec2> r;
    for (uint32_t n : f.faceNodes(face)) r.push_back(g.nodes[n].pos);
    return r;
}

void expectEdgesFollowNodes(const Graph& g, const FaceSet& f) {
    for (size_t face = 0; face < f.size(); ++face) {
        const auto nodes = f.faceNodes(face);
        const auto edges = f.faceEdges(face);
        ASSERT_EQ(nodes.size(), edges.size());
        for (size_t k = 0; k < nodes.size(); ++k) {
            const StreetEdge& e = g.edges[edges[k]];
            const uint32_t a = nodes[k], b = nodes[(k + 1) % nodes.size()];
            EXPECT_TRUE((e.a == a && e.b == b) || (e.a == b && e.b == a));
        }
    }
}

}  // namespace

TEST(CityStreetNetwork, GridFacesAreItsCellsCounterClockwise) {
    const Graph g = grid(3);
    const FaceSet f = extractFaces(g.nodes, g.edges);
    ASSERT_EQ(f.size(), 9u);  // the outer face is dropped
    for (size_t face = 0; face < f.size(); ++face) {
        EXPECT_EQ(f.faceNodes(face).size(), 4u);
        EXPECT_NEAR(signedArea(ring(g, f, face)), 1.0, 1e-12);
    }
    expectEdgesFollowNodes(g, f);
}

TEST(CityStreetNetwork, RemovedEdgeMergesTwoFaces) {
    // Remove the vertical edge between cells (0,0) and (1,0) of a 2x2 grid.
    const Graph g = grid(2, {{1, 4}});
    const FaceSet f = extractFaces(g.nodes, g.edges);
    ASSERT_EQ(f.size(), 3u);
    size_t hexagons = 0;
    double total = 0.0;
    for (size_t face = 0; face < f.size(); ++face) {
        const double a = signedArea(ring(g, f, face));
        EXPECT_GT(a, 0.0);
        total += a;
        if (f.faceNodes(face).size() == 6) {
            ++hexagons;
            EXPECT_NEAR(a, 2.0, 1e-12);
        }
    }
    EXPECT_EQ(hexagons, 1u);
    EXPECT_NEAR(total, 4.0, 1e-12);
    expectEdgesFollowNodes(g, f);
}

TEST(CityStreetNetwork, EveryEdgeBoundsAtMostTwoFacesInOppositeDirections) {
    const Graph g = grid(4, {{6, 11}, {12, 13}});
    const FaceSet f = extractFaces(g.nodes, g.edges);
    std::vector<int> forward(g.edges.size(), 0), backward(g.edges.size(), 0);
    for (size_t face = 0; face < f.size(); ++face) {
        const auto nodes = f.faceNodes(face);
        const auto edges = f.faceEdges(face);
        for (size_t k = 0; k < nodes.size(); ++k) (g.edges[edges[k]].a == nodes[k] ? forward : backward)[edges[k]]++;
    }
    for (size_t e = 0; e < g.edges.size(); ++e) {
        EXPECT_LE(forward[e], 1);
        EXPECT_LE(backward[e], 1);
        EXPECT_GE(forward[e] + backward[e], 1);
    }
}

TEST(CityStreetNetwork, DisconnectedTrianglesGiveTwoFaces) {
    Graph g;
    for (glm::dvec2 p : {glm::dvec2(0, 0), glm::dvec2(1, 0), glm::dvec2(0, 1), glm::dvec2(5, 0), glm::dvec2(6, 0),
                         glm::dvec2(5, 1)})
        g.nodes.push_back({p});
    g.edges = {{0, 1}, {1, 2}, {2, 0}, {3, 4}, {5, 4}, {3, 5}};
    const FaceSet f = extractFaces(g.nodes, g.edges);
    ASSERT_EQ(f.size(), 2u);
    for (size_t face = 0; face < f.size(); ++face) EXPECT_NEAR(signedArea(ring(g, f, face)), 0.5, 1e-12);
}
