// PosePlan: plan once, pose every frame. The local construction (exact G1, fair, allocation-free
// per pose) and the global one replayed per pose, temporal coherence across thresholds that a
// pose-by-pose rebuild crosses, and bad poses.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

#include "quintess/evaluate.h"
#include "quintess/g1_quintic.h"
#include "quintess/mesh.h"
#include "quintess/mesh_generators.h"
#include "quintess/pose_plan.h"

// Allocation counting for the whole test binary: update() must not allocate. (GCC flags free()
// of what operator new returns when it inlines the pair; here both are malloc/free.)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
namespace {
std::atomic<bool> gCounting{false};
std::atomic<size_t> gAllocations{0};
} // namespace
void* operator new(size_t size) {
    if (gCounting.load(std::memory_order_relaxed)) gAllocations.fetch_add(1, std::memory_order_relaxed);
    if (void* p = std::malloc(size ? size : 1)) return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, size_t) noexcept { std::free(p); }

namespace quintess::test {
namespace {

std::string meshPath(const char* name) { return std::string(QUINTESS_TEST_DATA_DIR "/meshes/") + name; }

TriangleMesh readOrDie(const char* name) {
    Result<TriangleMesh> mesh = readMesh(meshPath(name));
    EXPECT_TRUE(mesh.ok()) << (mesh.ok() ? "" : mesh.error().message);
    return mesh.ok() ? std::move(mesh).value() : TriangleMesh{};
}

G1Options localOptions() {
    G1Options o;
    o.construction = G1Construction::Local;
    return o;
}

// ---- the local construction, built once ----

constexpr double kG1Angle = 1e-9, kC0Gap = 1e-12, kInterp = 1e-12, kNormal = 1e-9;

void expectExactG1(const PatchTable& table, double surfaceExcursion = 1.0) {
    ASSERT_EQ(table.type, PatchType::GregoryTriangle);
    const G1CheckReport c = checkG1Table(table);
    EXPECT_LE(c.g1MaxAngleRad, kG1Angle);
    EXPECT_LE(c.c0MaxGap, kC0Gap);
    EXPECT_LE(c.interpMaxError, kInterp);
    EXPECT_LE(c.normalMaxAngleRad, kNormal);
    EXPECT_LE(c.g1Residual, 1e-9);
    EXPECT_LE(c.surfaceExcursion, surfaceExcursion);
}

TEST(LocalConstruction, ExactlyG1OnTheTestMeshes) {
    for (const char* name : {"loop_toroidal_tet.obj", "loop_pole64.obj", "catmark_torus_quads.obj", "cgal_mushroom.obj",
                             "cgal_cow.off", "cgal_hand.off", "cgal_mpi_triang.off", "cgal_helmet.off", "cgal_u.off",
                             "cgal_corner_poly.off", "loop_xord_interior.obj"}) {
        SCOPED_TRACE(name);
        Result<PatchTable> table = buildG1Patches(readOrDie(name), localOptions());
        ASSERT_TRUE(table.ok()) << table.error().message;
        expectExactG1(*table);
    }
}

TEST(LocalConstruction, WhereJiangsFormulasDivideByZero) {
    // symmetric meshes (lambda0 = lambda1 everywhere), mu = 0 edge ends and X vertices (the
    // octahedron, alternating grids and tori), even-valence enclosure (valence 4 and 8)
    const TriangleMesh meshes[] = {makeIcosphere(2), makeOctahedron(), makeGrid(6, 6, GridDiagonals::Alternating),
                                   makeTorus(12, 8, 1.0, 0.4, GridDiagonals::Alternating), makeFan(64, 2, 0.3)};
    for (const TriangleMesh& mesh : meshes) {
        SCOPED_TRACE(mesh.sourceName);
        Result<PatchTable> table = buildG1Patches(mesh, localOptions());
        ASSERT_TRUE(table.ok()) << table.error().message;
        expectExactG1(*table);
    }
}

TEST(LocalConstruction, CreasesAndKinksStayC0AndG1Elsewhere) {
    G1Options options = localOptions();
    options.creaseAngleDegrees = 50.0;
    for (const char* name : {"cgal_tripod.off", "cgal_cactus.off", "cgal_corner_with_sharp_edge.off"}) {
        SCOPED_TRACE(name);
        G1BuildReport report;
        Result<PatchTable> table = buildG1Patches(readOrDie(name), options, &report);
        ASSERT_TRUE(table.ok()) << table.error().message;
        expectExactG1(*table);
        uint32_t creases = 0;
        for (const PatchEdge& e : table->edges) creases += (e.flags & kEdgeCrease) ? 1 : 0;
        EXPECT_GT(creases, 0u);
    }
    G1Options cube = localOptions();
    cube.creaseAngleDegrees = 30.0;
    Result<PatchTable> table = buildG1Patches(makeCube(), cube);
    ASSERT_TRUE(table.ok()) << table.error().message;
    expectExactG1(*table);
    for (const glm::dvec4& p : table->controlPoints)  // the faces stay flat
        EXPECT_NEAR(std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}), 1.0, 1e-12);
}

// The yardstick on cgal_sphere966 with angle-weighted normals: no worse than PN
// triangles' 6.0e-5 R and 0.52 deg. Measured 4.47e-5 R and 0.184 deg (the Arc rule alone:
// 6.83e-5 R).
TEST(LocalConstruction, Sphere966Shape) {
    const TriangleMesh mesh = readOrDie("cgal_sphere966.obj");
    G1Options options = localOptions();
    options.normals = NormalMode::Angle;
    Result<PatchTable> table = buildG1Patches(mesh, options);
    ASSERT_TRUE(table.ok()) << table.error().message;
    expectExactG1(*table);
    glm::dvec3 centre(0.0);
    for (const glm::dvec3& p : mesh.positions) centre += p;
    centre /= double(mesh.positions.size());
    double R = 0.0;
    for (const glm::dvec3& p : mesh.positions) R += glm::length(p - centre);
    R /= double(mesh.positions.size());
    double radial = 0.0, normal = 0.0;
    for (uint32_t p = 0; p < table->patchCount(); ++p)
        for (int i = 0; i <= 15; ++i)
            for (int j = 0; i + j <= 15; ++j) {
                const PatchSample s = evaluatePatch(*table, {p, i / 15.0, j / 15.0}, 1);
                const glm::dvec3 d = s.position - centre;
                radial = std::max(radial, std::abs(glm::length(d) - R) / R);
                const glm::dvec3 n = glm::cross(s.du, s.dv);
                normal = std::max(normal, std::atan2(glm::length(glm::cross(n, d)), glm::dot(n, d)));
            }
    std::printf("    sphere966 local: radial %.3e R, normal %.3f deg\n", radial, normal * 180 / M_PI);
    EXPECT_LE(radial, 4.7e-5);
    EXPECT_LE(normal * 180 / M_PI, 0.20);
}

TEST(LocalConstruction, DoesNotDependOnTheTriangleOrder) {
    TriangleMesh mesh = makeIcosphere(2);
    perturbVertices(mesh, 0.05, 7);
    TriangleMesh reversed = mesh;
    std::reverse(reversed.triangles.begin(), reversed.triangles.end());
    for (auto& t : reversed.triangles) t = {t[1], t[2], t[0]};
    Result<PatchTable> a = buildG1Patches(mesh, localOptions());
    Result<PatchTable> b = buildG1Patches(reversed, localOptions());
    ASSERT_TRUE(a.ok() && b.ok());
    const uint32_t n = a->patchCount();
    double worst = 0.0;
    for (uint32_t p = 0; p < n; ++p)
        for (const glm::dvec2 uv : {glm::dvec2(1 / 3.0, 1 / 3.0), glm::dvec2(0.5, 0.25), glm::dvec2(0.1, 0.1)}) {
            // patch p of `a` is patch n-1-p of `b`, with corners rotated: (u, v) -> (v, w)
            const glm::dvec3 pa = evaluatePatch(*a, {p, uv.x, uv.y}, 0).position;
            const glm::dvec3 pb = evaluatePatch(*b, {n - 1 - p, uv.y, 1.0 - uv.x - uv.y}, 0).position;
            worst = std::max(worst, glm::length(pa - pb));
        }
    EXPECT_LE(worst, 1e-13);
}

// ---- PosePlan ----

// Twists a mesh about the y axis, by `angle` * z / 1.7 radians.
std::vector<glm::dvec3> twisted(const TriangleMesh& mesh, double angle) {
    std::vector<glm::dvec3> p = mesh.positions;
    for (glm::dvec3& v : p) {
        const double a = angle * v.z / 1.7, x = v.x, z = v.z;
        v.x = std::cos(a) * x - std::sin(a) * z;
        v.z = std::sin(a) * x + std::cos(a) * z;
    }
    return p;
}

TEST(PosePlan, TheRestPoseIsTheBuild) {
    for (G1Construction construction : {G1Construction::Local, G1Construction::Global}) {
        const TriangleMesh mesh = readOrDie("cgal_cow.off");
        G1Options options;
        options.construction = construction;
        Result<PatchTable> built = buildG1Patches(mesh, options);
        Result<PosePlan> plan = PosePlan::create(mesh, options);
        ASSERT_TRUE(built.ok() && plan.ok());
        const PatchTable& rest = plan->restTable();
        ASSERT_EQ(rest.controlIndices, built->controlIndices);
        double worst = 0.0;
        for (size_t i = 0; i < rest.controlPoints.size(); ++i)
            worst = std::max(worst, glm::length(glm::dvec3(rest.controlPoints[i] - built->controlPoints[i])));
        if (construction == G1Construction::Local) EXPECT_EQ(worst, 0.0);  // the same passes
        else EXPECT_LE(worst, 1e-7);  // the same decisions, one solve (the Fitted rule's sums differ in rounding)
        PatchTable table = rest;
        ASSERT_TRUE(plan->update(mesh.positions, table).ok());
        for (size_t i = 0; i < rest.controlPoints.size(); ++i)
            ASSERT_LE(glm::length(glm::dvec3(table.controlPoints[i] - rest.controlPoints[i])), 1e-9);
    }
}

TEST(PosePlan, LocalPosesAreExactlyG1AndThreadsAgreeBitForBit) {
    const TriangleMesh mesh = readOrDie("loop_xord_interior.obj");
    PoseOptions one, four;
    one.threads = 1, four.threads = 4;
    Result<PosePlan> a = PosePlan::create(mesh, localOptions(), one);
    Result<PosePlan> b = PosePlan::create(mesh, localOptions(), four);
    ASSERT_TRUE(a.ok() && b.ok());
    PatchTable ta = a->restTable(), tb = b->restTable();
    for (double angle : {0.3, 0.6, 0.9}) {
        const std::vector<glm::dvec3> pose = twisted(mesh, angle);
        ASSERT_TRUE(a->update(pose, ta).ok());
        ASSERT_TRUE(b->update(pose, tb).ok());
        EXPECT_EQ(ta.controlPoints, tb.controlPoints);
        expectExactG1(ta);
    }
}

TEST(PosePlan, LocalUpdateDoesNotAllocate) {
    TriangleMesh mesh = makeIcosphere(4);  // big enough for the worker threads to take part
    perturbVertices(mesh, 0.01, 3);
    G1Options options = localOptions();
    options.creaseAngleDegrees = 20.0;
    for (unsigned threads : {1u, 4u}) {
        PoseOptions poseOptions;
        poseOptions.threads = threads;
        Result<PosePlan> plan = PosePlan::create(mesh, options, poseOptions);
        ASSERT_TRUE(plan.ok());
        PatchTable table = plan->restTable();
        const std::vector<glm::dvec3> pose = twisted(mesh, 0.4);
        PoseReport report;
        ASSERT_TRUE(plan->update(pose, table, &report).ok());  // warm
        gAllocations = 0;
        gCounting = true;
        const Status status = plan->update(pose, table, &report);
        gCounting = false;
        ASSERT_TRUE(status.ok());
        EXPECT_EQ(gAllocations.load(), 0u) << threads << " threads";
    }
}

// The coherence measure: per step, the largest control point motion over the largest
// vertex motion; no step may exceed 3x the median step's ratio.
struct Coherence {
    double median = 0.0, worst = 0.0;
    size_t worstStep = 0;
};
Coherence coherence(const std::vector<std::vector<glm::dvec4>>& points, const std::vector<std::vector<glm::dvec3>>& poses) {
    std::vector<double> ratio;
    for (size_t i = 1; i < points.size(); ++i) {
        double cp = 0.0, vertex = 0.0;
        for (size_t j = 0; j < points[i].size(); ++j)
            cp = std::max(cp, glm::length(glm::dvec3(points[i][j] - points[i - 1][j])));
        for (size_t j = 0; j < poses[i].size(); ++j) vertex = std::max(vertex, glm::length(poses[i][j] - poses[i - 1][j]));
        ratio.push_back(cp / vertex);
    }
    Coherence c;
    std::vector<double> sorted = ratio;
    std::sort(sorted.begin(), sorted.end());
    c.median = sorted[sorted.size() / 2];
    for (size_t i = 0; i < ratio.size(); ++i)
        if (ratio[i] > c.worst) c.worst = ratio[i], c.worstStep = i + 1;
    return c;
}

struct Sequence {
    TriangleMesh rest;
    std::vector<std::vector<glm::dvec3>> poses;
    G1Options options;
};

// loop_xord_interior twisted 0.9 rad over 24 steps: its valence-4 vertex stops being an X vertex.
Sequence twistSequence() {
    Sequence s;
    s.rest = readOrDie("loop_xord_interior.obj");
    for (int i = 0; i <= 24; ++i) s.poses.push_back(twisted(s.rest, 0.9 * i / 24));
    return s;
}

// A waving alternating grid with one vertex lifted into a spike that sinks, slowly: at rest
// (spike 1.0) a triangle of a neighbour's fan is within 2 deg of edge-on to its normal, which is
// therefore tilted; below 0.925 no normal needs the tilt any more.
Sequence spikeSequence() {
    Sequence s;
    const int n = 8;
    const TriangleMesh mesh = makeGrid(n, n, GridDiagonals::Alternating, [](double x, double y) {
        return 0.3 * std::sin(3.0 * x + 0.4) * std::cos(2.0 * y);
    });
    const uint32_t spike = 4 * (n + 1) + 3;
    for (int i = 0; i <= 48; ++i) {
        std::vector<glm::dvec3> p = mesh.positions;
        p[spike].z += 1.0 - 0.15 * i / 48.0;
        if (i == 0) s.rest = mesh, s.rest.positions = p;
        s.poses.push_back(p);
    }
    return s;
}

// An alternating grid folded along its middle row like a book opening, its dihedral angle
// crossing the crease angle (75 deg), the valence-4 vertices along the fold leaving X.
Sequence foldSequence() {
    Sequence s;
    s.options.creaseAngleDegrees = 75.0;
    const TriangleMesh mesh = makeGrid(4, 4, GridDiagonals::Alternating);
    for (int i = 0; i <= 96; ++i) {
        const double angle = (60.0 + 30.0 * i / 96.0) * M_PI / 180.0;  // the fold's dihedral angle
        std::vector<glm::dvec3> p = mesh.positions;
        for (glm::dvec3& v : p)
            if (v.y > 0.0) {
                const double y = v.y;
                v.y = std::cos(angle) * y;
                v.z = std::sin(angle) * y;
            }
        if (i == 0) s.rest = mesh, s.rest.positions = p;
        s.poses.push_back(p);
    }
    return s;
}

// The waving triangulated grid: the alternating grid waves (its wave travels along x)
// while the spike of spikeSequence sinks, with creases at 100 deg: the spike's steepest edges
// drop below the crease angle (6 -> 2 crease edges) and, later, its neighbours' normals stop
// needing the tilt (2 -> 0), as the pose-by-pose rebuild decides.
Sequence wavingGridSequence() {
    Sequence s;
    s.options.creaseAngleDegrees = 100.0;
    const int n = 8;
    const uint32_t spike = 4 * (n + 1) + 3;
    for (int i = 0; i <= 48; ++i) {
        const double t = i / 48.0;
        TriangleMesh mesh = makeGrid(n, n, GridDiagonals::Alternating, [&](double x, double y) {
            return 0.3 * std::sin(3.0 * x + 0.4 + 0.5 * t) * std::cos(2.0 * y);
        });
        mesh.positions[spike].z += 1.0 - 0.15 * t;
        if (i == 0) s.rest = mesh;
        s.poses.push_back(mesh.positions);
    }
    return s;
}

// What the pose-by-pose rebuild decided differently along a sequence (X vertices, tilted
// normals, crease edges), and its coherence.
struct Rebuilt {
    Coherence coherence;
    bool xChanged = false, tiltChanged = false, creasesChanged = false;
};
Rebuilt rebuildEveryPose(const Sequence& s) {
    Rebuilt r;
    std::vector<std::vector<glm::dvec4>> points;
    uint32_t x0 = 0, tilt0 = 0, creases0 = 0;
    for (size_t i = 0; i < s.poses.size(); ++i) {
        TriangleMesh posed = s.rest;
        posed.positions = s.poses[i];
        G1BuildReport report;
        Result<PatchTable> table = buildG1Patches(posed, s.options, &report);
        EXPECT_TRUE(table.ok()) << (table.ok() ? "" : table.error().message);
        if (!table.ok()) return r;
        uint32_t creases = 0;
        for (const PatchEdge& e : table->edges) creases += (e.flags & kEdgeCrease) ? 1 : 0;
        if (i == 0) x0 = report.xVertices, tilt0 = report.tiltedNormals, creases0 = creases;
        r.xChanged |= report.xVertices != x0;
        r.tiltChanged |= report.tiltedNormals != tilt0;
        r.creasesChanged |= creases != creases0;
        points.push_back(table->controlPoints);
    }
    r.coherence = coherence(points, s.poses);
    return r;
}

Coherence planned(const Sequence& s, G1Construction construction) {
    G1Options options = s.options;
    options.construction = construction;
    Result<PosePlan> plan = PosePlan::create(s.rest, options);
    EXPECT_TRUE(plan.ok()) << (plan.ok() ? "" : plan.error().message);
    if (!plan.ok()) return {};
    PatchTable table = plan->restTable();
    std::vector<std::vector<glm::dvec4>> points;
    for (const auto& pose : s.poses) {
        const Status status = plan->update(pose, table);
        EXPECT_TRUE(status.ok()) << (status.ok() ? "" : status.error().message);
        points.push_back(table.controlPoints);
        if (construction == G1Construction::Local) expectExactG1(table, 2.0);
        else EXPECT_LE(checkG1Table(table).g1MaxAngleRad, kG1Angle);

    }
    return coherence(points, s.poses);
}

void expectCoherent(const Sequence& s, const char* what, bool x, bool tilt, bool creases) {
    SCOPED_TRACE(what);
    const Rebuilt rebuilt = rebuildEveryPose(s);
    // the sequence crosses the thresholds, and today's rebuild pops where it does
    EXPECT_EQ(rebuilt.xChanged, x);
    EXPECT_EQ(rebuilt.tiltChanged, tilt);
    EXPECT_EQ(rebuilt.creasesChanged, creases);
    std::printf("    %s: rebuild every pose: worst step %zu at %.2fx the median ratio\n", what,
                rebuilt.coherence.worstStep, rebuilt.coherence.worst / rebuilt.coherence.median);
    EXPECT_GT(rebuilt.coherence.worst, 3.0 * rebuilt.coherence.median);
    for (G1Construction construction : {G1Construction::Local, G1Construction::Global}) {
        const Coherence c = planned(s, construction);
        std::printf("    %s: %s plan: worst step %zu at %.2fx the median ratio\n", what,
                    g1ConstructionName(construction), c.worstStep, c.worst / c.median);
        EXPECT_LE(c.worst, 3.0 * c.median) << g1ConstructionName(construction);
    }
}

TEST(PoseCoherence, TwistedExtraordinaryVertices) { expectCoherent(twistSequence(), "xord twist", true, false, false); }
TEST(PoseCoherence, ASinkingSpike) { expectCoherent(spikeSequence(), "sinking spike", false, true, false); }
TEST(PoseCoherence, AnOpeningFold) { expectCoherent(foldSequence(), "opening fold", true, false, true); }
TEST(PoseCoherence, AWavingGridCrossingATiltAndACrease) {
    expectCoherent(wavingGridSequence(), "waving grid", false, true, true);
}

// ---- bad poses ----

TEST(PosePlan, BadPosesAreErrorsNamingTheFirstDifference) {
    const TriangleMesh mesh = readOrDie("loop_toroidal_tet.obj");
    Result<PosePlan> plan = PosePlan::create(mesh, localOptions());
    ASSERT_TRUE(plan.ok());
    PatchTable table = plan->restTable();

    TriangleMesh fewer = mesh;
    fewer.positions.pop_back();
    Status s = plan->matches(fewer);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().message.find("31 vertices, the rest mesh has 32"), std::string::npos) << s.error().message;
    s = plan->update(fewer.positions, table);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().message.find("31 positions"), std::string::npos) << s.error().message;

    TriangleMesh other = mesh;
    std::swap(other.triangles[5][0], other.triangles[5][1]);
    s = plan->matches(other);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().message.find("triangle 5"), std::string::npos) << s.error().message;

    for (double bad : {std::nan(""), double(INFINITY)}) {
        std::vector<glm::dvec3> pose = mesh.positions;
        pose[17].y = bad;
        s = plan->update(pose, table);
        ASSERT_FALSE(s.ok());
        EXPECT_NE(s.error().message.find("vertex 17"), std::string::npos) << s.error().message;
    }
    PatchTable foreign = table;
    foreign.controlPoints.pop_back();
    s = plan->update(mesh.positions, foreign);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().message.find("does not come from this plan"), std::string::npos);
}

TEST(PosePlan, AFoldedFanIsReportedNotFatal) {
    for (G1Construction construction : {G1Construction::Local, G1Construction::Global}) {
        TriangleMesh mesh = makeGrid(6, 6, GridDiagonals::Regular);
        G1Options options;
        options.construction = construction;
        Result<PosePlan> plan = PosePlan::create(mesh, options);
        ASSERT_TRUE(plan.ok());
        PatchTable table = plan->restTable();
        // push vertex (3, 3) across its neighbour (4, 3): two of its triangles turn over
        std::vector<glm::dvec3> pose = mesh.positions;
        const uint32_t v = 3 * 7 + 3;
        pose[v].x += 0.5;
        PoseReport report;
        const Status s = plan->update(pose, table, &report);
        if (construction == G1Construction::Global && !s.ok()) {
            // a fold may leave the global solve without a solution: an error, not a crash
            EXPECT_NE(s.error().message.find("pose:"), std::string::npos);
            continue;
        }
        ASSERT_TRUE(s.ok()) << s.error().message;
        EXPECT_GT(report.foldedCorners, 0u) << g1ConstructionName(construction);
        // the first folded corner is a corner of one of the triangles around v
        bool aroundV = false;
        for (const auto& t : mesh.triangles)
            if ((t[0] == v || t[1] == v || t[2] == v) &&
                (t[0] == report.firstFoldedVertex || t[1] == report.firstFoldedVertex || t[2] == report.firstFoldedVertex))
                aroundV = true;
        EXPECT_TRUE(aroundV) << report.firstFoldedVertex;
        ASSERT_TRUE(plan->update(mesh.positions, table, &report).ok());
        EXPECT_EQ(report.foldedCorners, 0u);
    }
}

TEST(PosePlan, FileNormalsComeWithEveryPose) {
    TriangleMesh mesh = makeIcosphere(1);
    mesh.cornerNormals.resize(3 * mesh.triangles.size());
    for (size_t c = 0; c < mesh.cornerNormals.size(); ++c)
        mesh.cornerNormals[c] = glm::normalize(mesh.positions[mesh.triangles[c / 3][c % 3]]);
    Result<PosePlan> plan = PosePlan::create(mesh, localOptions());
    ASSERT_TRUE(plan.ok());
    EXPECT_TRUE(plan->needsNormals());
    PatchTable table = plan->restTable();
    Status s = plan->update(mesh.positions, table);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().message.find("corner normals"), std::string::npos) << s.error().message;
    std::vector<glm::dvec3> normals = mesh.cornerNormals;
    ASSERT_TRUE(plan->update(mesh.positions, normals, table).ok());
    expectExactG1(table);
    normals[4] = glm::dvec3(0.0);
    s = plan->update(mesh.positions, normals, table);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().message.find("triangle 1"), std::string::npos) << s.error().message;
}

} // namespace
} // namespace quintess::test
