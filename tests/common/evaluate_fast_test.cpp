// evaluatePatchesFast against the reference evaluator (evaluatePatches): random nets of every
// patch type, every derivative order, interleaved (strided, offset) outputs, coordinates both in
// per-patch runs (the broadcast path) and shuffled (the gather path), one thread and several.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "quintess/evaluate.h"

using namespace quintess;

namespace {

// `patches` patches over a shared pool of random control points (indices random too, so that
// the gather really is indirect). BB weights in [0.5, 2] (ratio < 4.55: positive denominators).
PatchTable randomTable(PatchType type, uint32_t patches, std::mt19937& rng) {
    std::uniform_real_distribution<double> d(-1.0, 1.0), w(0.5, 2.0);
    PatchTable t;
    t.type = type;
    const uint32_t n = pointsPerPatch(type);
    const uint32_t pool = patches * n / 2 + n;
    for (uint32_t i = 0; i < pool; ++i) {
        const double weight = type == PatchType::QuinticTriangle ? 1.0 : w(rng);
        t.controlPoints.push_back(glm::dvec4(d(rng) * weight, d(rng) * weight, d(rng) * weight, weight));
    }
    std::uniform_int_distribution<uint32_t> pick(0, pool - 1);
    for (uint32_t p = 0; p < patches * n; ++p) t.controlIndices.push_back(pick(rng));
    return t;
}

std::vector<PatchCoord> randomCoords(const PatchTable& t, size_t perPatch, bool shuffle, std::mt19937& rng) {
    std::uniform_real_distribution<double> d(0.0, 1.0);
    std::vector<PatchCoord> coords;
    for (uint32_t p = 0; p < t.patchCount(); ++p)
        for (size_t i = 0; i < perPatch; ++i) {
            double u = d(rng), v = d(rng);
            if (t.type == PatchType::QuinticTriangle && u + v > 1.0) {
                u = 1.0 - u;
                v = 1.0 - v;
            }
            coords.push_back({p, u, v});
        }
    // Domain corners and edges too (u or v exactly 0 or 1).
    coords.push_back({0, 0.0, 0.0});
    coords.push_back({0, 1.0, 0.0});
    coords.push_back({0, 0.0, 1.0});
    if (shuffle) std::shuffle(coords.begin(), coords.end(), rng);
    return coords;
}

// All seven outputs interleaved in one buffer (21 doubles per point, plus a leading offset), or
// only some of them, depending on the derivative order.
struct Interleaved {
    static constexpr size_t kStride = 23, kOffset = 2;
    std::vector<double> data;
    EvalOutputs outputs;
    Interleaved(size_t count, int order, bool normal) : data(kOffset + count * kStride, -777.0) {
        auto bind = [&](double*& ptr, BufferDescriptor& desc, size_t slot) {
            ptr = data.data();
            desc.offset = kOffset + 3 * slot;
            desc.stride = kStride;
        };
        bind(outputs.position, outputs.positionDesc, 0);
        if (order >= 1) {
            bind(outputs.du, outputs.duDesc, 1);
            bind(outputs.dv, outputs.dvDesc, 2);
        }
        if (order >= 2) {
            bind(outputs.duu, outputs.duuDesc, 3);
            bind(outputs.duv, outputs.duvDesc, 4);
            bind(outputs.dvv, outputs.dvvDesc, 5);
        }
        if (normal) bind(outputs.normal, outputs.normalDesc, 6);
    }
};

// Largest difference relative to the scale of each output (max |reference| over all points of
// that output), so that values near zero are compared at the precision their sums carry.
double maxRelativeDifference(const Interleaved& ref, const Interleaved& fast, size_t count) {
    double worst = 0.0;
    EXPECT_EQ(ref.data[0], fast.data[0]); // the offset region is untouched
    EXPECT_EQ(fast.data[0], -777.0);
    for (size_t slot = 0; slot < 7; ++slot) {
        double scale = 0.0;
        for (size_t i = 0; i < count; ++i)
            for (size_t c = 0; c < 3; ++c)
                scale = std::max(scale, std::abs(ref.data[Interleaved::kOffset + i * Interleaved::kStride + 3 * slot + c]));
        for (size_t i = 0; i < count; ++i)
            for (size_t c = 0; c < 3; ++c) {
                const size_t at = Interleaved::kOffset + i * Interleaved::kStride + 3 * slot + c;
                if (ref.data[at] == -777.0) {
                    EXPECT_EQ(fast.data[at], -777.0) << "slot " << slot << " written, not requested";
                    continue;
                }
                worst = std::max(worst, std::abs(ref.data[at] - fast.data[at]) / std::max(scale, 1e-300));
            }
    }
    return worst;
}

void compare(PatchType type, int order, bool normal, bool shuffle, unsigned threads) {
    std::mt19937 rng(1234 + int(type) * 10 + order);
    const PatchTable table = randomTable(type, 40, rng);
    const std::vector<PatchCoord> coords = randomCoords(table, 37, shuffle, rng); // 37: odd tails
    Interleaved ref(coords.size(), order, normal), fast(coords.size(), order, normal);
    evaluatePatches(table, coords.data(), coords.size(), ref.outputs);
    FastEvalOptions options;
    options.threads = threads;
    options.minPointsPerThread = 64; // really use the threads on this small input
    evaluatePatchesFast(table, coords.data(), coords.size(), fast.outputs, options);
    EXPECT_LT(maxRelativeDifference(ref, fast, coords.size()), 1e-12)
        << "type " << int(type) << " order " << order << " normal " << normal << " shuffle " << shuffle
        << " threads " << threads;
}

const PatchType kTypes[] = {PatchType::QuinticTriangle, PatchType::BBSurface, PatchType::BBCurve};

} // namespace

TEST(EvaluateFast, AgreesWithReferenceOnPatchRuns) {
    for (PatchType type : kTypes)
        for (int order = 0; order <= 2; ++order) compare(type, order, order >= 1, false, 1);
}

TEST(EvaluateFast, AgreesWithReferenceOnShuffledCoordinates) {
    for (PatchType type : kTypes)
        for (int order = 0; order <= 2; ++order) compare(type, order, order >= 1, true, 1);
}

TEST(EvaluateFast, AgreesWithReferenceOnThreeThreads) {
    for (PatchType type : kTypes)
        for (int order = 0; order <= 2; ++order) {
            compare(type, order, false, true, 3);
            compare(type, order, order >= 1, false, 3);
        }
}

TEST(EvaluateFast, NormalOnlyAndDegenerateCornerUseTheReferenceFallback) {
    // b410 on b500: du = 0 at (0, 0), so cross(du, dv) = 0 there and the normal comes from the
    // second-order fallback.
    PatchTable t;
    t.type = PatchType::QuinticTriangle;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> d(-1.0, 1.0);
    for (uint32_t k = 0; k <= 5; ++k)
        for (uint32_t j = 0; j + k <= 5; ++j) {
            glm::dvec3 p(d(rng), d(rng), d(rng));
            if (k == 0 && j <= 1) p = glm::dvec3(0.0); // b500 = b410
            t.controlPoints.push_back(glm::dvec4(p, 1.0));
        }
    for (uint32_t i = 0; i < 21; ++i) t.controlIndices.push_back(i);
    const std::vector<PatchCoord> coords = {{0, 0.0, 0.0}, {0, 0.25, 0.25}, {0, 0.0, 0.0}};
    std::vector<double> ref(9, 0.0), fast(9, 0.0);
    EvalOutputs r, f;
    r.normal = ref.data();
    f.normal = fast.data();
    evaluatePatches(t, coords.data(), coords.size(), r);
    evaluatePatchesFast(t, coords.data(), coords.size(), f);
    for (size_t i = 0; i < 9; ++i) EXPECT_NEAR(ref[i], fast[i], 1e-12) << i;
    EXPECT_NEAR(std::sqrt(fast[0] * fast[0] + fast[1] * fast[1] + fast[2] * fast[2]), 1.0, 1e-12);
}

TEST(EvaluateFast, ZeroCoordinatesWriteNothing) {
    std::mt19937 rng(3);
    const PatchTable table = randomTable(PatchType::BBSurface, 2, rng);
    std::vector<double> out(3, 5.0);
    EvalOutputs o;
    o.position = out.data();
    evaluatePatchesFast(table, nullptr, 0, o);
    EXPECT_EQ(out[0], 5.0);
}
