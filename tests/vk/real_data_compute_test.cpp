// The compute evaluator against the CPU reference on real data: G1 quintic patches built from
// every mesh of tests/data/meshes, BB surfaces and curves built from random rational grids with
// every end condition, and the shipped BB documents of tests/data/bb. Tolerances (issue 5):
// position <= 1e-5 of the bounding-box diagonal, normal angle <= 1e-4 rad. Derivatives are
// compared relative to the largest CPU derivative of the same order on the same patch
// (PerPatchDifferences, vk_test_util.h), so that a small patch cannot hide behind the batch's
// largest. The GPU stores the control points in float, so a second derivative (a second
// difference of control points, 20 (b0 - 2 b1 + b2)) carries an error of order float eps *
// coordinate magnitude / patch size^2: largest on the finest meshes (docs/TESTING.md has the
// figures), hence a looser bound for d2 than for d1.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "bb/bb_test_util.h"
#include "quintess/bb_spline.h"
#include "quintess/g1_quintic.h"
#include "quintess/vk_evaluator.h"
#include "quintess/mesh.h"
#include "vk_test_util.h"

namespace quintess::test {
namespace {

/// Largest GPU-vs-CPU differences over a batch (see the file comment for the normalisation).
using Figures = PerPatchDifferences;

// About 3 times the largest figures measured on lavapipe: d1 1.35e-5, d2 9.4e-5, both on
// cgal_mushroom (4608 patches, the smallest against their coordinates' float resolution).
constexpr double kPositionTol = 1e-5, kNormalTol = 1e-4, kFirstTol = 4e-5, kSecondTol = 3e-4;

void expectWithinTolerance(const Figures& f, bool curve, const std::string& what) {
    SCOPED_TRACE(what);
    EXPECT_GT(f.points, 0u);
    EXPECT_LE(f.position, kPositionTol);
    EXPECT_LE(f.first, kFirstTol);
    EXPECT_LE(f.second, kSecondTol);
    if (!curve) {
        EXPECT_LE(f.normalAngle, kNormalTol);
    }
}

class RealDataComputeTest : public test::EvaluatorTest {
protected:

    /// Evaluates `coords` on the GPU and the CPU (every output, second derivatives included) and
    /// returns the largest differences; prints one figures line.
    Figures compare(const PatchTable& table, const std::vector<PatchCoord>& coords, const std::string& what) {
        Figures f;
        Result<GpuPatchTable> g = uploadPatchTable(*ctx, table);
        EXPECT_TRUE(g.ok()) << what << ": " << (g.ok() ? "" : g.error().message);
        if (!g) return f;
        const size_t n = coords.size();
        std::vector<double> gpu(n * kOutputStride), cpu(n * kOutputStride);
        const auto t0 = std::chrono::steady_clock::now();
        Status s = evaluatePatchesGpu(*ctx, evaluator, *g, coords.data(), n, wireAllOutputs(gpu));
        const auto t1 = std::chrono::steady_clock::now();
        EXPECT_TRUE(s.ok()) << what << ": " << (s.ok() ? "" : s.error().message);
        destroyGpuPatchTable(*ctx, *g);
        if (!s.ok()) return f;
        evaluatePatches(table, coords.data(), n, wireAllOutputs(cpu));

        f = perPatchDifferences(table, coords, gpu, cpu);
        EXPECT_EQ(f.nonFinite, 0u) << what;
        std::printf("[ figures  ] %s: %zu patches, %zu points: position %.3g of bbox diag, d1 %.3g, d2 %.3g "
                    "(rel. to the patch's max |d| of that order), normal %.3g rad; GPU %.0f ms incl. upload/readback\n",
                    what.c_str(), size_t(table.patchCount()), n, f.position, f.first, f.second, f.normalAngle,
                    1e3 * std::chrono::duration<double>(t1 - t0).count());
        return f;
    }
};

const std::string kData = QUINTESS_TEST_DATA_DIR;

std::vector<std::filesystem::path> filesIn(const std::string& dir, const std::string& ext) {
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(dir))
        if (e.is_regular_file() && e.path().extension() == ext) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
}

// Every mesh of tests/data/meshes -> G1 quintic patches -> 15 points per patch (3 corners + 12
// random), GPU vs CPU.
TEST_F(RealDataComputeTest, G1PatchesOfEveryMeshMatchCpu) {
    const auto meshes = filesIn(kData + "/meshes", ".obj");
    ASSERT_GE(meshes.size(), 5u) << "tests/data/meshes";
    Figures all;
    for (const auto& path : meshes) {
        Result<TriangleMesh> mesh = readMesh(path.string());
        ASSERT_TRUE(mesh.ok()) << mesh.error().message;
        Result<PatchTable> table = buildG1Patches(*mesh);
        ASSERT_TRUE(table.ok()) << path << ": " << table.error().message;
        const Figures f = compare(*table, test::randomCoords(*table, 12, 17), "G1 " + path.filename().string());
        expectWithinTolerance(f, false, path.filename().string());
        all.merge(f);
    }
    std::printf("[ figures  ] all meshes: %zu points: position %.3g, d1 %.3g, d2 %.3g, normal %.3g rad\n",
                all.points, all.position, all.first, all.second, all.normalAngle);
}

constexpr EndCondition kModes[] = {EndCondition::Natural, EndCondition::Closed, EndCondition::Given};

// Random rational grids (wavy height fields, weights in [0.6, 1.6]) for every pair of end
// conditions, two grid sizes each.
TEST_F(RealDataComputeTest, RandomRationalBBSurfacesEveryEndConditionMatchCpu) {
    std::mt19937 rng(11);
    Figures all;
    for (int trial = 0; trial < 2; ++trial)
        for (EndCondition eu : kModes)
            for (EndCondition ev : kModes) {
                const uint32_t rows = 5 + trial, cols = 4 + 2 * trial;
                const auto p = wavyGrid(rows, cols, rng);
                const auto w = randomWeights(p.size(), rng);
                Result<BBSpline> s = buildBBSplineSurface(rows, cols, p, w, eu, ev);
                const std::string what = std::string("BB surface ") + std::to_string(rows) + "x" +
                                         std::to_string(cols) + " u " + endConditionName(eu) + ", v " +
                                         endConditionName(ev);
                ASSERT_TRUE(s.ok()) << what << ": " << s.error().message;
                const Figures f = compare(s->table, test::randomCoords(s->table, 40, 3 + trial), what);
                expectWithinTolerance(f, false, what);
                all.merge(f);
            }
    std::printf("[ figures  ] all random BB surfaces: %zu points: position %.3g, d1 %.3g, d2 %.3g, normal %.3g rad\n",
                all.points, all.position, all.first, all.second, all.normalAngle);
}

TEST_F(RealDataComputeTest, RandomRationalBBCurvesEveryEndConditionMatchCpu) {
    std::mt19937 rng(5);
    Figures all;
    for (EndCondition end : kModes)
        for (uint32_t n : {5u, 9u}) {
            const auto p = randomCurvePoints(n, rng);
            const auto w = randomWeights(n, rng, 0.4, 1.1);
            Result<BBSpline> s = buildBBSplineCurve(p, w, end);
            const std::string what = std::string("BB curve ") + std::to_string(n) + " points, " + endConditionName(end);
            ASSERT_TRUE(s.ok()) << what << ": " << s.error().message;
            const Figures f = compare(s->table, test::randomCoords(s->table, 100, n), what);
            expectWithinTolerance(f, true, what);
            all.merge(f);
        }
    std::printf("[ figures  ] all random BB curves: %zu points: position %.3g, d1 %.3g, d2 %.3g\n", all.points,
                all.position, all.first, all.second);
}

// The shipped documents through the library's own reader and builder (what `quintess bb` does).
TEST_F(RealDataComputeTest, ShippedBBDocumentsMatchCpu) {
    const auto docs = filesIn(kData + "/bb", ".json");
    ASSERT_GE(docs.size(), 8u) << "tests/data/bb";
    for (const auto& path : docs) {
        Result<BBSplineInput> in = readBBSplineJson(path.string());
        ASSERT_TRUE(in.ok()) << in.error().message;
        Result<BBSpline> s = buildBBSpline(*in);
        ASSERT_TRUE(s.ok()) << path << ": " << s.error().message;
        const Figures f = compare(s->table, test::randomCoords(s->table, 60, 23), "BB " + path.filename().string());
        expectWithinTolerance(f, in->curve, path.filename().string());
    }
}

} // namespace
} // namespace quintess::test
