// repairMesh: one file per repair case (tests/data/wild/repair, make_corpus.py), each checked
// against its count, the summary line, the strict read's error, and buildTopology afterwards.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "quintess/mesh.h"
#include "quintess/mesh_normals.h"
#include "quintess/mesh_repair.h"
#include "quintess/mesh_topology.h"
#include "topology_checks.h"

namespace quintess::test {

namespace {

const std::string kRepair = QUINTESS_TEST_DATA_DIR "/wild/repair/";

struct Repaired {
    TriangleMesh mesh;
    RepairReport report;
    std::vector<std::string> warnings;  // the reader's
};

Repaired repaired(const std::string& file, const RepairOptions& options = {}) {
    Repaired r;
    Result<TriangleMesh> mesh = readMesh(kRepair + file, {.strict = false, .warnings = &r.warnings});
    EXPECT_TRUE(mesh.ok()) << mesh.error().message;
    if (!mesh.ok()) return r;
    r.mesh = std::move(*mesh);
    Result<RepairReport> report = repairMesh(r.mesh, options);
    EXPECT_TRUE(report.ok()) << report.error().message;
    if (report.ok()) r.report = std::move(*report);
    Result<MeshTopology> topo = buildTopology(r.mesh);
    EXPECT_TRUE(topo.ok()) << file << ": " << topo.error().message;
    if (topo.ok()) expectHalfedgeInvariants(r.mesh, *topo);
    return r;
}

// The error of a strict read and topology: today's messages.
std::string strictError(const std::string& file) {
    Result<TriangleMesh> mesh = readMesh(kRepair + file);
    if (!mesh.ok()) return mesh.error().message;
    Result<MeshTopology> topo = buildTopology(*mesh);
    return topo.ok() ? "" : topo.error().message;
}

#define EXPECT_CONTAINS(haystack, needle) EXPECT_NE((haystack).find(needle), std::string::npos) << (haystack)

} // namespace

TEST(RepairMesh, DuplicateFacesInEitherOrientationKeepOne) {
    EXPECT_CONTAINS(strictError("duplicate_faces.obj"), "duplicate face");
    const Repaired r = repaired("duplicate_faces.obj");
    EXPECT_EQ(r.report.duplicateFaces, 2u);
    EXPECT_EQ(r.mesh.triangles.size(), 8u);
    EXPECT_EQ(repairSummary(r.report), "repaired: 2 duplicate faces dropped");
    // the first of each is kept, and the triangles keep their file lines
    EXPECT_EQ(r.mesh.sourceLine.back(), 14u);
}

TEST(RepairMesh, InconsistentOrientationIsMadeConsistentPerComponent) {
    EXPECT_CONTAINS(strictError("flipped.obj"), "inconsistent orientation");
    const Repaired r = repaired("flipped.obj");
    EXPECT_EQ(r.report.flippedTriangles, 2u);  // the two flipped faces, not the other six
    double volume = 0.0;
    for (const auto& t : r.mesh.triangles)
        volume += glm::dot(r.mesh.positions[t[0]], glm::cross(r.mesh.positions[t[1]], r.mesh.positions[t[2]]));
    EXPECT_GT(volume, 0.0);
}

TEST(RepairMesh, NonOrientableSurfacesAreErrors) {
    TriangleMesh m = *readMesh(kRepair + "moebius.obj", {.strict = false});
    Result<RepairReport> r = repairMesh(m);
    ASSERT_FALSE(r.ok());
    EXPECT_CONTAINS(r.error().message, "moebius.obj: non-orientable surface (a Moebius strip or Klein bottle): triangle ");
}

TEST(RepairMesh, BowtieVerticesAreSplitIntoOnePerFan) {
    EXPECT_CONTAINS(strictError("bowtie.obj"), "non-manifold (bowtie) vertex 2");
    const Repaired r = repaired("bowtie.obj");
    EXPECT_EQ(r.report.splitVertices, 1u);
    ASSERT_EQ(r.mesh.positions.size(), 8u);
    EXPECT_EQ(r.mesh.positions[7], r.mesh.positions[2]);  // the copy, at the same position
    EXPECT_EQ(r.report.vertexSource[7], 2u);
    EXPECT_EQ(repairSummary(r.report), "repaired: 1 bowtie vertex split");
}

TEST(RepairMesh, NonManifoldEdgesSplitTheirExtraFacesOff) {
    EXPECT_CONTAINS(strictError("nonmanifold_edge.obj"), "non-manifold edge between vertices 0 and 2: shared by 3 faces");
    const Repaired r = repaired("nonmanifold_edge.obj");
    EXPECT_EQ(r.report.nonManifoldEdges, 1u);
    EXPECT_EQ(r.report.splitVertices, 2u);  // the edge's ends: the fin's corners become their own vertices
    Result<MeshTopology> topo = buildTopology(r.mesh);
    ASSERT_TRUE(topo.ok());
    EXPECT_EQ(boundaryLoopLengths(r.mesh, *topo), std::vector<uint32_t>{3u});  // the fin; the octahedron stays closed
}

TEST(RepairMesh, ZeroAreaTrianglesCollapseWhereTheMeshStaysManifold) {
    EXPECT_CONTAINS(strictError("zero_area_collapse.obj"), "zero-area (degenerate) triangle");
    const Repaired r = repaired("zero_area_collapse.obj");
    EXPECT_EQ(r.report.collapsedDegenerate, 1u);
    EXPECT_EQ(r.report.removedDegenerate, 0u);
    EXPECT_EQ(r.mesh.triangles.size(), 2u);
    EXPECT_EQ(repairSummary(r.report), "repaired: 1 degenerate triangle removed (1 edge collapse)");
}

TEST(RepairMesh, ZeroAreaTrianglesWhoseCollapseWouldPinchLeaveAHole) {
    const Repaired r = repaired("zero_area_hole.obj");
    EXPECT_EQ(r.report.collapsedDegenerate, 0u);
    EXPECT_EQ(r.report.removedDegenerate, 1u);
    EXPECT_EQ(r.report.splitVertices, 1u);  // the two triangles left touch at one vertex
    EXPECT_EQ(repairSummary(r.report),
              "repaired: 1 degenerate triangle removed (1 hole left as a boundary), 1 bowtie vertex split");
}

TEST(RepairMesh, RepeatedVerticesCollapse) {
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
    m.triangles = {{0, 1, 2}, {1, 3, 2}, {1, 1, 3}};
    Result<RepairReport> r = repairMesh(m);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->collapsedDegenerate, 1u);
    EXPECT_EQ(m.triangles.size(), 2u);
}

TEST(RepairMesh, BadFileNormalsAreReplacedWithAWarningNamingTheVertex) {
    EXPECT_CONTAINS(strictError("zero_normal.obj"), "zero_normal.obj:11: zero-length normal");
    EXPECT_CONTAINS(strictError("nan_normal.obj"), "nan_normal.obj:11: normal component is NaN");
    for (const char* file : {"zero_normal.obj", "nan_normal.obj"}) {
        const Repaired r = repaired(file);
        EXPECT_EQ(r.report.replacedNormals, 1u) << file;
        ASSERT_EQ(r.report.warnings.size(), 1u) << file;
        EXPECT_CONTAINS(r.report.warnings[0], "vertex 4: ");
        EXPECT_CONTAINS(r.report.warnings[0], "replaced by the estimated (angle-weighted) normal");
        for (uint32_t c = 0; c < r.mesh.cornerNormals.size(); ++c)
            if (r.mesh.triangles[c / 3][c % 3] == 4) {
                EXPECT_NEAR(glm::length(r.mesh.cornerNormals[c] - glm::dvec3(0, 0, 1)), 0.0, 1e-12);
            }
    }
}

TEST(RepairMesh, FoldingFileNormalsAreTiltedWithAWarningNamingTheVertex) {
    // the G1 builder rejects these file normals (tests/cli/cli_g1_test.cpp); the repair tilts them
    TriangleMesh m = *readMesh(QUINTESS_TEST_DATA_DIR "/g1/folded_normals.obj", {.strict = false});
    const std::vector<glm::dvec3> before = m.cornerNormals;
    Result<RepairReport> r = repairMesh(m);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->tiltedNormals, 2u);
    ASSERT_EQ(r->warnings.size(), 2u);
    EXPECT_CONTAINS(r->warnings[0], "folded_normals.obj: vertex 17: file normal tilted by ");
    EXPECT_NE(m.cornerNormals, before);
    // no triangle faces its corner's normal by less than sin 2 deg any more
    for (uint32_t c = 0; c < m.cornerNormals.size(); ++c) {
        const auto& t = m.triangles[c / 3];
        const glm::dvec3 f = glm::normalize(glm::cross(m.positions[t[1]] - m.positions[t[0]], m.positions[t[2]] - m.positions[t[0]]));
        EXPECT_GE(glm::dot(f, m.cornerNormals[c]), std::sin(2.0 * M_PI / 180.0)) << c;
    }
    // with fileNormals = false (--normals angle and the like) they are left alone
    TriangleMesh same = *readMesh(QUINTESS_TEST_DATA_DIR "/g1/folded_normals.obj", {.strict = false});
    ASSERT_TRUE(repairMesh(same, {.fileNormals = false}).ok());
    EXPECT_EQ(same.cornerNormals, before);
}

TEST(RepairMesh, UnreferencedVerticesAreIgnored) {
    const Repaired r = repaired("unreferenced.obj");
    EXPECT_EQ(r.report.unreferencedVertices, 2u);
    EXPECT_FALSE(r.report.changed());
    EXPECT_EQ(repairSummary(r.report), "");
    EXPECT_EQ(r.mesh.positions.size(), 8u);  // kept, numbering unchanged
}

TEST(RepairMesh, WeldingMergesNearCoincidentVertices) {
    const Repaired exact = repaired("near_duplicate_vertices.obj");
    EXPECT_EQ(exact.report.weldedVertices, 0u);  // 1e-9 apart: not the same position
    const Repaired welded = repaired("near_duplicate_vertices.obj", {.weld = 1e-6});
    EXPECT_EQ(welded.report.weldedVertices, 36u - 16u);  // a 3 x 3 grid of quads written per face
    Result<MeshTopology> topo = buildTopology(welded.mesh);
    ASSERT_TRUE(topo.ok());
    EXPECT_EQ(boundaryLoopLengths(welded.mesh, *topo), std::vector<uint32_t>{12u});
    const Repaired none = repaired("near_duplicate_vertices.obj", {.weld = -1.0});
    EXPECT_EQ(none.report.weldedVertices, 0u);
}

TEST(RepairMesh, ExactWeldingClosesSoups) {
    // a tetrahedron as triangle soup (every corner its own vertex)
    TriangleMesh m;
    const glm::dvec3 p[4] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    for (const auto& f : faces) {
        const uint32_t base = uint32_t(m.positions.size());
        for (int k : f) m.positions.push_back(p[k]);
        m.triangles.push_back({base, base + 1, base + 2});
    }
    Result<RepairReport> r = repairMesh(m);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->weldedVertices, 8u);
    Result<MeshTopology> topo = buildTopology(m);
    ASSERT_TRUE(topo.ok());
    EXPECT_EQ(boundaryHalfedgeCount(*topo), 0u);
}

TEST(RepairMesh, AWeldThatOnlyMakesABowtieIsUndone) {
    // two triangles touching at one point through two coincident vertices: welding would make a
    // bowtie there, which the split takes apart again; the mesh stays as it was, and no repair
    // is reported
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}, {-1, 0, 0}, {0, -1, 0}};
    m.triangles = {{0, 1, 2}, {3, 4, 5}};
    const TriangleMesh before = m;
    Result<RepairReport> r = repairMesh(m);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_FALSE(r->changed()) << repairSummary(*r);
    EXPECT_EQ(m.triangles, before.triangles);
    EXPECT_EQ(m.positions, before.positions);
}

TEST(RepairMesh, PerCornerAndPerTriangleDataFollowTheirTriangles) {
    TriangleMesh m = *readMesh(kRepair + "flipped.obj", {.strict = false});
    m.attributes.push_back({"uv", 2, {}});
    for (uint32_t c = 0; c < 3 * m.triangles.size(); ++c) m.attributes[0].values.insert(m.attributes[0].values.end(), {double(c), 0.0});
    const TriangleMesh before = m;
    Result<RepairReport> r = repairMesh(m);
    ASSERT_TRUE(r.ok());
    for (uint32_t c = 0; c < 3 * m.triangles.size(); ++c) {
        const uint32_t from = r->cornerSource[c];
        EXPECT_EQ(m.triangles[c / 3][c % 3], before.triangles[from / 3][from % 3]);
        EXPECT_EQ(m.attributes[0].values[2 * c], double(from));
        EXPECT_EQ(m.sourceLine[c / 3], before.sourceLine[from / 3]);
    }
}

TEST(RepairMesh, PosesGetTheSameRepair) {
    TriangleMesh rest = *readMesh(kRepair + "bowtie.obj", {.strict = false});
    TriangleMesh pose = rest;
    for (glm::dvec3& p : pose.positions) p += glm::dvec3(0, 0, 1);
    Result<RepairReport> r = repairMesh(rest);
    ASSERT_TRUE(r.ok());
    Result<TriangleMesh> posed = applyRepair(*r, rest, pose);
    ASSERT_TRUE(posed.ok()) << posed.error().message;
    EXPECT_EQ(posed->triangles, rest.triangles);
    ASSERT_EQ(posed->positions.size(), rest.positions.size());
    for (size_t v = 0; v < rest.positions.size(); ++v) EXPECT_EQ(posed->positions[v], rest.positions[v] + glm::dvec3(0, 0, 1));
    pose.triangles[1] = {0, 2, 1};
    Result<TriangleMesh> other = applyRepair(*r, rest, pose);
    ASSERT_FALSE(other.ok());
    EXPECT_CONTAINS(other.error().message, "triangle 1 differs from the rest mesh's");
}

TEST(RepairMesh, BadInputIsAnErrorNotACrash) {
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, NAN, 0}};
    m.triangles = {{0, 1, 2}};
    EXPECT_CONTAINS(repairMesh(m).error().message, "vertex 2 has a non-finite coordinate");
    m.positions[2] = {0, 1, 0};
    m.triangles = {{0, 1, 5}};
    EXPECT_CONTAINS(repairMesh(m).error().message, "vertex index 5 out of range");
    m.triangles = {{0, 1, 1}};
    EXPECT_CONTAINS(repairMesh(m).error().message, "no triangles are left after the repair");
}

TEST(ReadLenient, SkipsWhatStrictReadsReject) {
    EXPECT_CONTAINS(strictError("created_by_header.ply"), "created_by_header.ply:3: unknown PLY header keyword 'Created'");
    const Repaired ply = repaired("created_by_header.ply");
    ASSERT_EQ(ply.warnings.size(), 1u);
    EXPECT_CONTAINS(ply.warnings[0], "created_by_header.ply:3: header line 'Created by Blender3D 247");
    EXPECT_CONTAINS(strictError("line_face.obj"), "line_face.obj:5: face has 2 vertices (at least 3 needed)");
    const Repaired line = repaired("line_face.obj");
    ASSERT_EQ(line.warnings.size(), 1u);
    EXPECT_CONTAINS(line.warnings[0], "line_face.obj:5: face has 2 vertices (at least 3 needed): skipped (a line)");
    EXPECT_EQ(line.mesh.triangles.size(), 1u);
}

TEST(ReadLenient, ConcavePolygonsAreEarClipped) {
    // an L-shaped hexagon whose fan from its first vertex (a reflex corner) folds over
    Result<TriangleMesh> fan = readMesh(kRepair + "concave_polygon.obj");
    ASSERT_TRUE(fan.ok());
    const Repaired clipped = repaired("concave_polygon.obj");
    ASSERT_EQ(clipped.warnings.size(), 1u);
    EXPECT_CONTAINS(clipped.warnings[0], "concave_polygon.obj:7: concave face of 6 vertices triangulated by ear clipping");
    const auto facing = [](const TriangleMesh& m) {
        uint32_t up = 0;
        for (const auto& t : m.triangles)
            up += glm::cross(m.positions[t[1]] - m.positions[t[0]], m.positions[t[2]] - m.positions[t[0]]).z > 0;
        return up;
    };
    EXPECT_LT(facing(*fan), 4u);
    EXPECT_EQ(facing(clipped.mesh), 4u);
    EXPECT_EQ(clipped.mesh.sourceFace, std::vector<uint32_t>(4, 0u));
}

TEST(HardEdges, SmoothingGroupsAndSplitNormalsMakeCreasesForFileAndAutoNormals) {
    for (const char* file : {"smoothing_groups.obj", "cube_split_normals.obj"}) {
        SCOPED_TRACE(file);
        const TriangleMesh cube = *readMesh(kRepair + file);
        Result<MeshTopology> topo = buildTopology(cube);
        ASSERT_TRUE(topo.ok());
        const auto edges = [&](NormalMode mode) {
            const std::vector<uint8_t> c = markCreases(cube, *topo, -1.0, mode);
            return std::count(c.begin(), c.end(), 1) / 2;
        };
        EXPECT_EQ(edges(NormalMode::Auto), 12);
        if (!cube.cornerNormals.empty()) {
            EXPECT_EQ(edges(NormalMode::File), 12);
        }
        EXPECT_EQ(edges(NormalMode::Angle), 0);
        EXPECT_EQ(edges(NormalMode::Loop), 0);
    }
}

} // namespace quintess::test
