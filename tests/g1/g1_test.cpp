// G1 quintic construction: exact G1 on every mesh kind the paper's construction fails on, and
// shape on sphere data. Every test builds, then measures with checkG1Table (which re-derives
// everything from the patches).
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "quintess/evaluate.h"
#include "quintess/g1_quintic.h"
#include "quintess/mesh.h"
#include "quintess/mesh_generators.h"

#include "g1_built.h"

namespace quintess::test {

namespace {

// Bounds every exact-G1 test asserts (the contract) and the excursion bound we state:
// no control point further than 0.75 of its triangle's longest edge from the flat triangle.
constexpr double kG1Angle = 1e-9, kC0Gap = 1e-12, kInterp = 1e-12, kNormal = 1e-9;
constexpr double kExcursion = 0.75;
// The yardstick on cgal_sphere966 (angle-weighted normals): no worse than PN triangles'
// 6.0e-5 R, normal error no worse than 0.52 deg. Measured 5.23e-5 R and 0.225 deg; the Arc
// length rule alone reaches 7.0e-5 R and 0.40 deg.
constexpr double kSphere966Radial = 6.0e-5, kSphere966NormalDeg = 0.30;


void expectExactG1(const Built& b, double excursion = kExcursion) {
    EXPECT_LE(b.check.g1MaxAngleRad, kG1Angle);
    EXPECT_LE(b.check.c0MaxGap, kC0Gap);
    EXPECT_LE(b.check.interpMaxError, kInterp);
    EXPECT_LE(b.check.normalMaxAngleRad, kNormal);
    EXPECT_LE(b.check.g1Residual, 1e-9);
    EXPECT_LE(b.build.g1Residual, 1e-9);
    EXPECT_LE(b.check.maxExcursion, excursion);
    // the surface lies in the convex hull of its control points' changes (to rounding, on flat
    // meshes)
    EXPECT_LE(b.check.surfaceExcursion, b.check.maxExcursion + 1e-12);
    std::printf("    g1 %.2e rad  c0 %.1e  interp %.1e  normal %.1e  residual %.1e/%.1e  "
                "excursion %.3f (surface %.3f)  X %u  quad %u  iters %u\n",
                b.check.g1MaxAngleRad, b.check.c0MaxGap, b.check.interpMaxError,
                b.check.normalMaxAngleRad, b.check.g1Residual, b.build.g1Residual,
                b.check.maxExcursion, b.check.surfaceExcursion, b.check.xVertices,
                b.build.quadraticEdges, b.build.iterations);
}

// Max radial deviation / R and max normal error (rad) against the sphere, sampled at the 136
// points (i, j)/15 of every patch (the yardstick of docs/CONCEPTS.md).
struct SphereError {
    double radial = 0.0, normal = 0.0;
};
SphereError sphereError(const PatchTable& table, const glm::dvec3& centre, double R) {
    SphereError e;
    for (uint32_t p = 0; p < table.patchCount(); ++p)
        for (int i = 0; i <= 15; ++i)
            for (int j = 0; i + j <= 15; ++j) {
                const PatchSample s = evaluatePatch(table, {p, i / 15.0, j / 15.0}, 1);
                const glm::dvec3 d = s.position - centre;
                const double rad = std::abs(glm::length(d) - R) / R;
                e.radial = std::max(e.radial, rad);
                const glm::dvec3 n = glm::cross(s.du, s.dv);
                e.normal = std::max(e.normal, std::atan2(glm::length(glm::cross(n, d)), glm::dot(n, d)));
            }
    return e;
}

} // namespace

namespace {
std::string sharedMesh(const char* name) {
    const char* dir = std::getenv("QUINTESS_SHARED_MESHES");
    return std::string(dir ? dir : QUINTESS_TEST_DATA_DIR "/meshes") + "/" + name;
}
} // namespace


namespace {
double sphereRadius(const TriangleMesh& mesh, glm::dvec3& centre) {
    centre = glm::dvec3(0.0);
    for (const auto& p : mesh.positions) centre += p;
    centre /= double(mesh.positions.size());
    double R = 0.0;
    for (const auto& p : mesh.positions) R += glm::length(p - centre);
    return R / double(mesh.positions.size());
}

TriangleMesh heightGrid() {
    return makeGrid(8, 8, GridDiagonals::Alternating,
                    [](double x, double y) { return 0.3 * std::sin(2.0 * x) * std::cos(1.5 * y); });
}
} // namespace

TEST(G1Build, Icosahedron) {
    Built b = buildOrDie(makeIcosahedron());
    expectExactG1(b);
    EXPECT_EQ(b.check.xVertices, 0u);
    const SphereError e = sphereError(b.table, glm::dvec3(0.0), 1.0);
    std::printf("    icosahedron: radial %.3e R, normal %.3f deg\n", e.radial, e.normal * 180 / M_PI);
    EXPECT_LE(e.radial, 2e-3);  // measured 1.24e-3
}

TEST(G1Build, Icosphere2) {
    Built b = buildOrDie(makeIcosphere(2));
    expectExactG1(b);
    const SphereError e = sphereError(b.table, glm::dvec3(0.0), 1.0);
    std::printf("    icosphere(2): radial %.3e R, normal %.3f deg\n", e.radial, e.normal * 180 / M_PI);
    EXPECT_LE(e.radial, 3e-4);  // measured 2.2e-4 (9.6e-4 with the Arc rule)
}

// solverThreads changes only how the factorisation runs: the same patches to the accuracy of the
// minimiser (the refinement stops at stationarity 1e-6, so two factorisations that differ only
// in rounding may give points 1e-7 apart: 1.3e-7 measured on icosphere(2); refining to 1e-9
// made them 7e-16 apart but cost 12% of an 82k-face build), and
// OpenBLAS's process-wide thread count is what it was before the build. Without OpenBLAS (or
// without CHOLMOD) only the first half applies.
TEST(G1Build, SolverThreadsKeepTheResultAndRestoreTheBlasSetting) {
    const auto get = reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
    const auto set = reinterpret_cast<void (*)(int)>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
    if (get && set) set(2);
    const TriangleMesh mesh = makeIcosphere(2);
    G1Options one, environment;
    one.solverThreads = 1;
    environment.solverThreads = 0;
    const Result<PatchTable> a = buildG1Patches(mesh, one);
    if (get && set) {
        EXPECT_EQ(get(), 2);
    }
    const Result<PatchTable> b = buildG1Patches(mesh, environment);
    ASSERT_TRUE(a.ok() && b.ok());
    ASSERT_EQ(a->controlPoints.size(), b->controlPoints.size());
    double diff = 0.0;
    for (size_t i = 0; i < a->controlPoints.size(); ++i)
        diff = std::max(diff, glm::length(a->controlPoints[i] - b->controlPoints[i]));
    std::printf("    solverThreads 1 vs 2: patches %.2e apart\n", diff);
    EXPECT_LE(diff, 1e-6);  // the icosphere has radius 1
    if (get && set) {
        EXPECT_EQ(get(), 2);
    }
}

TEST(G1Build, OctahedronHasSixXVertices) {
    Built b = buildOrDie(makeOctahedron());
    expectExactG1(b);
    EXPECT_EQ(b.build.xVertices, 6u);
    EXPECT_EQ(b.check.xVertices, 6u);
}

TEST(G1Build, SkewOctahedronWithFileNormals) {
    Result<TriangleMesh> mesh = readMesh(QUINTESS_TEST_DATA_DIR "/g1/skew_octahedron.obj");
    ASSERT_TRUE(mesh.ok()) << mesh.error().message;
    ASSERT_FALSE(mesh->cornerNormals.empty());
    // Its vertices are 17-34 degrees away from X; snapping them (up to 0.6 rad) keeps the
    // excursion at 0.48; with the default 0.2 rad it would be 3.6 edge lengths.
    G1Options options;  // normals Auto = the file's normals
    options.xVertexTolerance = 0.6;
    Built b = buildOrDie(*mesh, options);
    expectExactG1(b);
    EXPECT_EQ(b.check.xVertices, 6u);
    // the given normals, not face-derived ones, are reproduced
    for (size_t c = 0; c < mesh->cornerNormals.size(); ++c)
        EXPECT_LE(glm::length(b.table.source.cornerNormals[c] - glm::normalize(mesh->cornerNormals[c])), 1e-12);
}

TEST(G1Build, TriangulatedCube) {
    Built b = buildOrDie(makeCube());
    expectExactG1(b);
}

TEST(G1Build, Tetrahedron) {  // valence 3 everywhere
    Built b = buildOrDie(makeTetrahedron());
    expectExactG1(b);
}

TEST(G1Build, TorusGrid) {
    Built b = buildOrDie(makeTorus(12, 8));
    expectExactG1(b);
}

TEST(G1Build, TorusAlternatingDiagonals) {  // valence 4 (X) and 8
    Built b = buildOrDie(makeTorus(12, 8, 1.0, 0.4, GridDiagonals::Alternating));
    expectExactG1(b);
    EXPECT_GT(b.check.xVertices, 0u);
}

TEST(G1Build, FlatGridAlternatingDiagonals) {
    Built b = buildOrDie(makeGrid(6, 6, GridDiagonals::Alternating));
    expectExactG1(b);
    EXPECT_GT(b.check.xVertices, 0u);
    // a plane stays a plane
    for (const glm::dvec4& p : b.table.controlPoints) EXPECT_NEAR(p.z, 0.0, 1e-12);
}

TEST(G1Build, HeightFieldGridAlternatingDiagonals) {
    Built b = buildOrDie(heightGrid());
    expectExactG1(b);
}

TEST(G1Build, NearXVertex) {
    // an X vertex of the height field moved by 1e-3 and by 1e-7 (in and out of plane)
    for (double amount : {1e-3, 1e-7}) {
        TriangleMesh mesh = heightGrid();
        const uint32_t v = 4 * 9 + 3;  // (i, j) = (3, 4): i + j odd, valence 4
        mesh.positions[v] += amount * glm::dvec3(0.8, -0.6, 0.5);
        Built b = buildOrDie(mesh);
        std::printf("    perturbed by %g:\n", amount);
        expectExactG1(b);
    }
}

TEST(G1Build, PerturbedSphere) {
    TriangleMesh mesh = makeIcosphere(2);
    perturbVertices(mesh, 0.02, 7);
    Built b = buildOrDie(mesh);
    expectExactG1(b);
}

// Heavy noise on a unit icosphere(2) (edges ~0.27 long; offsets up to 0.1 and 0.2 per
// coordinate) folds fans over themselves and makes cap and needle corners and kinked creases:
// every seed must still be exactly G1, with and without creases at 40 deg. Measured: G1 <= 3e-12
// rad, excursion up to 1.41 edge lengths at 0.2 (5.1 with nu = 1 in the scalar functions).
TEST(G1Build, HeavilyPerturbedSpheres) {
    int built = 0;
    for (uint32_t seed = 1; seed <= 12; ++seed)
        for (double amount : {0.1, 0.2})
            for (double crease : {-1.0, 40.0}) {
                TriangleMesh mesh = makeIcosphere(2);
                perturbVertices(mesh, amount, seed);
                G1Options options;
                options.creaseAngleDegrees = crease;
                G1BuildReport report;
                Result<PatchTable> r = buildG1Patches(mesh, options, &report);
                if (!r.ok()) {
                    ADD_FAILURE() << "seed " << seed << " amount " << amount << " crease " << crease << ": "
                                  << r.error().message;
                    continue;
                }
                const G1CheckReport c = checkG1Table(*r);
                EXPECT_LE(c.g1MaxAngleRad, kG1Angle) << seed << " " << amount << " " << crease;
                EXPECT_LE(c.normalMaxAngleRad, kNormal) << seed << " " << amount << " " << crease;
                EXPECT_LE(c.c0MaxGap, kC0Gap);
                EXPECT_LE(c.maxExcursion, 2.0) << seed << " " << amount << " " << crease;
                std::printf("    seed %2u amount %.1f crease %4.0f: g1 %.1e normal %.1e excursion %.2f spread %u "
                            "kinks %u folded %u\n", seed, amount, crease, c.g1MaxAngleRad,
                            c.normalMaxAngleRad, c.maxExcursion, report.spreadFans, report.creaseKinks,
                            report.foldedVertices);
                ++built;
            }
    EXPECT_EQ(built, 48);
}

// Two of 2880 fuzzed meshes (grids, tori, fans, icospheres; offsets up to 4 cells; three normal
// modes; creases at 20 and 60 deg) that were not G1: a boundary fan folded over itself, whose two
// boundary edges projected onto nearly one direction (the boundary directions may now turn), and
// a valence-4 vertex with only one pair of cross tangents snapped opposite (a singular twist
// system without the X treatment: snapping is now all four or none).
TEST(G1Build, HeavilyPerturbedGrids) {
    struct Case {
        uint32_t seed;
        double amount;
        NormalMode normals;
    };
    for (const Case& c : {Case{2, 1.0, NormalMode::Area}, Case{2, 1.0, NormalMode::Loop},
                          Case{9, 0.6, NormalMode::Angle}}) {
        TriangleMesh mesh = makeGrid(6, 6, GridDiagonals::Alternating);
        perturbVertices(mesh, c.amount, c.seed);
        G1Options options;
        options.normals = c.normals;
        std::printf("    seed %u amount %.1f:\n", c.seed, c.amount);
        expectExactG1(buildOrDie(mesh, options), 3.0);  // measured 1.72, 1.78, 2.05
    }
}

TEST(G1Build, Valence3And64And360Fans) {
    for (uint32_t valence : {3u, 64u, 360u}) {
        Built b = buildOrDie(makeFan(valence, 2, 0.3));
        std::printf("    valence %u:\n", valence);
        expectExactG1(b);
    }
}

TEST(G1Build, BoundaryCurvesAreCubicHermite) {
    Built b = buildOrDie(makeFan(5, 1, 0.4));  // one ring: every outer edge is a boundary
    expectExactG1(b);
    for (uint32_t t = 0; t < b.table.patchCount(); ++t)
        for (uint32_t e = 0; e < 3; ++e) {
            if (!(b.table.edges[3 * t + e].flags & kEdgeBoundary)) continue;
            // the degree-elevated cubic has a zero third difference along the curve
            glm::dvec3 c[6];
            for (int m = 0; m <= 5; ++m) {
                int n[3] = {0, 0, 0};
                n[e] = 5 - m, n[(e + 1) % 3] = m;
                c[m] = glm::dvec3(b.table.point(t, quinticIndex(uint32_t(n[1]), uint32_t(n[2]))));
            }
            const glm::dvec3 d4 = c[0] - 4.0 * c[1] + 6.0 * c[2] - 4.0 * c[3] + c[4];
            const glm::dvec3 d4b = c[1] - 4.0 * c[2] + 6.0 * c[3] - 4.0 * c[4] + c[5];
            EXPECT_LE(glm::length(d4), 1e-12);
            EXPECT_LE(glm::length(d4b), 1e-12);
        }
}

TEST(G1Build, CreasedCube) {
    G1Options options;
    options.creaseAngleDegrees = 30.0;
    Built b = buildOrDie(makeCube(), options);
    expectExactG1(b);
    uint32_t creaseEdges = 0;
    for (const PatchEdge& e : b.table.edges) creaseEdges += (e.flags & kEdgeCrease) ? 1 : 0;
    EXPECT_EQ(creaseEdges, 24u);  // 12 cube edges, seen from both sides
    EXPECT_EQ(b.build.creaseKinks, 0u);  // three creases meet at each corner, 90 deg apart
    // the face diagonals are G1 and the faces stay flat
    for (const glm::dvec4& p : b.table.controlPoints)
        EXPECT_NEAR(std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}), 1.0, 1e-12);
}

TEST(G1Build, SharedMeshes) {
    for (const char* name : {"loop_toroidal_tet.obj", "loop_pole64.obj", "catmark_torus_quads.obj",
                             "cgal_mushroom.obj"}) {
        Result<TriangleMesh> mesh = readMesh(sharedMesh(name));
        ASSERT_TRUE(mesh.ok()) << mesh.error().message;
        Built b = buildOrDie(*mesh);
        std::printf("    %s (%zu triangles):\n", name, mesh->triangles.size());
        expectExactG1(b);
    }
}

TEST(G1Build, Sphere966Shape) {
    Result<TriangleMesh> mesh = readMesh(sharedMesh("cgal_sphere966.obj"));
    ASSERT_TRUE(mesh.ok()) << mesh.error().message;
    G1Options options;
    options.normals = NormalMode::Angle;
    Built b = buildOrDie(*mesh, options);
    expectExactG1(b);
    glm::dvec3 centre;
    const double R = sphereRadius(*mesh, centre);
    const SphereError e = sphereError(b.table, centre, R);
    std::printf("    sphere966: radial %.3e R, normal %.3f deg (PN triangles: 6.0e-5 R, 0.65 deg)\n",
                e.radial, e.normal * 180 / M_PI);
    EXPECT_LE(e.radial, kSphere966Radial);
    EXPECT_LE(e.normal * 180 / M_PI, kSphere966NormalDeg);
}

// The Fitted length rule (the default for estimated normals) against the Arc rule: it removes
// most of the bulge that the leaning angle-weighted normals of sphere data cause, is a no-op
// where the reference agrees with the normals (exact normals) and where no vertex is
// near-umbilic (a torus grid), and Auto means Arc for file normals.
TEST(G1Build, FittedTangentLengths) {
    Result<TriangleMesh> sphere = readMesh(sharedMesh("cgal_sphere966.obj"));
    ASSERT_TRUE(sphere.ok()) << sphere.error().message;
    glm::dvec3 centre;
    const double R = sphereRadius(*sphere, centre);
    G1Options arc, fitted;
    arc.normals = fitted.normals = NormalMode::Angle;
    arc.tangentLengths = TangentLengths::Arc;
    fitted.tangentLengths = TangentLengths::Fitted;
    const Built a = buildOrDie(*sphere, arc), f = buildOrDie(*sphere, fitted);
    expectExactG1(a);
    expectExactG1(f);
    const SphereError ea = sphereError(a.table, centre, R), ef = sphereError(f.table, centre, R);
    std::printf("    sphere966 arc: radial %.3e R, normal %.3f deg; fitted: %.3e R, %.3f deg\n", ea.radial,
                ea.normal * 180 / M_PI, ef.radial, ef.normal * 180 / M_PI);
    EXPECT_LT(ef.radial, 0.85 * ea.radial);  // measured 0.78
    EXPECT_LT(ef.normal, 0.7 * ea.normal);   // measured 0.57

    // exact (radial) normals: the reference agrees, the factors are 1 to rounding
    TriangleMesh exact = makeIcosphere(2);
    exact.cornerNormals.resize(3 * exact.triangles.size());
    for (size_t c = 0; c < exact.cornerNormals.size(); ++c)
        exact.cornerNormals[c] = glm::normalize(exact.positions[exact.triangles[c / 3][c % 3]]);
    G1Options fileArc, fileFitted, fileAuto;
    fileArc.tangentLengths = TangentLengths::Arc;
    fileFitted.tangentLengths = TangentLengths::Fitted;
    const Built xa = buildOrDie(exact, fileArc), xf = buildOrDie(exact, fileFitted);
    double diff = 0.0;
    for (size_t i = 0; i < xa.table.controlPoints.size(); ++i)
        diff = std::max(diff, glm::length(xa.table.controlPoints[i] - xf.table.controlPoints[i]));
    std::printf("    exact normals: arc and fitted patches %.2e apart\n", diff);
    EXPECT_LE(diff, 1e-6);  // the solve's accuracy (see SolverThreadsKeepTheResult...)

    // file normals: Auto is Arc, bit for bit; Fitted changes them where they differ from Max's
    Result<TriangleMesh> skew = readMesh(QUINTESS_TEST_DATA_DIR "/g1/skew_octahedron.obj");
    ASSERT_TRUE(skew.ok()) << skew.error().message;
    G1Options skewOptions;
    skewOptions.xVertexTolerance = 0.6;
    G1Options skewArc = skewOptions, skewFitted = skewOptions;
    skewArc.tangentLengths = TangentLengths::Arc;
    skewFitted.tangentLengths = TangentLengths::Fitted;
    const Built sAuto = buildOrDie(*skew, skewOptions), sArc = buildOrDie(*skew, skewArc);
    const Built sFitted = buildOrDie(*skew, skewFitted);
    EXPECT_EQ(sAuto.table.controlPoints, sArc.table.controlPoints);
    EXPECT_NE(sFitted.table.controlPoints, sArc.table.controlPoints);

    // a torus grid has no near-umbilic vertex (normal curvatures 1/r and 1/(R + r) or of both
    // signs): Fitted is Arc bit for bit
    const TriangleMesh torus = makeTorus(24, 12, 1.0, 0.4);
    const Built ta = buildOrDie(torus, arc), tf = buildOrDie(torus, fitted);
    EXPECT_EQ(ta.table.controlPoints, tf.table.controlPoints);
}

// A fold: grid vertex 24 pushed past its right neighbour, so that triangles of the fans around
// it face away from their vertices' angle-weighted normals (up to 104 deg). Interpolating those
// normals would turn the patches over at those corners (normal and G1 angles of pi in the
// check, as on four corners of CGAL's armadillo); the estimated normals are tilted instead, and
// file normals that fold are an error naming the vertex and the triangle.
TEST(G1Build, FoldedFansTiltEstimatedNormalsAndRejectFileNormals) {
    TriangleMesh fold = makeGrid(6, 6, GridDiagonals::Regular);
    fold.positions[3 * 7 + 3] += glm::dvec3(0.45, 0.0, 0.3);
    const Built b = buildOrDie(fold);
    expectExactG1(b);
    EXPECT_EQ(b.build.tiltedNormals, 2u);
    EXPECT_EQ(buildOrDie(makeGrid(6, 6, GridDiagonals::Regular)).build.tiltedNormals, 0u);

    const Result<MeshTopology> topo = buildTopology(fold);
    ASSERT_TRUE(topo.ok());
    Result<std::vector<glm::dvec3>> angle = computeCornerNormals(fold, *topo, NormalMode::Angle, {});
    ASSERT_TRUE(angle.ok());
    fold.cornerNormals = *angle;
    const Result<PatchTable> file = buildG1Patches(fold);  // auto = file normals
    ASSERT_FALSE(file.ok());
    EXPECT_NE(file.error().message.find("the file normal of vertex 17: the normal of triangle 31"),
              std::string::npos) << file.error().message;
    EXPECT_NE(file.error().message.find("fold"), std::string::npos) << file.error().message;
    G1Options estimated;
    estimated.normals = NormalMode::Angle;
    expectExactG1(buildOrDie(fold, estimated));

    // pushed further (0.9 cells), no normal faces all the triangles of vertex 24's fan by 2 deg:
    // the build keeps the estimate (which they all face, by 1.2 deg) and reports it
    TriangleMesh overFolded = makeGrid(6, 6, GridDiagonals::Regular);
    overFolded.positions[3 * 7 + 3] += glm::dvec3(0.9, 0.0, 0.05);
    const Built o = buildOrDie(overFolded);
    EXPECT_EQ(o.build.foldedVertices, 1u);
    expectExactG1(o, 1.0);
    // past its neighbour (1.3 cells, nearly flat), fans fold over themselves: triangles face
    // away from every normal, and projected tangents would turn those patch corners over. Their
    // tangent directions are spread out around the normal instead, and the surface is exactly
    // G1 with its normals interpolated.
    TriangleMesh past = makeGrid(6, 6, GridDiagonals::Regular);
    past.positions[3 * 7 + 3] += glm::dvec3(1.3, 0.0, 0.05);
    const Built p = buildOrDie(past);
    EXPECT_EQ(p.build.foldedVertices, 4u);
    EXPECT_EQ(p.build.spreadFans, 2u);
    expectExactG1(p, 1.25);
    EXPECT_EQ(b.build.foldedVertices, 0u);
    // folded flat (no lift), the angle-weighted normals of vertex 24 cancel: an error that says so
    TriangleMesh flat = makeGrid(6, 6, GridDiagonals::Regular);
    flat.positions[3 * 7 + 3] += glm::dvec3(0.6, 0.0, 0.0);
    const Result<PatchTable> flatResult = buildG1Patches(flat);
    ASSERT_FALSE(flatResult.ok());
    EXPECT_NE(flatResult.error().message.find("triangle normals around vertex 24 cancel out"), std::string::npos)
            << flatResult.error().message;
}

// A valence-3 vertex with a 170 deg corner: the two cross tangents of its third edge are 10 deg
// from opposite, within the X snapping tolerance. Snapping them (as at valence-4 X vertices)
// would make that corner flat, a patch corner with du x dv = 0 and a flipped normal (found on
// CGAL's helmet.off: G1 angle 3.1 rad); at valence 3 they are left as they are.
TEST(G1Build, Valence3WithANearlyFlatCornerIsNotSnapped) {
    TriangleMesh mesh;
    mesh.positions = {{0, 0, 0}, {2, 0, 0}, {1, 1.7, 0}, {1, 0.09, 0.05}};
    mesh.triangles = {{0, 1, 3}, {1, 2, 3}, {2, 0, 3}};
    const Built b = buildOrDie(mesh);
    expectExactG1(b);
    EXPECT_EQ(b.build.xVertices, 0u);
}

// A flat boundary fan that nearly closes (350 deg in three corners) with a corner of 179.98 deg:
// its projected corner is degenerate, so its free direction is spread out, but the 350 deg
// between its two boundary edges is within a spread fan's reach (below 360 - 1 deg). The
// boundary edges' directions must stay where their projections are (here the chords, the
// mesh being flat), so the boundary curves leave the vertex along the boundary edges.
TEST(G1Build, NearlyClosedBoundaryFanKeepsItsBoundaryDirections) {
    const double degrees[] = {0.0, 179.98, 270.0, 350.0};
    TriangleMesh mesh;
    mesh.positions = {{0, 0, 0}};
    for (const double a : degrees)
        mesh.positions.push_back({std::cos(a * M_PI / 180.0), std::sin(a * M_PI / 180.0), 0.0});
    mesh.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}};
    const Built b = buildOrDie(mesh);
    EXPECT_EQ(b.build.spreadFans, 3u);  // vertex 0, and the sliver's other two corners
    expectExactG1(b, 3.0);
    // the patch corners at vertex 0 on its boundary edges (to 1 and to 4): the boundary curve's
    // second control point must lie on the edge's line
    const PatchTable& t = b.table;
    const uint32_t corners[3] = {quinticIndex(0, 0), quinticIndex(5, 0), quinticIndex(0, 5)};
    const uint32_t nextAlong[3][3] = {{0, quinticIndex(1, 0), quinticIndex(0, 1)},
                                      {quinticIndex(4, 0), 0, quinticIndex(4, 1)},
                                      {quinticIndex(0, 4), quinticIndex(1, 4), 0}};
    int checked = 0;
    for (uint32_t p = 0; p < t.patchCount(); ++p)
        for (int a = 0; a < 3; ++a) {
            if (glm::length(glm::dvec3(t.point(p, corners[a]))) != 0.0) continue;  // not vertex 0
            for (int c = 0; c < 3; ++c) {
                if (c == a) continue;
                const glm::dvec3 end(t.point(p, corners[c]));
                const bool boundary = glm::length(end - mesh.positions[1]) == 0.0 ||
                                      glm::length(end - mesh.positions[4]) == 0.0;
                if (!boundary) continue;
                const glm::dvec3 next(t.point(p, nextAlong[a][c]));
                const double offLine = glm::length(glm::cross(next, glm::normalize(end)));
                EXPECT_LE(offLine, 1e-12) << "patch " << p << " towards " << glm::length(end);
                EXPECT_GT(glm::dot(next, end), 0.0) << "patch " << p;
                ++checked;
            }
        }
    EXPECT_EQ(checked, 2);
}

// A closed triangular prism 1e7 times longer than it is thick (regr01.obj's sliver, pushed
// further): the solve ends with a relative residual of ~2e-4, nowhere near G1 but small. The
// builder must refuse it with an error naming an edge and the residual, not return the surface.
TEST(G1Build, RefusesASolveThatEndsShortOfG1) {
    TriangleMesh mesh;
    const double length = 1e7;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0.5, 0.8, 0}, {0, 0, length}, {1, 0, length}, {0.5, 0.8, length}};
    mesh.triangles = {{0, 2, 1}, {3, 4, 5}, {0, 1, 4}, {0, 4, 3}, {1, 2, 5}, {1, 5, 4}, {2, 0, 3}, {2, 3, 5}};
    G1BuildReport report;
    const Result<PatchTable> r = buildG1Patches(mesh, {}, &report);
    ASSERT_FALSE(r.ok()) << "accepted a solve with relative residual " << report.g1Residual;
    const std::string& message = r.error().message;
    EXPECT_NE(message.find("the G1 equations of the edge between vertices"), std::string::npos) << message;
    EXPECT_NE(message.find("could not be satisfied (relative residual"), std::string::npos) << message;
    EXPECT_NE(message.find("1e-09 needed"), std::string::npos) << message;
}

// The check counts a singular patch corner (du x dv = 0) as a normal error of pi, not as the
// atan2(0, 0) = 0 of a perfect one: a flat-snapped corner passed as exact before.
TEST(G1Check, SingularCornerIsAWrongNormal) {
    Built b = buildOrDie(makeIcosahedron());
    ASSERT_LE(b.check.normalMaxAngleRad, kNormal);
    PatchTable& t = b.table;
    t.controlPoints[t.controlIndices[quinticIndex(1, 0)]] = t.controlPoints[t.controlIndices[quinticIndex(0, 0)]];
    const G1CheckReport r = checkG1Table(t);
    EXPECT_NEAR(r.normalMaxAngleRad, M_PI, 1e-12);
    EXPECT_NEAR(r.g1MaxAngleRad, M_PI, 1e-12);
}

// A slightly broken edge: the middle point of the row next to edge 0 of patch 0 (an interior
// edge) moved by 1e-7 of the edge's length along the face normal. Both measures of the check see
// it (the G1 angle sampled along the edge and the refitted residual), for both constructions,
// as BBContinuity.CheckSeesABrokenJoin does for BB splines.
TEST(G1Check, SeesASlightlyBrokenEdge) {
    for (const G1Construction construction : {G1Construction::Global, G1Construction::Local}) {
        SCOPED_TRACE(g1ConstructionName(construction));
        G1Options options;
        options.construction = construction;
        Built b = buildOrDie(makeIcosahedron(), options);
        ASSERT_LE(b.check.g1MaxAngleRad, kG1Angle);
        ASSERT_LE(b.check.g1Residual, 1e-10);
        PatchTable& t = b.table;
        ASSERT_FALSE(t.edges[0].flags & kEdgeBoundary);
        const glm::dvec3 c0(t.point(0, quinticIndex(0, 0))), c1(t.point(0, quinticIndex(5, 0))),
            c2(t.point(0, quinticIndex(0, 5)));
        const glm::dvec3 n = glm::normalize(glm::cross(c1 - c0, c2 - c0));
        glm::dvec4& row = t.controlPoints[t.controlIndices[size_t(0) * pointsPerPatch(t.type) + quinticIndex(2, 1)]];
        row += glm::dvec4(1e-7 * glm::length(c1 - c0) * n, 0.0);
        const G1CheckReport r = checkG1Table(t);
        std::printf("    %s: broken edge: g1 %.2e rad (was %.2e), residual %.2e (was %.2e)\n",
                    g1ConstructionName(construction), r.g1MaxAngleRad, b.check.g1MaxAngleRad, r.g1Residual,
                    b.check.g1Residual);
        EXPECT_GT(r.g1MaxAngleRad, 1e-9);
        EXPECT_GT(r.g1Residual, 1e-9);
        EXPECT_LE(r.c0MaxGap, kC0Gap);  // the boundary is untouched
    }
}

// Fans with no good projection: projected corners of exactly 180 deg (mpi_triang: the solve got
// infinities), folded fans (corner_poly, cow), a 360-edge-length excursion (u). Each of these
// CGAL demo meshes failed or was not G1 before (see tests/data/meshes/README.md); now all are
// exactly G1. The excursion bound is per mesh: mpi_triang's needles (h/L down to 1e-3, around
// edges of 0.005 between edges of 4) had 38.7 edge lengths next to vertex 17 before the solve
// measured their fairness over less thin triangles (fairingTriangle); 2.96 now, on a needle.
TEST(G1Build, CgalMeshesWithDegenerateFans) {
    struct Case {
        const char* name;
        double excursion;
        bool spread;  // some fan's tangents must have been spread out
    };
    for (const Case& c : {Case{"cgal_corner_poly.off", 0.75, true}, Case{"cgal_helmet.off", 1.0, false},
                          Case{"cgal_u.off", 1.0, true}, Case{"cgal_mpi_triang.off", 3.5, true},
                          Case{"cgal_cow.off", 3.5, true}, Case{"cgal_hand.off", 1.0, true}}) {
        Result<TriangleMesh> mesh = readMesh(std::string(QUINTESS_TEST_DATA_DIR "/meshes/") + c.name);
        ASSERT_TRUE(mesh.ok()) << mesh.error().message;
        std::printf("    %s (%zu triangles):\n", c.name, mesh->triangles.size());
        const Built b = buildOrDie(*mesh);
        expectExactG1(b, c.excursion);
        if (c.spread) {
            EXPECT_GT(b.build.spreadFans, 0u) << c.name;
        }
        EXPECT_NEAR(b.build.maxExcursion, b.check.maxExcursion, 1e-9) << c.name;
        // far control points, but the surface stays within an edge length of its triangles
        EXPECT_LE(b.check.surfaceExcursion, 1.0) << c.name;
    }
}

// Two needles around a short edge, mpi_triang's pattern in miniature: one triangle (a, b, c) of
// icosphere(2) is split at c', eps edge lengths from c, into (a, b, c') and the needles (b, c, c')
// and (c, a, c') (h/L = eps sin 60 deg). c' gets the split triangle's flat normal, 7 deg from
// c's, so the needles must turn the tangent plane across their width. With the thin-plate
// energy over the needles themselves they stayed rigid and the split triangle took the turn:
// excursion 1.7 to 2.5 and the sphere dented by 0.15 to 0.24 R (measured for eps = 1e-2 ... 1e-4).
// Measured now: excursion 0.17 (icosphere(2) alone: 0.066) and radial 0.013 R, which is the
// flat normal at c' (the unsplit icosphere: 2.3e-4 R).
TEST(G1Build, NeedlesAroundAShortEdgeStayFair) {
    for (const double eps : {1e-2, 1e-3, 1e-4}) {
        TriangleMesh mesh = makeIcosphere(2);
        const auto t = mesh.triangles[0];
        const glm::dvec3 a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
        const glm::dvec3 inward = glm::normalize((a + b + c) / 3.0 - c);
        const uint32_t split = uint32_t(mesh.positions.size());
        mesh.positions.push_back(c + eps * glm::length(b - a) * inward);
        mesh.triangles[0] = {t[0], t[1], split};
        mesh.triangles.push_back({t[1], t[2], split});
        mesh.triangles.push_back({t[2], t[0], split});
        std::printf("    eps %.0e:\n", eps);
        const Built built = buildOrDie(mesh);
        expectExactG1(built, 0.25);
        const SphereError e = sphereError(built.table, glm::dvec3(0.0), 1.0);
        std::printf("    radial %.3e R, max excursion at patch %u\n", e.radial, built.build.maxExcursionPatch);
        EXPECT_LE(e.radial, 0.02) << eps;
    }
}

// The surface must not depend on the order of the triangles or of their corners (only the patch
// numbering and parameterisation may). Reversing the triangle list swaps the two patches of
// every edge in the G1 equations (the canonical half-edge is the one with the smaller index) and
// starts every fan walk elsewhere; each triangle's corners are also rotated by one, so the point
// (u, v) of a patch is (v, 1 - u - v) of its counterpart.
// Before nu + lambda = 2 (g1_scalars.cpp) a perturbed icosphere(3) moved by 0.13 of its
// bounding-box diagonal; before the orientation-free compatibility norm sphere966 (X vertices)
// moved by 8e-5 and cow by 7.6e-4; before snaps were sorted, helmet (a valence-6 fan with a
// 171 deg corner) by 7e-4. Measured now: 1e-7 or less. 1e-6 is the solve's own accuracy (its
// stationarity test is relative 1e-6).
TEST(G1Build, TriangleAndCornerOrderDoNotChangeTheSurface) {
    std::vector<std::pair<std::string, TriangleMesh>> meshes;
    TriangleMesh noisy = makeIcosphere(3);
    perturbVertices(noisy, 0.1, 3);
    meshes.emplace_back("perturbed icosphere(3)", noisy);
    for (const char* name : {"cgal_sphere966.obj", "cgal_helmet.off", "cgal_cow.off", "cgal_tripod.off"}) {
        Result<TriangleMesh> mesh = readMesh(std::string(QUINTESS_TEST_DATA_DIR "/meshes/") + name);
        ASSERT_TRUE(mesh.ok()) << mesh.error().message;
        meshes.emplace_back(name, std::move(*mesh));
    }
    for (const auto& [name, mesh] : meshes) {
        TriangleMesh reversed = mesh;
        const size_t F = mesh.triangles.size();
        for (size_t t = 0; t < F; ++t) {
            const auto& tri = mesh.triangles[t];
            reversed.triangles[F - 1 - t] = {tri[1], tri[2], tri[0]};
        }
        const Built a = buildOrDie(mesh), b = buildOrDie(reversed);
        if (a.table.patchCount() != F || b.table.patchCount() != F) continue;
        glm::dvec3 lo(HUGE_VAL), hi(-HUGE_VAL);
        for (const glm::dvec3& p : mesh.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
        double worst = 0.0;
        for (uint32_t p = 0; p < F; ++p)
            for (int i = 0; i <= 6; ++i)
                for (int j = 0; i + j <= 6; ++j) {
                    const glm::dvec3 x = evaluatePatch(a.table, {p, i / 6.0, j / 6.0}, 0).position;
                    const glm::dvec3 y =
                        evaluatePatch(b.table, {uint32_t(F - 1 - p), j / 6.0, 1.0 - (i + j) / 6.0}, 0).position;
                    worst = std::max(worst, glm::length(x - y));
                }
        worst /= glm::length(hi - lo);
        std::printf("    %s: triangles reversed and rotated, surface moved by %.2e of the diagonal\n", name.c_str(), worst);
        EXPECT_LE(worst, 1e-6) << name;
    }
}

// Creases at 50 deg on CGAL's tripod and cactus: at some vertices a crease passes through with a
// kink (two sectors, so collinear crease tangents n1 x n2) around a one-triangle sector with a
// 94 deg corner, or both chords on one side of the crease line (the sectors wound round twice).
// The corner turned singular and its normal flipped (normal and G1 angles of pi); such vertices
// now get one normal, and the surface is exactly G1 off the creases and C0 along them.
TEST(G1Build, KinkedCreases) {
    for (const char* name : {"cgal_tripod.off", "cgal_cactus.off"}) {
        Result<TriangleMesh> mesh = readMesh(std::string(QUINTESS_TEST_DATA_DIR "/meshes/") + name);
        ASSERT_TRUE(mesh.ok()) << mesh.error().message;
        G1Options options;
        options.creaseAngleDegrees = 50.0;
        std::printf("    %s (%zu triangles):\n", name, mesh->triangles.size());
        const Built b = buildOrDie(*mesh, options);
        expectExactG1(b);
        EXPECT_GT(b.build.creaseKinks, 0u) << name;
        uint32_t creaseEdges = 0;
        for (const PatchEdge& e : b.table.edges) creaseEdges += (e.flags & kEdgeCrease) ? 1 : 0;
        EXPECT_GT(creaseEdges, 0u) << name;
    }
}

TEST(G1Build, BadInputIsAnError) {
    TriangleMesh mesh = makeTetrahedron();
    mesh.triangles[0][1] = 99;
    Result<PatchTable> r = buildG1Patches(mesh);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("out of range"), std::string::npos) << r.error().message;
    G1Options options;
    options.normals = NormalMode::File;  // the generator has no normals
    EXPECT_FALSE(buildG1Patches(makeTetrahedron(), options).ok());
}

} // namespace quintess::test
