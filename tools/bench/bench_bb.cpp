// Rational BB spline throughput on a 1000 x 1000 grid (999 x 999 patches): build (including the
// per-patch denominator proof) and CPU evaluation with 0, 1 and 2 derivative orders, each next
// to a memcpy of the same output size measured in the same run (counter x_memcpy = time / memcpy
// time). Nothing asserts on time.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "quintess/bb_spline.h"
#include "quintess/evaluate.h"

namespace quintess::bench {
namespace {

constexpr uint32_t kGrid = 1000;
constexpr size_t kCoords = 1000000;

struct Input {
    std::vector<glm::dvec3> points;
    std::vector<double> weights;
};

const Input& input() {
    static const Input in = [] {
        Input r;
        std::mt19937 rng(1);
        std::uniform_real_distribution<double> w(0.6, 1.6), j(-0.2, 0.2);
        for (uint32_t y = 0; y < kGrid; ++y)
            for (uint32_t x = 0; x < kGrid; ++x) {
                r.points.push_back({x + j(rng), y + j(rng), std::sin(0.05 * x) * std::cos(0.03 * y) * 10.0});
                r.weights.push_back(w(rng));
            }
        return r;
    }();
    return in;
}

const PatchTable& table() {
    static const PatchTable t = [] {
        const Input& in = input();
        Result<BBSpline> s = buildBBSplineSurface(kGrid, kGrid, in.points, in.weights, EndCondition::Natural,
                                                  EndCondition::Natural);
        if (!s) std::abort();
        return std::move(s).value().table;
    }();
    return t;
}

// Random patches (every lookup misses the cache: the table is ~100 MB) or the same coordinates
// sorted by patch (a tessellator's access pattern).
const std::vector<PatchCoord>& coords(bool sorted) {
    static const std::vector<PatchCoord> random = [] {
        std::mt19937 rng(2);
        std::uniform_int_distribution<uint32_t> p(0, table().patchCount() - 1);
        std::uniform_real_distribution<double> uv(0.0, 1.0);
        std::vector<PatchCoord> r(kCoords);
        for (PatchCoord& x : r) x = {p(rng), uv(rng), uv(rng)};
        return r;
    }();
    static const std::vector<PatchCoord> ordered = [] {
        std::vector<PatchCoord> r = random;
        std::sort(r.begin(), r.end(), [](const PatchCoord& a, const PatchCoord& b) { return a.patch < b.patch; });
        return r;
    }();
    return sorted ? ordered : random;
}

size_t outputDoubles(int derivatives) { return derivatives == 0 ? 3 : derivatives == 1 ? 9 : 18; }

// Best of a few memcpys of `bytes`, in seconds: the baseline for the same run.
double memcpySeconds(size_t bytes) {
    std::vector<char> a(bytes, 1), b(bytes, 0);
    double best = 1e30;
    for (int i = 0; i < 5; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        std::memcpy(b.data(), a.data(), bytes);
        benchmark::ClobberMemory();
        best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    benchmark::DoNotOptimize(b.data());
    return best;
}

void BM_BuildSurface(benchmark::State& state) {
    const Input& in = input();
    const size_t bytes = (size_t(kGrid) + 2) * (kGrid + 2) * sizeof(glm::dvec4) +
                         size_t(kGrid - 1) * (kGrid - 1) * 16 * sizeof(uint32_t);
    const double base = memcpySeconds(bytes);
    double seconds = 0.0;
    double minDen = 0.0;
    for (auto _ : state) {
        const auto t0 = std::chrono::steady_clock::now();
        Result<BBSpline> s = buildBBSplineSurface(kGrid, kGrid, in.points, in.weights, EndCondition::Natural,
                                                  EndCondition::Natural);
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (!s) state.SkipWithError(s.error().message.c_str());
        else minDen = s->minDenominator;
        benchmark::DoNotOptimize(s);
    }
    state.SetItemsProcessed(int64_t(state.iterations()) * kGrid * kGrid); // grid points
    state.counters["patches"] = double(kGrid - 1) * (kGrid - 1);
    state.counters["min_den"] = minDen;
    state.counters["memcpy_ms"] = base * 1e3;
    state.counters["x_memcpy"] = seconds / double(state.iterations()) / base;
}

void BM_Evaluate(benchmark::State& state) {
    const int derivatives = int(state.range(0));
    const PatchTable& t = table();
    const std::vector<PatchCoord>& c = coords(state.range(1) != 0);
    std::vector<double> pos(3 * kCoords), d1(6 * kCoords), d2(9 * kCoords);
    EvalOutputs out;
    out.position = pos.data();
    if (derivatives >= 1) {
        out.du = d1.data();
        out.duDesc = {0, 3, 6};
        out.dv = d1.data();
        out.dvDesc = {3, 3, 6};
    }
    if (derivatives >= 2) {
        out.duu = d2.data();
        out.duuDesc = {0, 3, 9};
        out.duv = d2.data();
        out.duvDesc = {3, 3, 9};
        out.dvv = d2.data();
        out.dvvDesc = {6, 3, 9};
    }
    const size_t bytes = outputDoubles(derivatives) * sizeof(double) * kCoords;
    const double base = memcpySeconds(bytes);
    double seconds = 0.0;
    for (auto _ : state) {
        const auto t0 = std::chrono::steady_clock::now();
        evaluatePatches(t, c.data(), c.size(), out);
        benchmark::ClobberMemory();
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(kCoords));
    state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(bytes));
    state.counters["memcpy_GB/s"] = double(bytes) / base * 1e-9;
    state.counters["x_memcpy"] = seconds / double(state.iterations()) / base;
}

// The baseline on its own line, same sizes as BM_Evaluate's outputs.
void BM_MemcpyOutput(benchmark::State& state) {
    const size_t bytes = outputDoubles(int(state.range(0))) * sizeof(double) * kCoords;
    std::vector<char> a(bytes, 1), b(bytes, 0);
    for (auto _ : state) {
        std::memcpy(b.data(), a.data(), bytes);
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(kCoords));
    state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(bytes));
}

} // namespace

BENCHMARK(BM_BuildSurface)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Evaluate)->ArgsProduct({{0, 1, 2}, {0, 1}})->ArgNames({"derivatives", "sorted"})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_MemcpyOutput)->Arg(0)->Arg(1)->Arg(2)->ArgName("derivatives")->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace quintess::bench

BENCHMARK_MAIN();
