// buildTopology: half-edge invariants on closed and bounded meshes, and every validation error.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "quintess/mesh_generators.h"
#include "quintess/mesh_topology.h"
#include "topology_checks.h"

namespace quintess::test {

namespace {

TriangleMesh meshOf(std::vector<glm::dvec3> positions, std::vector<std::array<uint32_t, 3>> triangles) {
    TriangleMesh m;
    m.positions = std::move(positions);
    m.triangles = std::move(triangles);
    return m;
}

std::string errorOf(const TriangleMesh& mesh, const TopologyOptions& options = {}) {
    auto topo = buildTopology(mesh, options);
    EXPECT_FALSE(topo.ok());
    return topo.ok() ? std::string() : topo.error().message;
}

} // namespace

TEST(Topology, ClosedMeshesHaveExpectedEulerCharacteristicAndSymmetricTwins) {
    struct Case { TriangleMesh mesh; int euler; uint32_t edges; };
    const Case cases[] = {
        {makeTetrahedron(), 2, 6},  {makeOctahedron(), 2, 12},  {makeCube(), 2, 18},
        {makeIcosahedron(), 2, 30}, {makeIcosphere(3), 2, 1920},
        {makeTorus(8, 6), 0, 144},  {makeTorus(8, 6, 1.0, 0.4, GridDiagonals::Alternating), 0, 144},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.mesh.sourceName);
        auto topo = buildTopology(c.mesh);
        ASSERT_TRUE(topo.ok()) << topo.error().message;
        EXPECT_EQ(topo->edgeCount, c.edges);
        EXPECT_EQ(int(c.mesh.positions.size()) - int(topo->edgeCount) + int(c.mesh.triangles.size()), c.euler);
        test::expectHalfedgeInvariants(c.mesh, *topo);
        for (uint32_t h = 0; h < topo->twin.size(); ++h) ASSERT_NE(topo->twin[h], kNoHalfedge);
        for (uint8_t b : topo->isBoundaryVertex) EXPECT_EQ(b, 0);
    }
}

TEST(Topology, GridWithAlternatingDiagonalsHasValences4And8) {
    const TriangleMesh grid = makeGrid(6, 4, GridDiagonals::Alternating);
    auto topo = buildTopology(grid);
    ASSERT_TRUE(topo.ok()) << topo.error().message;
    test::expectHalfedgeInvariants(grid, *topo);
    for (uint32_t j = 1; j < 4; ++j)
        for (uint32_t i = 1; i < 6; ++i) {
            const uint32_t v = j * 7 + i;
            EXPECT_FALSE(topo->isBoundaryVertex[v]);
            EXPECT_EQ(test::fanSize(*topo, v), (i + j) % 2 ? 4u : 8u) << "vertex " << v;
        }
    // Euler characteristic of a disk is 1; 2*(6+4) boundary edges.
    EXPECT_EQ(int(grid.positions.size()) - int(topo->edgeCount) + int(grid.triangles.size()), 1);
    EXPECT_EQ(test::boundaryHalfedgeCount(*topo), 20u);
}

TEST(Topology, FanOfValence360HasOneBoundaryLoopAndCentreValence360) {
    const TriangleMesh fan = makeFan(360, 2, 0.5);
    auto topo = buildTopology(fan);
    ASSERT_TRUE(topo.ok()) << topo.error().message;
    test::expectHalfedgeInvariants(fan, *topo);
    EXPECT_FALSE(topo->isBoundaryVertex[0]);
    EXPECT_EQ(test::fanSize(*topo, 0), 360u);
    EXPECT_EQ(test::boundaryHalfedgeCount(*topo), 360u);
    EXPECT_EQ(test::boundaryLoopLengths(fan, *topo), std::vector<uint32_t>{360});
}

TEST(Topology, BoundaryVertexStartsAtItsOutgoingBoundaryHalfedge) {
    const TriangleMesh fan = makeFan(3);  // centre + 3 rim vertices, everything on the boundary but 0
    auto topo = buildTopology(fan);
    ASSERT_TRUE(topo.ok()) << topo.error().message;
    for (uint32_t v = 1; v <= 3; ++v) {
        ASSERT_TRUE(topo->isBoundaryVertex[v]);
        const uint32_t h = topo->vertexHalfedge[v];
        EXPECT_EQ(halfedgeOrigin(fan, h), v);
        EXPECT_EQ(topo->twin[h], kNoHalfedge);
        EXPECT_EQ(test::fanSize(*topo, v), 2u);
    }
    EXPECT_EQ(test::fanSize(*topo, 0), 3u);
}

TEST(Topology, LargeGridHasTheExpectedEdgesAndBoundary) {
    // 2 * 708 * 708 = 1,002,528 triangles. Its time is a figure, printed here (too machine- and
    // load-dependent to assert in a test).
    const TriangleMesh grid = makeGrid(708, 708, GridDiagonals::Alternating);
    const auto t0 = std::chrono::steady_clock::now();
    auto topo = buildTopology(grid);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    ASSERT_TRUE(topo.ok()) << topo.error().message;
    std::printf("buildTopology: %zu triangles in %.1f ms (%.1f ns/triangle)\n", grid.triangles.size(), ms,
                1e6 * ms / double(grid.triangles.size()));
    EXPECT_EQ(topo->edgeCount, 708u * 709u * 2u + 708u * 708u);
    EXPECT_EQ(test::boundaryHalfedgeCount(*topo), 4u * 708u);
}

// ---- validation errors ----

TEST(TopologyErrors, IndexOutOfRangeNamesTriangleAndIndex) {
    TriangleMesh m = meshOf({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 7}});
    m.sourceFace = {0, 1};
    m.sourceLine = {5, 6};
    m.sourceName = "a.obj";
    EXPECT_EQ(errorOf(m), "a.obj: triangle 1 (face 1, line 6): vertex index 7 out of range (the mesh has 3 vertices)");
}

TEST(TopologyErrors, NonFiniteCoordinate) {
    TriangleMesh m = meshOf({{0, 0, 0}, {1, 0, std::nan("")}, {0, 1, 0}}, {{0, 1, 2}});
    EXPECT_EQ(errorOf(m), "vertex 1 has a non-finite coordinate");
}

TEST(TopologyErrors, RepeatedVertex) {
    TriangleMesh m = meshOf({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}, {2, 1, 2}});
    EXPECT_NE(errorOf(m).find("triangle 1: repeated vertex 2"), std::string::npos) << errorOf(m);
}

TEST(TopologyErrors, ZeroAreaTriangleWithRelativeTolerance) {
    // Collinear at a scale of 1e6: still zero area; a 1e-6-high sliver at scale 1 is fine.
    TriangleMesh m = meshOf({{0, 0, 0}, {1e6, 0, 0}, {2e6, 0, 0}}, {{0, 1, 2}});
    EXPECT_NE(errorOf(m).find("triangle 0: zero-area (degenerate) triangle with vertices 0, 1, 2"), std::string::npos);
    TriangleMesh sliver = meshOf({{0, 0, 0}, {1, 0, 0}, {0.5, 1e-6, 0}}, {{0, 1, 2}});
    EXPECT_TRUE(buildTopology(sliver).ok());
}

TEST(TopologyErrors, DuplicateFaceInEitherOrientation) {
    TriangleMesh same = makeOctahedron();
    same.triangles.push_back(same.triangles[3]);
    same.sourceFace.push_back(8);
    same.sourceLine.push_back(0);
    EXPECT_NE(errorOf(same).find("triangle 8 (face 8): duplicate face: triangle 3 (face 3) has the same vertices"),
              std::string::npos) << errorOf(same);
    TriangleMesh pillow = meshOf({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 1}});
    EXPECT_NE(errorOf(pillow).find("duplicate face"), std::string::npos);
}

TEST(TopologyErrors, EdgeSharedByThreeOrMoreFaces) {
    // A "book": pages around the spine 0-1, as many as 100.
    for (uint32_t pages : {3u, 100u}) {
        TriangleMesh book;
        book.positions = {{0, 0, 0}, {0, 0, 1}};
        for (uint32_t k = 0; k < pages; ++k) {
            const double a = 2 * 3.14159265358979 * k / pages;
            book.positions.push_back({std::cos(a), std::sin(a), 0.5});
            book.triangles.push_back({k % 2 ? 1u : 0u, k % 2 ? 0u : 1u, 2 + k});
        }
        const std::string e = errorOf(book);
        EXPECT_NE(e.find("non-manifold edge between vertices 0 and 1: shared by " + std::to_string(pages) +
                         " faces (at most 2 allowed): triangle 0, triangle 1, triangle 2"),
                  std::string::npos) << e;
    }
}

TEST(TopologyErrors, BowtieVertexWithTwoBoundaryFans) {
    TriangleMesh m = meshOf({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}}, {{0, 1, 2}, {0, 3, 4}});
    EXPECT_NE(errorOf(m).find("non-manifold (bowtie) vertex 0: two boundary fans meet there (triangle 0 and triangle 1)"),
              std::string::npos) << errorOf(m);
}

TEST(TopologyErrors, BowtieVertexBetweenTwoClosedFans) {
    // Two tetrahedra glued at one vertex: every edge manifold, vertex 0 has two closed fans.
    TriangleMesh m = makeTetrahedron();
    const TriangleMesh second = makeTetrahedron();
    for (uint32_t v = 1; v < 4; ++v) m.positions.push_back(-second.positions[v] + 2.0 * second.positions[0]);
    for (auto t : second.triangles) {
        for (auto& v : t) v = v == 0 ? 0 : v + 3;
        m.triangles.push_back({t[0], t[2], t[1]});  // point reflection flips orientation: undo it
    }
    m.sourceFace.clear();
    m.sourceLine.clear();
    EXPECT_NE(errorOf(m).find("non-manifold (bowtie) vertex 0: its 6 triangles form more than one fan"),
              std::string::npos) << errorOf(m);
}

TEST(TopologyErrors, FlippedTriangle) {
    TriangleMesh m = makeCube();
    std::swap(m.triangles[4][1], m.triangles[4][2]);
    const std::string e = errorOf(m);
    EXPECT_NE(e.find("cube: inconsistent orientation: triangle "), std::string::npos) << e;
    EXPECT_NE(e.find("triangle 4 (face 4)"), std::string::npos) << e;
    EXPECT_NE(e.find("(one of them is flipped)"), std::string::npos) << e;
}

TEST(TopologyErrors, UnreferencedVertexRejectedOrKeptPerOptions) {
    TriangleMesh m = makeOctahedron();
    m.positions.push_back({5, 5, 5});
    TopologyOptions strict;
    strict.allowUnreferencedVertices = false;
    EXPECT_EQ(errorOf(m, strict), "octahedron: vertex 6 is not referenced by any triangle (unreferenced vertices are not allowed)");
    auto topo = buildTopology(m);
    ASSERT_TRUE(topo.ok());
    EXPECT_EQ(topo->vertexHalfedge[6], kNoHalfedge);
    EXPECT_EQ(topo->isBoundaryVertex[6], 0);
    EXPECT_EQ(removeUnreferencedVertices(m), 1u);
    EXPECT_EQ(m.positions.size(), 6u);
    EXPECT_TRUE(buildTopology(m, strict).ok());
}

TEST(TopologyErrors, RemoveUnreferencedVerticesRenumbers) {
    TriangleMesh m = meshOf({{9, 9, 9}, {0, 0, 0}, {8, 8, 8}, {1, 0, 0}, {0, 1, 0}}, {{1, 3, 4}});
    EXPECT_EQ(removeUnreferencedVertices(m), 2u);
    EXPECT_EQ(m.triangles[0], (std::array<uint32_t, 3>{0, 1, 2}));
    EXPECT_EQ(m.positions[1], glm::dvec3(1, 0, 0));
}

TEST(TopologyErrors, EmptyMesh) {
    EXPECT_EQ(errorOf(TriangleMesh{}), "the mesh has no triangles");
}

} // namespace quintess::test
