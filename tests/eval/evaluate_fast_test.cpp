// evaluatePatchesFast against the reference evaluator (evaluatePatches): random nets of every
// patch type (polynomial and rational), every derivative order, four output layouts (separate
// packed buffers: the in-register interleaving path; packed with an offset; stride 4; all
// outputs interleaved with stride 23), coordinates in runs of every length from 1 to 97 (the
// block, tail, overlap and write-ahead paths) and in random order, one thread and two, on every
// SIMD level this CPU has.
//
// The tolerance is 1e-12 relative to each output's magnitude (the largest |reference| of that
// output over the input). `ToleranceIsTight` checks that this detects a parameter error of
// 1e-9, so the comparison is not vacuous.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "quintess/evaluate.h"

namespace quintess::test {

namespace {

constexpr double kTolerance = 1e-12;
constexpr double kSentinel = -777.0;

// `patches` patches over a shared pool of random control points (indices random too, so that
// points really are shared and fetched indirectly). Rational types get weights in [0.5, 2]
// (ratio < 4.55: positive denominators), except that every third patch gets w = 1 everywhere
// (the polynomial kernels). `rationalTriangles`: quintic triangles with weights too (the table
// builders never make them, but the evaluators accept them).
PatchTable randomTable(PatchType type, uint32_t patches, std::mt19937& rng, bool rationalTriangles = false) {
    std::uniform_real_distribution<double> d(-1.0, 1.0), w(0.5, 2.0);
    PatchTable t;
    t.type = type;
    const uint32_t n = pointsPerPatch(type);
    const bool rational = !isTrianglePatch(type) || rationalTriangles;
    // Points [0, pool) have weights, points [pool, 2 pool) have w = 1.
    const uint32_t pool = patches * n / 2 + n;
    for (uint32_t i = 0; i < 2 * pool; ++i) {
        const double weight = rational && i < pool ? w(rng) : 1.0;
        t.controlPoints.push_back(glm::dvec4(d(rng) * weight, d(rng) * weight, d(rng) * weight, weight));
    }
    std::uniform_int_distribution<uint32_t> pick(0, pool - 1);
    for (uint32_t p = 0; p < patches; ++p) {
        const uint32_t base = rational && p % 3 != 2 ? 0 : pool;
        for (uint32_t k = 0; k < n; ++k) t.controlIndices.push_back(base + pick(rng));
    }
    return t;
}

PatchCoord randomCoord(const PatchTable& t, uint32_t patch, std::mt19937& rng) {
    std::uniform_real_distribution<double> d(0.0, 1.0);
    double u = d(rng), v = d(rng);
    if (isTrianglePatch(t.type) && u + v > 1.0) {
        u = 1.0 - u;
        v = 1.0 - v;
    }
    return {patch, u, v};
}

enum class Order { Runs, Shuffled };

// Runs of every length 1..17 and some long ones, on random patches, then the domain corners
// and edges (u or v exactly 0 or 1); or the same coordinates shuffled (runs of about 1).
std::vector<PatchCoord> makeCoords(const PatchTable& t, Order order, size_t minCount, std::mt19937& rng) {
    static const size_t kLengths[] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 23, 31, 32, 33, 64, 97};
    std::uniform_int_distribution<uint32_t> patch(0, t.patchCount() - 1);
    std::vector<PatchCoord> coords;
    for (size_t r = 0; coords.size() < minCount; ++r) {
        const uint32_t p = patch(rng);
        for (size_t i = 0; i < kLengths[r % std::size(kLengths)]; ++i) coords.push_back(randomCoord(t, p, rng));
    }
    for (uint32_t p : {0u, t.patchCount() - 1}) {
        coords.push_back({p, 0.0, 0.0});
        coords.push_back({p, 1.0, 0.0});
        coords.push_back({p, 0.0, 1.0});
        coords.push_back({p, 0.5, 0.0});
        coords.push_back({p, 0.0, 0.5});
        if (!isTrianglePatch(t.type)) coords.push_back({p, 1.0, 1.0});
        else coords.push_back({p, 1e-9, 2e-9});  // next to a corner: the Gregory blend's limit
    }
    if (order == Order::Shuffled) std::shuffle(coords.begin(), coords.end(), rng);
    return coords;
}

// Output layouts. Packed: one buffer per output, 3 doubles per element (the interleaving store
// path); PackedOffset: the same after `offset` doubles; Stride4: 4 doubles per element;
// Interleaved: all seven outputs in one buffer, 23 doubles per element, after 2 doubles.
enum class Layout { Packed, PackedOffset, Stride4, Interleaved };

const char* name(Layout l) {
    switch (l) {
    case Layout::Packed: return "packed";
    case Layout::PackedOffset: return "packed+offset";
    case Layout::Stride4: return "stride 4";
    case Layout::Interleaved: return "interleaved";
    }
    return "?";
}

// The seven outputs of one evaluation, in some layout, with sentinels everywhere else
// (including 16 doubles past the end, which nothing may touch).
struct Outputs {
    static constexpr size_t kSlack = 16;
    Layout layout;
    size_t count;
    bool requested[7] = {};
    std::vector<double> buffers[7]; // Interleaved: all in buffers[0]
    EvalOutputs eval;

    size_t offset(size_t slot) const {
        switch (layout) {
        case Layout::Packed: return 0;
        case Layout::PackedOffset: return 5;
        case Layout::Stride4: return 1;
        case Layout::Interleaved: return 2 + 3 * slot;
        }
        return 0;
    }
    size_t stride() const {
        return layout == Layout::Interleaved ? 23 : layout == Layout::Stride4 ? 4 : 3;
    }
    const std::vector<double>& buffer(size_t slot) const {
        return buffers[layout == Layout::Interleaved ? 0 : slot];
    }
    double at(size_t slot, size_t i, size_t c) const { return buffer(slot)[offset(slot) + i * stride() + c]; }

    Outputs(Layout l, size_t n, int order, bool normal) : layout(l), count(n) {
        requested[0] = true;
        requested[1] = requested[2] = order >= 1;
        requested[3] = requested[4] = requested[5] = order >= 2;
        requested[6] = normal;
        const size_t size = (layout == Layout::Interleaved ? 2 + 23 * n : offset(0) + stride() * n) + kSlack;
        double* ptr[7];
        BufferDescriptor* desc[7] = {&eval.positionDesc, &eval.duDesc, &eval.dvDesc, &eval.duuDesc,
                                     &eval.duvDesc, &eval.dvvDesc, &eval.normalDesc};
        for (size_t s = 0; s < 7; ++s) {
            if (layout != Layout::Interleaved || s == 0) buffers[s].assign(size, kSentinel);
            ptr[s] = requested[s] ? buffers[layout == Layout::Interleaved ? 0 : s].data() : nullptr;
            desc[s]->offset = offset(s);
            desc[s]->stride = stride();
        }
        eval.position = ptr[0];
        eval.du = ptr[1];
        eval.dv = ptr[2];
        eval.duu = ptr[3];
        eval.duv = ptr[4];
        eval.dvv = ptr[5];
        eval.normal = ptr[6];
    }
};

// Largest difference relative to each output's magnitude; also fails the test where a
// requested value is missing or anything outside the requested elements was written.
double compareOutputs(const Outputs& ref, const Outputs& fast, const std::string& what) {
    double worst = 0.0;
    for (size_t slot = 0; slot < 7; ++slot) {
        if (!ref.requested[slot]) continue;
        double scale = 0.0;
        for (size_t i = 0; i < ref.count; ++i)
            for (size_t c = 0; c < 3; ++c) scale = std::max(scale, std::abs(ref.at(slot, i, c)));
        for (size_t i = 0; i < ref.count; ++i)
            for (size_t c = 0; c < 3; ++c) {
                const double r = ref.at(slot, i, c), f = fast.at(slot, i, c);
                if (f == kSentinel && r != kSentinel) {
                    ADD_FAILURE() << what << ": slot " << slot << " element " << i << " not written";
                    return 1.0;
                }
                worst = std::max(worst, std::abs(r - f) / std::max(scale, 1e-300));
            }
    }
    // Everything the reference left alone (gaps between strided elements, offsets, the slack
    // past the end, outputs not requested) is still the sentinel.
    for (size_t b = 0; b < 7; ++b) {
        const std::vector<double>& rb = ref.buffers[b];
        const std::vector<double>& fb = fast.buffers[b];
        for (size_t k = 0; k < rb.size(); ++k)
            if (rb[k] == kSentinel && fb[k] != kSentinel) {
                ADD_FAILURE() << what << ": buffer " << b << " index " << k << " written outside the outputs";
                return 1.0;
            }
    }
    return worst;
}

std::vector<SimdLevel> levelsOfThisCpu() {
    std::vector<SimdLevel> levels;
    for (SimdLevel l : {SimdLevel::Baseline, SimdLevel::Avx2, SimdLevel::Avx512})
        if (fastEvalSimdLevel(l) == l) levels.push_back(l);
    return levels;
}

const char* name(SimdLevel l) {
    return l == SimdLevel::Avx512 ? "avx512" : l == SimdLevel::Avx2 ? "avx2" : "baseline";
}

struct Case {
    PatchType type;
    bool rationalTriangles = false;
    int order = 0;
    bool normal = false;
    Order coordOrder = Order::Runs;
    Layout layout = Layout::Packed;
    unsigned threads = 1;
    size_t minCount = 600;
};

// Worst relative difference over every SIMD level; each level is also checked on its own.
double check(const Case& k) {
    std::mt19937 rng(1234 + int(k.type) * 100 + k.order * 10 + int(k.layout) + (k.rationalTriangles ? 7 : 0));
    const PatchTable table = randomTable(k.type, 50, rng, k.rationalTriangles);
    const std::vector<PatchCoord> coords = makeCoords(table, k.coordOrder, k.minCount, rng);
    Outputs ref(k.layout, coords.size(), k.order, k.normal);
    evaluatePatches(table, coords.data(), coords.size(), ref.eval);
    double worst = 0.0;
    for (SimdLevel level : levelsOfThisCpu()) {
        Outputs fast(k.layout, coords.size(), k.order, k.normal);
        FastEvalOptions options;
        options.threads = k.threads;
        options.minPointsPerThread = 64; // really use the threads on this small input
        options.simd = level;
        evaluatePatchesFast(table, coords.data(), coords.size(), fast.eval, options);
        const std::string what = std::string("type ") + std::to_string(int(k.type)) +
                                 (k.rationalTriangles ? " (rational)" : "") + " order " +
                                 std::to_string(k.order) + (k.normal ? " +normal" : "") +
                                 (k.coordOrder == Order::Shuffled ? " shuffled" : " runs") + " " +
                                 name(k.layout) + " threads " + std::to_string(k.threads) + " " + name(level);
        const double d = compareOutputs(ref, fast, what);
        EXPECT_LT(d, kTolerance) << what;
        worst = std::max(worst, d);
    }
    return worst;
}

const PatchType kTypes[] = {PatchType::QuinticTriangle, PatchType::BBSurface, PatchType::BBCurve,
                            PatchType::GregoryTriangle};
const Layout kLayouts[] = {Layout::Packed, Layout::PackedOffset, Layout::Stride4, Layout::Interleaved};

} // namespace

TEST(EvaluateFast, SimdLevels) {
    const SimdLevel best = fastEvalSimdLevel();
    EXPECT_NE(best, SimdLevel::Auto);
    EXPECT_EQ(fastEvalSimdLevel(SimdLevel::Auto), best);
    EXPECT_EQ(fastEvalSimdLevel(SimdLevel::Baseline), SimdLevel::Baseline);
    // Asking for more than the CPU has gives the best it has.
    EXPECT_EQ(fastEvalSimdLevel(SimdLevel::Avx512), best);
    std::printf("evaluatePatchesFast SIMD levels here:");
    for (SimdLevel l : levelsOfThisCpu()) std::printf(" %s", name(l));
    std::printf("\n");
}

TEST(EvaluateFast, AgreesWithReferenceOnRunsEveryLayout) {
    for (PatchType type : kTypes)
        for (int order = 0; order <= 2; ++order) {
            double worst = 0.0;
            for (Layout layout : kLayouts) {
                Case k{type};
                k.order = order;
                k.normal = order >= 1 && type != PatchType::BBCurve;
                k.layout = layout;
                worst = std::max(worst, check(k));
            }
            std::printf("type %d order %d: worst relative difference %.2g\n", int(type), order, worst);
        }
}

TEST(EvaluateFast, AgreesWithReferenceOnShuffledCoordinates) {
    for (PatchType type : kTypes)
        for (int order = 0; order <= 2; ++order)
            for (Layout layout : {Layout::Packed, Layout::Interleaved}) {
                Case k{type};
                k.order = order;
                k.normal = order >= 1;
                k.coordOrder = Order::Shuffled;
                k.layout = layout;
                check(k);
            }
}

TEST(EvaluateFast, AgreesWithReferenceOnRationalTriangles) {
    for (int order = 0; order <= 2; ++order)
        for (Order o : {Order::Runs, Order::Shuffled}) {
            Case k{PatchType::QuinticTriangle};
            k.rationalTriangles = true;
            k.order = order;
            k.normal = order >= 1;
            k.coordOrder = o;
            check(k);
        }
}

TEST(EvaluateFast, AgreesWithReferenceOnTwoThreads) {
    // Large enough for several chunks per thread (chunks are >= 2048 coordinates), so that runs
    // are cut at chunk boundaries and every chunk ends with a partial block.
    for (PatchType type : kTypes)
        for (int order = 0; order <= 2; ++order)
            for (Order o : {Order::Runs, Order::Shuffled}) {
                Case k{type};
                k.order = order;
                k.normal = order == 1;
                k.coordOrder = o;
                k.threads = 2;
                k.minCount = 9000;
                k.layout = order == 2 ? Layout::Interleaved : Layout::Packed;
                check(k);
            }
}

TEST(EvaluateFast, ToleranceIsTight) {
    // The same coordinates shifted by 1e-9 in u must fail the comparison: it can catch real
    // errors, far below anything visible.
    std::mt19937 rng(99);
    for (PatchType type : {PatchType::QuinticTriangle, PatchType::BBSurface, PatchType::GregoryTriangle}) {
        const PatchTable table = randomTable(type, 20, rng);
        std::vector<PatchCoord> coords = makeCoords(table, Order::Runs, 200, rng);
        Outputs ref(Layout::Packed, coords.size(), 1, false), fast(Layout::Packed, coords.size(), 1, false);
        evaluatePatches(table, coords.data(), coords.size(), ref.eval);
        for (PatchCoord& c : coords) c.u = c.u > 0.5 ? c.u - 1e-9 : c.u + 1e-9;
        evaluatePatchesFast(table, coords.data(), coords.size(), fast.eval);
        EXPECT_GT(compareOutputs(ref, fast, "shifted"), 10 * kTolerance);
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
    // Runs of 3 and of 11 (the degenerate point inside a full block and in a tail).
    std::vector<PatchCoord> coords = {{0, 0.0, 0.0}, {0, 0.25, 0.25}, {0, 0.0, 0.0}};
    for (int i = 0; i < 11; ++i) coords.push_back({0, i == 9 ? 0.0 : 0.05 * i, 0.0});
    for (SimdLevel level : levelsOfThisCpu()) {
        std::vector<double> ref(3 * coords.size(), 0.0), fast(3 * coords.size(), 0.0);
        EvalOutputs r, f;
        r.normal = ref.data();
        f.normal = fast.data();
        FastEvalOptions options;
        options.simd = level;
        evaluatePatches(t, coords.data(), coords.size(), r);
        evaluatePatchesFast(t, coords.data(), coords.size(), f, options);
        for (size_t i = 0; i < ref.size(); ++i) EXPECT_NEAR(ref[i], fast[i], 1e-12) << i << " " << name(level);
        EXPECT_NEAR(std::sqrt(fast[0] * fast[0] + fast[1] * fast[1] + fast[2] * fast[2]), 1.0, 1e-12);
    }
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

} // namespace quintess::test
