// Crease marking, sectors and corner normals (file, angle, area, Loop via OpenSubdiv, sphere).
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "quintess/mesh_generators.h"
#include "quintess/mesh_topology.h"

namespace quintess::test {

namespace {

MeshTopology topologyOf(const TriangleMesh& m) {
    auto topo = buildTopology(m);
    EXPECT_TRUE(topo.ok()) << topo.error().message;
    return topo.ok() ? std::move(topo).value() : MeshTopology{};
}

std::vector<glm::dvec3> normalsOf(const TriangleMesh& m, const MeshTopology& topo, NormalMode mode,
                                  const std::vector<uint8_t>& creases = {}) {
    auto n = computeCornerNormals(m, topo, mode, creases);
    EXPECT_TRUE(n.ok()) << n.error().message;
    return n.ok() ? std::move(n).value() : std::vector<glm::dvec3>(3 * m.triangles.size());
}

double angle(const glm::dvec3& a, const glm::dvec3& b) {
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

// Largest angle between a corner normal and the direction from `centre` to its vertex.
double maxRadialError(const TriangleMesh& m, const std::vector<glm::dvec3>& normals, glm::dvec3 centre = {}) {
    double worst = 0;
    for (size_t c = 0; c < normals.size(); ++c)
        worst = std::max(worst, angle(normals[c], m.positions[m.triangles[c / 3][c % 3]] - centre));
    return worst;
}

// Mean of the vertices (the centre of a mesh sampled from a sphere).
glm::dvec3 centroid(const TriangleMesh& m) {
    glm::dvec3 c(0.0);
    for (const auto& p : m.positions) c += p;
    return c / double(m.positions.size());
}

// Corners of vertex v.
std::vector<uint32_t> cornersOf(const TriangleMesh& m, uint32_t v) {
    std::vector<uint32_t> out;
    for (uint32_t c = 0; c < 3 * m.triangles.size(); ++c)
        if (m.triangles[c / 3][c % 3] == v) out.push_back(c);
    return out;
}

} // namespace

TEST(Normals, CornersOfOneVertexShareOneNormalWithoutCreases) {
    const TriangleMesh m = makeTorus(10, 6, 1.0, 0.4, GridDiagonals::Alternating);
    const MeshTopology topo = topologyOf(m);
    for (NormalMode mode : {NormalMode::Angle, NormalMode::Area, NormalMode::Loop}) {
        const auto n = normalsOf(m, topo, mode);
        for (uint32_t v = 0; v < m.positions.size(); ++v)
            for (uint32_t c : cornersOf(m, v)) EXPECT_EQ(n[c], n[cornersOf(m, v)[0]]);
        for (const auto& x : n) EXPECT_NEAR(glm::length(x), 1.0, 1e-14);
    }
}

TEST(Normals, AngleAndAreaWeightedOnSpheresAreNearlyRadial) {
    // Icosahedron and octahedron: every fan is symmetric, so both weightings are exactly radial.
    for (const TriangleMesh& m : {makeIcosahedron(), makeOctahedron()}) {
        const MeshTopology topo = topologyOf(m);
        EXPECT_LT(maxRadialError(m, normalsOf(m, topo, NormalMode::Angle)), 1e-14) << m.sourceName;
        EXPECT_LT(maxRadialError(m, normalsOf(m, topo, NormalMode::Area)), 1e-14) << m.sourceName;
    }
    const TriangleMesh ico = makeIcosphere(3);
    const MeshTopology topo = topologyOf(ico);
    const double angleErr = maxRadialError(ico, normalsOf(ico, topo, NormalMode::Angle));
    const double areaErr = maxRadialError(ico, normalsOf(ico, topo, NormalMode::Area));
    std::printf("icosphere(3) max radial error: angle %.3g rad, area %.3g rad\n", angleErr, areaErr);
    // Measured 5.2e-3 and 1.18e-2 rad: the triangles shrink towards the 12 valence-5 vertices,
    // and angle weighting is the less sensitive of the two to that.
    EXPECT_LT(angleErr, 6e-3);
    EXPECT_LT(areaErr, 1.3e-2);
    EXPECT_LT(angleErr, areaErr);
}

TEST(Normals, CgalSphereAngleNormalsAreRadialToHalfADegree) {
    auto m = readMesh(QUINTESS_TEST_DATA_DIR "/meshes/cgal_sphere966.obj");
    ASSERT_TRUE(m.ok()) << m.error().message;
    const glm::dvec3 centre = centroid(*m);
    const MeshTopology topo = topologyOf(*m);
    const double err = maxRadialError(*m, normalsOf(*m, topo, NormalMode::Angle), centre);
    const double loopErr = maxRadialError(*m, normalsOf(*m, topo, NormalMode::Loop), centre);
    std::printf("cgal_sphere966 max radial error: angle %.3g deg, loop %.3g deg\n", err * 180 / M_PI, loopErr * 180 / M_PI);
    EXPECT_LT(err, 0.5 * M_PI / 180);
    EXPECT_LT(loopErr, 5.0 * M_PI / 180);
}

TEST(Normals, SphereWeightsAreExactOnSphereData) {
    // Max's weights are exact when a vertex's neighbours lie on a sphere through it, whatever
    // the triangle shapes; angle weighting is not (icosphere(3): 5.2e-3 rad above).
    const TriangleMesh ico = makeIcosphere(3);
    const MeshTopology icoTopo = topologyOf(ico);
    EXPECT_LT(maxRadialError(ico, normalsOf(ico, icoTopo, NormalMode::Sphere)), 1e-13);
    auto m = readMesh(QUINTESS_TEST_DATA_DIR "/meshes/cgal_sphere966.obj");
    ASSERT_TRUE(m.ok()) << m.error().message;
    const glm::dvec3 centre = centroid(*m);
    const MeshTopology topo = topologyOf(*m);
    const double sphereErr = maxRadialError(*m, normalsOf(*m, topo, NormalMode::Sphere), centre);
    const double angleErr = maxRadialError(*m, normalsOf(*m, topo, NormalMode::Angle), centre);
    std::printf("cgal_sphere966 max radial error: sphere %.3g deg, angle %.3g deg\n", sphereErr * 180 / M_PI,
                angleErr * 180 / M_PI);
    // measured 2e-4 deg (the file's coordinates have 6 digits) against 0.18 deg
    EXPECT_LT(sphereErr, 1e-3 * M_PI / 180);
    EXPECT_GT(angleErr, 100 * sphereErr);
    // a torus grid is not sphere data, but by symmetry Max's weights are exact there too
    const TriangleMesh torus = makeTorus(24, 12, 1.0, 0.4);
    const auto tn = normalsOf(torus, topologyOf(torus), NormalMode::Sphere);
    double torusErr = 0.0;
    for (size_t c = 0; c < tn.size(); ++c) {
        const glm::dvec3 p = torus.positions[torus.triangles[c / 3][c % 3]];
        const glm::dvec3 onAxis = glm::normalize(glm::dvec3(p.x, p.y, 0.0));
        torusErr = std::max(torusErr, angle(tn[c], p - onAxis));
    }
    EXPECT_LT(torusErr, 1e-12);
}

TEST(Normals, LoopOnFlatGridIsExactlyUpIncludingBoundary) {
    for (GridDiagonals d : {GridDiagonals::Alternating, GridDiagonals::Regular}) {
        const TriangleMesh g = makeGrid(6, 5, d);
        const auto n = normalsOf(g, topologyOf(g), NormalMode::Loop);
        for (const auto& x : n) {
            EXPECT_NEAR(x.x, 0.0, 1e-14);
            EXPECT_NEAR(x.y, 0.0, 1e-14);
            EXPECT_NEAR(x.z, 1.0, 1e-14);
        }
    }
}

TEST(Normals, LoopOnSymmetricSolidsIsRadialAndOnHeightFieldTiltsTheRightWay) {
    for (const TriangleMesh& m : {makeIcosahedron(), makeOctahedron(), makeTetrahedron()}) {
        const auto n = normalsOf(m, topologyOf(m), NormalMode::Loop);
        EXPECT_LT(maxRadialError(m, n), 1e-13) << m.sourceName;
    }
    // z = 0.3 x on a regular grid: a plane, reproduced exactly by Loop's limit.
    const TriangleMesh ramp = makeGrid(6, 6, GridDiagonals::Regular, [](double x, double) { return 0.3 * x; });
    const glm::dvec3 expected = glm::normalize(glm::dvec3(-0.3, 0, 1));
    for (const auto& x : normalsOf(ramp, topologyOf(ramp), NormalMode::Loop)) EXPECT_LT(angle(x, expected), 1e-13);
    // A high-valence fan (a paraboloid cap): the centre normal is up by symmetry.
    const TriangleMesh fan = makeFan(64, 2, 0.3);
    const auto nf = normalsOf(fan, topologyOf(fan), NormalMode::Loop);
    EXPECT_LT(angle(nf[0], glm::dvec3(0, 0, 1)), 1e-13);
}

TEST(Normals, CreasedCubeCornerHasThreeNormalsEqualToTheFaceNormals) {
    const TriangleMesh cube = makeCube();
    const MeshTopology topo = topologyOf(cube);
    const auto creases = markCreaseEdges(cube, topo, 30.0);
    uint32_t creaseHalfedges = 0;
    for (uint8_t c : creases) creaseHalfedges += c;
    EXPECT_EQ(creaseHalfedges, 24u);  // the 12 cube edges; the 6 face diagonals are flat
    uint32_t sectors = 0;
    computeCornerSectors(cube, topo, creases, &sectors);
    EXPECT_EQ(sectors, 24u);  // 8 corners x 3 faces
    for (NormalMode mode : {NormalMode::Angle, NormalMode::Area, NormalMode::Loop}) {
        const auto n = normalsOf(cube, topo, mode, creases);
        for (uint32_t v = 0; v < 8; ++v) {
            std::set<std::array<double, 3>> distinct;
            for (uint32_t c : cornersOf(cube, v)) {
                const glm::dvec3 x = n[c];
                distinct.insert({std::round(x.x * 1e9) / 1e9, std::round(x.y * 1e9) / 1e9, std::round(x.z * 1e9) / 1e9});
                // Each corner's normal is its own square's face normal.
                const auto& t = cube.triangles[c / 3];
                const glm::dvec3 face = glm::normalize(glm::cross(cube.positions[t[1]] - cube.positions[t[0]],
                                                                  cube.positions[t[2]] - cube.positions[t[0]]));
                EXPECT_LT(angle(x, face), 1e-13);
            }
            EXPECT_EQ(distinct.size(), 3u) << "vertex " << v;
        }
    }
    // Without creases (threshold above 90 degrees) every corner has one normal, the diagonal.
    const auto smooth = normalsOf(cube, topo, NormalMode::Angle, markCreaseEdges(cube, topo, 100.0));
    for (uint32_t c = 0; c < smooth.size(); ++c)
        EXPECT_LT(angle(smooth[c], cube.positions[cube.triangles[c / 3][c % 3]]), 1e-14);
}

TEST(Normals, SingleCreaseEndingAtAVertexDoesNotSplitIt) {
    // Fold a flat fan's centre along one spoke only: the centre has one sector.
    const TriangleMesh fan = makeFan(6, 2);
    const MeshTopology topo = topologyOf(fan);
    std::vector<uint8_t> creases(topo.twin.size(), 0);
    creases[0] = 1;  // half-edge 0: centre -> ring vertex 1
    creases[topo.twin[0]] = 1;
    uint32_t withCrease = 0, without = 0;
    computeCornerSectors(fan, topo, creases, &withCrease);
    computeCornerSectors(fan, topo, {}, &without);
    EXPECT_EQ(withCrease, without);
}

TEST(Normals, FileModeAveragesWithinSectorsAndCanSplitAtFileHardEdges) {
    // Two triangles of a folded square with per-face normals (a hard edge in the file).
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0.5}, {0, 1, 0}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    const glm::dvec3 a = glm::normalize(glm::dvec3(0, -0.5, 1)), b = glm::normalize(glm::dvec3(0.5, 0, 1));
    m.cornerNormals = {a, a, a, b, b, b};
    const MeshTopology topo = topologyOf(m);
    const auto averaged = normalsOf(m, topo, NormalMode::File);
    EXPECT_LT(angle(averaged[0], glm::normalize(a + b)), 1e-15);
    EXPECT_EQ(averaged[0], averaged[3]);
    std::vector<uint8_t> creases;
    markFileNormalCreases(m, topo, creases);
    const auto split = normalsOf(m, topo, NormalMode::File, creases);
    EXPECT_LT(angle(split[0], a), 1e-15);
    EXPECT_LT(angle(split[3], b), 1e-15);
    // Auto picks the file normals.
    EXPECT_EQ(normalsOf(m, topo, NormalMode::Auto), averaged);
}

TEST(Normals, FileModeWithoutFileNormalsIsAnError) {
    const TriangleMesh m = makeOctahedron();
    auto n = computeCornerNormals(m, topologyOf(m), NormalMode::File, {});
    ASSERT_FALSE(n.ok());
    EXPECT_NE(n.error().message.find("octahedron: normals from the file were requested, but the file has none"),
              std::string::npos);
    // Auto falls back to angle weighting.
    auto autoNormals = computeCornerNormals(m, topologyOf(m), NormalMode::Auto, {});
    ASSERT_TRUE(autoNormals.ok());
    EXPECT_LT(maxRadialError(m, *autoNormals), 1e-14);
}

TEST(Normals, FileNormalsThatCancelAreReported) {
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    const glm::dvec3 up(0, 0, 1);
    m.cornerNormals = {up, up, up, -up, -up, -up};
    auto n = computeCornerNormals(m, topologyOf(m), NormalMode::File, {});
    ASSERT_FALSE(n.ok());
    EXPECT_NE(n.error().message.find("the file normals around vertex 0 cancel out"), std::string::npos) << n.error().message;
}

namespace {

// 1-ring of an interior vertex in fan-walk order (counter-clockwise seen from outside).
std::vector<glm::dvec3> oneRing(const TriangleMesh& m, const MeshTopology& topo, uint32_t v) {
    std::vector<glm::dvec3> ring;
    uint32_t h = topo.vertexHalfedge[v];
    do {
        ring.push_back(m.positions[halfedgeTarget(m, h)]);
        h = topo.nextAroundOrigin(h);
    } while (h != kNoHalfedge && h != topo.vertexHalfedge[v]);
    return ring;
}

} // namespace

TEST(Normals, LoopMatchesTheClosedFormInteriorTangentsOnAPerturbedSphere) {
    // Loop limit tangents at an interior vertex of valence n (Hoppe et al. 1994, eq. for the
    // tangent masks): t1 = sum cos(2 pi i/n) p_i, t2 = sum sin(2 pi i/n) p_i over the 1-ring in
    // counter-clockwise order; the normal is t1 x t2. Computed here without OpenSubdiv.
    TriangleMesh m = makeIcosphere(2);
    perturbVertices(m, 0.03, 11);
    const MeshTopology topo = topologyOf(m);
    const auto loop = normalsOf(m, topo, NormalMode::Loop);
    double worst = 0;
    for (uint32_t v = 0; v < m.positions.size(); ++v) {
        const auto ring = oneRing(m, topo, v);
        glm::dvec3 t1(0.0), t2(0.0);
        for (size_t i = 0; i < ring.size(); ++i) {
            const double a = 2 * M_PI * double(i) / double(ring.size());
            t1 += std::cos(a) * ring[i];
            t2 += std::sin(a) * ring[i];
        }
        worst = std::max(worst, angle(loop[topo.vertexHalfedge[v]], glm::normalize(glm::cross(t1, t2))));
    }
    EXPECT_LT(worst, 1e-12);
}

TEST(Normals, LoopOnPole64IsOutwardAndPerpendicularToTheBoundaryCurve) {
    auto m = readMesh(QUINTESS_TEST_DATA_DIR "/meshes/loop_pole64.obj");
    ASSERT_TRUE(m.ok());
    const MeshTopology topo = topologyOf(*m);
    const auto loop = normalsOf(*m, topo, NormalMode::Loop);
    const auto angleWeighted = normalsOf(*m, topo, NormalMode::Angle);
    double worstDeviation = 0, worstBoundaryDot = 0;
    for (uint32_t v = 0; v < m->positions.size(); ++v) {
        const uint32_t h = topo.vertexHalfedge[v];
        worstDeviation = std::max(worstDeviation, angle(loop[h], angleWeighted[h]));
        if (!topo.isBoundaryVertex[v]) continue;
        // Boundary limit curve (cubic B-spline with EDGE_AND_CORNER) has tangent p_next - p_prev.
        const glm::dvec3 next = m->positions[halfedgeTarget(*m, h)];
        uint32_t last = h;
        while (topo.nextAroundOrigin(last) != kNoHalfedge) last = topo.nextAroundOrigin(last);
        const glm::dvec3 prev = m->positions[halfedgeOrigin(*m, MeshTopology::prev(last))];
        worstBoundaryDot = std::max(worstBoundaryDot, std::abs(glm::dot(loop[h], glm::normalize(next - prev))));
    }
    std::printf("loop_pole64: Loop vs angle-weighted normals differ by up to %.2f deg\n", worstDeviation * 180 / M_PI);
    EXPECT_LT(worstBoundaryDot, 1e-12);
    EXPECT_LT(worstDeviation, 8 * M_PI / 180);  // measured 6.0 degrees
}

// At vertex 0 of CGAL's corner_with_sharp_edge.off OpenSubdiv's two Loop limit tangents are
// parallel (no tangent plane from the masks); that was an error, and now the corner takes the
// angle-weighted normal of its sector. Elsewhere the Loop normals are untouched.
TEST(Normals, LoopFallsBackToAngleWeightedWhereTheLimitTangentsAreParallel) {
    auto m = readMesh(QUINTESS_TEST_DATA_DIR "/meshes/cgal_corner_with_sharp_edge.off");
    ASSERT_TRUE(m.ok()) << m.error().message;
    auto topo = buildTopology(*m);
    ASSERT_TRUE(topo.ok());
    auto loop = computeCornerNormals(*m, *topo, NormalMode::Loop, {});
    ASSERT_TRUE(loop.ok()) << loop.error().message;
    auto angle = computeCornerNormals(*m, *topo, NormalMode::Angle, {});
    ASSERT_TRUE(angle.ok());
    int atZero = 0, differ = 0;
    for (size_t c = 0; c < loop->size(); ++c) {
        if (m->triangles[c / 3][c % 3] == 0) {
            ++atZero;
            EXPECT_LT(glm::length((*loop)[c] - (*angle)[c]), 1e-12) << c;
        } else if (glm::length((*loop)[c] - (*angle)[c]) > 1e-6) {
            ++differ;
        }
    }
    EXPECT_GT(atZero, 0);
    EXPECT_GT(differ, 0);  // the other vertices keep their Loop normals
}

TEST(Normals, ModeNamesRoundTrip) {
    for (NormalMode m : {NormalMode::Auto, NormalMode::File, NormalMode::Angle, NormalMode::Area, NormalMode::Loop,
                         NormalMode::Sphere}) {
        auto parsed = parseNormalMode(normalModeName(m));
        ASSERT_TRUE(parsed.ok());
        EXPECT_EQ(*parsed, m);
    }
    auto bad = parseNormalMode("phong");
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error().message, "unknown normal mode 'phong' (expected auto, file, angle, area, loop or sphere)");
}

TEST(Normals, LoopWithACreaseLineEndingInsideTheMesh) {
    // Crease flags along one spoke of a 2-ring fan: the centre is a dart (1 crease edge: one
    // sector, the smooth rule), first-ring vertex 1 has 2 crease edges (2 sectors), outer vertex
    // 7 is a boundary vertex split by 1 crease. On a flat fan every normal is still exactly up.
    const TriangleMesh flat = makeFan(6, 2);
    const MeshTopology topo = topologyOf(flat);
    std::vector<uint8_t> creases(topo.twin.size(), 0);
    for (uint32_t h = 0; h < topo.twin.size(); ++h) {
        const uint32_t a = halfedgeOrigin(flat, h), b = halfedgeTarget(flat, h);
        if ((std::min(a, b) == 0 && std::max(a, b) == 1) || (std::min(a, b) == 1 && std::max(a, b) == 7)) creases[h] = 1;
    }
    uint32_t sectors = 0;
    computeCornerSectors(flat, topo, creases, &sectors);
    EXPECT_EQ(sectors, flat.positions.size() + 2);
    for (const auto& n : normalsOf(flat, topo, NormalMode::Loop, creases)) EXPECT_LT(angle(n, glm::dvec3(0, 0, 1)), 1e-14);
    // On a paraboloid cap the dart centre keeps the smooth (uncreased) Loop normal.
    const TriangleMesh cap = makeFan(6, 2, 0.4);
    const auto creased = normalsOf(cap, topo, NormalMode::Loop, creases);
    const auto smooth = normalsOf(cap, topo, NormalMode::Loop);
    for (uint32_t c : cornersOf(cap, 0)) EXPECT_LT(angle(creased[c], smooth[c]), 1e-15);
    std::set<std::array<double, 3>> atVertex1;
    for (uint32_t c : cornersOf(cap, 1)) atVertex1.insert({creased[c].x, creased[c].y, creased[c].z});
    EXPECT_EQ(atVertex1.size(), 2u);
}

} // namespace quintess::test
