// The compute evaluator against the CPU reference on Gregory triangles: random nets and the local
// construction of real meshes, at random (u, v), on every edge, at the corners and next to them
// (where the blend of the twist copies is rational). Positions are compared relative to the
// bounding-box diagonal; derivatives relative to the largest CPU derivative of the same order on
// the same patch (so that one small patch cannot hide behind a large one), where second
// derivatives are floored by the patch's largest first derivative (a flat patch has none to
// compare with); normals as angles. Every output must be finite.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "quintess/g1_quintic.h"
#include "quintess/mesh.h"
#include "vk_test_util.h"

namespace quintess::test {
namespace {

struct Tolerances {
    double position, first, second, normal;
};
// About 3 times the largest figures measured on lavapipe. Random nets: position 1.1e-7, d1
// 3.9e-7, d2 2.4e-6, normal 6.2e-6 rad. Meshes: position 2.0e-7; the rest is the cow's, whose
// smallest patches are small against float's resolution of their coordinates (the global
// construction's quintics give the same on it: d1 2.7e-5, d2 1.6e-4, normal 3.2e-4 rad): d1
// 2.9e-5, d2 3.6e-4, normal 3.2e-4 rad, at a corner of 0.6 degrees (du and dv nearly parallel).
constexpr Tolerances kRandomNetTolerances{5e-7, 1.5e-6, 1e-5, 2e-5};
constexpr Tolerances kMeshTolerances{6e-7, 1e-4, 1e-3, 1e-3};

using Figures = PerPatchDifferences;

/// Per patch: its corners, its edge midpoints, one random point on each edge, points at 1e-2,
/// 1e-4 and 1e-6 from each corner in random directions, and `interior` random points. All are
/// float values, as the GPU receives them: next to a corner the second derivatives depend on the
/// direction of approach, which rounding (u, v) to float would change by up to 6% at 1e-6.
std::vector<PatchCoord> gregoryCoords(const PatchTable& t, uint32_t interior, uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> d(0.0, 1.0);
    std::vector<PatchCoord> coords;
    // Through a volatile float: GCC 12's SLP vectoriser turns a pair of double -> float -> double
    // conversions into none at -O2.
    auto add = [&](uint32_t p, double u, double v) {
        volatile float fu = float(u), fv = float(v);
        coords.push_back({p, fu, fv});
    };
    for (uint32_t p = 0; p < t.patchCount(); ++p) {
        for (const glm::dvec2 uv : {glm::dvec2(0, 0), glm::dvec2(1, 0), glm::dvec2(0, 1), glm::dvec2(0.5, 0),
                                    glm::dvec2(0.5, 0.5), glm::dvec2(0, 0.5)})
            add(p, uv.x, uv.y);
        const double e = d(rng);
        add(p, e, 0.0);
        add(p, 1.0 - e, e);
        add(p, 0.0, e);
        for (double r : {1e-2, 1e-4, 1e-6}) {
            const double a = d(rng), b = d(rng), c = d(rng);
            add(p, r * a, r * (1.0 - a));
            add(p, 1.0 - r, r * b);
            add(p, r * c, 1.0 - r);
        }
        for (uint32_t i = 0; i < interior; ++i) {
            double u = d(rng), v = d(rng);
            if (u + v > 1.0) u = 1.0 - u, v = 1.0 - v;
            add(p, u, v);
        }
    }
    return coords;
}

class GregoryComputeTest : public test::EvaluatorTest {
protected:
    Figures compare(const PatchTable& table, const std::vector<PatchCoord>& coords, const std::string& what) {
        Figures f;
        EXPECT_EQ(table.type, PatchType::GregoryTriangle) << what;
        Result<GpuPatchTable> g = uploadPatchTable(*ctx, table);
        EXPECT_TRUE(g.ok()) << what << ": " << (g.ok() ? "" : g.error().message);
        if (!g) return f;
        const size_t n = coords.size();
        std::vector<double> gpu(n * kOutputStride), cpu(n * kOutputStride);
        Status s = evaluatePatchesGpu(*ctx, evaluator, *g, coords.data(), n, wireAllOutputs(gpu));
        EXPECT_TRUE(s.ok()) << what << ": " << (s.ok() ? "" : s.error().message);
        destroyGpuPatchTable(*ctx, *g);
        if (!s.ok()) return f;
        evaluatePatches(table, coords.data(), n, wireAllOutputs(cpu));

        f = perPatchDifferences(table, coords, gpu, cpu);
        std::printf("[ figures  ] %s: %u patches, %zu points: position %.3g of bbox diag, d1 %.3g, d2 %.3g "
                    "(rel. to the patch's max |d| of that order), normal %.3g rad\n",
                    what.c_str(), table.patchCount(), n, f.position, f.first, f.second, f.normalAngle);
        return f;
    }

    void expectWithin(const Figures& f, const Tolerances& tol, const std::string& what) {
        SCOPED_TRACE(what);
        EXPECT_GT(f.points, 0u);
        EXPECT_EQ(f.nonFinite, 0u);
        EXPECT_LE(f.position, tol.position);
        EXPECT_LE(f.first, tol.first);
        EXPECT_LE(f.second, tol.second);
        EXPECT_LE(f.normalAngle, tol.normal);
    }
};

TEST_F(GregoryComputeTest, RandomNetsMatchCpu) {
    const PatchTable t = randomGregoryTable(64, 31);
    expectWithin(compare(t, gregoryCoords(t, 60, 7), "random Gregory nets"), kRandomNetTolerances, "random nets");
}

// The local construction of meshes with every feature it handles: a closed sphere with two
// valence-44 poles, X vertices and folded fans (cow), creases with kinks (tripod at 50 degrees),
// boundaries (corner_with_sharp_edge, pole64).
TEST_F(GregoryComputeTest, LocalConstructionOfMeshesMatchesCpu) {
    struct Case {
        const char* mesh;
        double creaseAngle;
    };
    for (const Case& c : {Case{"cgal_sphere966.obj", -1.0}, Case{"cgal_cow.off", -1.0}, Case{"cgal_tripod.off", 50.0},
                          Case{"cgal_corner_with_sharp_edge.off", -1.0}, Case{"loop_pole64.obj", -1.0}}) {
        Result<TriangleMesh> mesh = readMesh(std::string(QUINTESS_TEST_DATA_DIR) + "/meshes/" + c.mesh);
        ASSERT_TRUE(mesh.ok()) << mesh.error().message;
        G1Options o;
        o.construction = G1Construction::Local;
        o.creaseAngleDegrees = c.creaseAngle;
        Result<PatchTable> table = buildG1Patches(*mesh, o);
        ASSERT_TRUE(table.ok()) << c.mesh << ": " << table.error().message;
        expectWithin(compare(*table, gregoryCoords(*table, 4, 11), std::string("local ") + c.mesh), kMeshTolerances,
                     c.mesh);
    }
}

// Next to a corner the blend terms' second derivatives depend on the direction of approach and
// have no limit: a dense fan of directions at shrinking distances, down to below the GPU's
// corner threshold, must stay finite and bounded (the CPU's values at 1e-30 and below differ:
// its threshold is lower, so only finiteness and size are checked there).
TEST_F(GregoryComputeTest, NearTheCornersEverythingIsFiniteAndBounded) {
    const PatchTable t = randomGregoryTable(4, 5);
    std::vector<PatchCoord> coords;
    for (uint32_t p = 0; p < t.patchCount(); ++p)
        for (double r : {1e-3, 1e-8, 1e-20, 1e-35, 1e-45, 0.0})
            for (int k = 0; k <= 16; ++k) {
                const double a = k / 16.0;
                coords.push_back({p, r * a, r * (1.0 - a)});
                coords.push_back({p, 1.0 - r, r * a});
                coords.push_back({p, r * a, 1.0 - r});
            }
    Result<GpuPatchTable> g = uploadPatchTable(*ctx, t);
    ASSERT_TRUE(g.ok()) << g.error().message;
    const size_t n = coords.size();
    std::vector<double> gpu(n * kOutputStride, -1.0);
    ASSERT_TRUE(evaluatePatchesGpu(*ctx, evaluator, *g, coords.data(), n, wireAllOutputs(gpu)).ok());
    destroyGpuPatchTable(*ctx, *g);
    size_t nonFinite = 0;
    double largest = 0;
    for (double x : gpu) {
        nonFinite += !std::isfinite(x);
        largest = std::max(largest, std::abs(x));
    }
    EXPECT_EQ(nonFinite, 0u);
    // |second derivative of the blend| <= 10 * 4 * |T_out - T_in| * 3^2 and the quintic's 20 * 4
    // * |b|: with |b| <= sqrt 3, far below this bound.
    EXPECT_LT(largest, 2000.0);
    for (size_t i = 0; i < n; ++i) EXPECT_NEAR(glm::length(outputAt(gpu, i, kNormal)), 1.0, 1e-5) << i;
}

} // namespace
} // namespace quintess::test
