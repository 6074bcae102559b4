// quintess-bench: construction and evaluation throughput against OpenSubdiv, a memory-bandwidth
// bound and the lavapipe compute evaluator, all measured in one run on the same inputs, reported
// as a table with ratio columns (or JSON with --json). Nothing asserts on time: on a shared
// machine only same-run ratios mean something. docs/PERFORMANCE.md explains every figure.
//
//   construction  ours: buildG1Patches (topology, normals, tangents, G1 solve; phase timers from
//                 its progress callback). OpenSubdiv: Far::TopologyRefinerFactory (Loop) +
//                 RefineAdaptive + PatchTableFactory (Gregory end caps), the usual patch-table
//                 build of a Loop limit surface of the same mesh.
//   evaluation    ours: evaluatePatchesFast (all cores, double) and the reference evaluatePatches;
//                 OpenSubdiv: Osd::CpuEvaluator::EvalPatches (one thread, float) on the same
//                 per-face (u, v) samples, patch handles from Far::PatchMap found beforehand.
//   bandwidth     memset and memcpy of the position output itself on as many threads as the
//                 evaluator uses: the bound for "positions only", timed alternately with our
//                 evaluation. Every timed evaluation and bound run starts with the caches
//                 evicted (evictCaches), so that the bound is not the L3 bandwidth of an output
//                 left there by the previous repetition; the warm figures are reported beside it.
//   memory        the counting allocator of bench_memory.cpp: peak heap growth during a build,
//                 and the live heap of the result (patch table) after it.
//   per pose      an animated mesh (bench_pose.cpp): PosePlan::update, local and global
//                 construction, against OpenSubdiv's per-frame stencils (EvalStencils), on the
//                 icospheres, the same with random edge flips (irregular vertices everywhere,
//                 bench_meshes.cpp) and the scan.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include <opensubdiv/far/patchMap.h>
#include <opensubdiv/osd/cpuEvaluator.h>
#include <opensubdiv/osd/cpuPatchTable.h>
#include <opensubdiv/osd/cpuVertexBuffer.h>
#include <opensubdiv/version.h>

#include "bench_common.h"
#include "bench_memory.h"
#include "bench_meshes.h"
#include "bench_osd.h"
#include "bench_plot.h"
#include "bench_pose.h"
#include "quintess/bb_spline.h"
#include "quintess/evaluate.h"
#include "quintess/g1_quintic.h"
#include "quintess/mesh.h"
#include "quintess/mesh_generators.h"
#include "quintess/mesh_topology.h"

#if QUINTESS_BENCH_GPU
#include "bench_cull.h"
#include "quintess/vk_commands.h"
#include "quintess/vk_context.h"
#include "quintess/vk_evaluator.h"
#include "quintess/vk_glsl_compiler.h"
#endif

namespace quintess::bench {

namespace Far = OpenSubdiv::Far;
namespace Osd = OpenSubdiv::Osd;
using Json = nlohmann::ordered_json;

namespace {

unsigned gEvictThreads = 1; // threads of evictCaches: --threads

// Smallest time of repeated runs: at least one run, more until `budget` seconds are spent or
// `maxRuns` is reached. The minimum is the least noisy estimate on a shared machine. `before`
// (untimed) runs before every run.
double bestTime(const std::function<void()>& f, double budget = 0.3, int maxRuns = 10,
                const std::function<void()>& before = {}) {
    double best = 1e300, spent = 0.0;
    for (int run = 0; run < maxRuns && (run == 0 || spent < budget); ++run) {
        if (before) before();
        const auto t0 = Clock::now();
        f();
        const double t = seconds(t0, Clock::now());
        best = std::min(best, t);
        spent += t;
    }
    return best;
}

struct Args {
    bool quick = false, json = false, gpu = true;
    uint64_t maxFaces = 0;        // 0: 1.3M (full) or 100k (quick)
    uint64_t maxG1Faces = 0;      // 0: 1.4M (full) or 5.2k (quick)
    uint64_t maxPoseGlobalFaces = 0; // 0: 20.5k (full) or 5.2k (quick)
    int poses = 6;
    std::string meshPath;         // a scan, e.g. CGAL's armadillo.off
    std::string plotPath;
    std::string jsonPath;         // also write the JSON object here (table and JSON of one run)
    uint32_t grid = 0;            // BB grid side; 0: 1000 (full) or 300 (quick)
    size_t evalPoints = 0;        // 0: 2M (full) or 500k (quick)
    int osdLevel = 2;
    unsigned threads = 0;
};

void usage() {
    std::puts(
        "quintess-bench [--quick] [--json] [--max-faces N] [--max-g1-faces N] [--mesh FILE]\n"
        "               [--plot FILE.png] [--json-file FILE]\n"
        "               [--grid N] [--eval-points N] [--osd-level L] [--threads T] [--no-gpu]\n"
        "               [--max-pose-global-faces N] [--poses N]\n"
        "  --quick        meshes up to ~100k faces, 300x300 BB grid, 500k evaluation points\n"
        "  --max-faces N  skip icospheres above N faces (the smoke test uses a few thousand)\n"
        "  --max-g1-faces N  build our G1 patches only up to N faces (default 1.4M: icosphere(8),\n"
        "                 about 100 s and 6 GB of heap; quick 5.2k;\n"
        "                 OpenSubdiv still runs on every mesh)\n"
        "  --max-pose-global-faces N  pose the global construction only up to N faces (it solves\n"
        "                 the whole mesh per pose; default 20.5k, quick 5.2k)\n"
        "  --poses N      distinct poses of the per-pose stage (default 6)\n"
        "  --mesh FILE    also build a scanned mesh (OBJ/OFF/PLY), e.g. CGAL's armadillo.off\n"
        "                 (docs/PERFORMANCE.md: how to get it from Debian's libcgal-demo)\n"
        "  --plot FILE    PNG of construction time per face against mesh size, ours and OSD\n"
        "  --json-file F  also write the JSON object to F (with the table on stdout)\n"
        "  --osd-level L  OpenSubdiv adaptive isolation level (default 2)\n"
        "  --threads T    threads of evaluatePatchesFast, of the bandwidth bound and of our G1\n"
        "                 solve in parts (default: all)");
}

std::optional<Args> parseArgs(int argc, char** argv) {
    Args a;
    for (int i = 1; i < argc; ++i) {
        const std::string s = argv[i];
        auto next = [&]() -> const char* {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "quintess-bench: %s needs a value\n", s.c_str());
                std::exit(2);
            }
            return argv[++i];
        };
        if (s == "--quick") a.quick = true;
        else if (s == "--json") a.json = true;
        else if (s == "--no-gpu") a.gpu = false;
        else if (s == "--max-faces") a.maxFaces = std::strtoull(next(), nullptr, 10);
        else if (s == "--max-g1-faces") a.maxG1Faces = std::strtoull(next(), nullptr, 10);
        else if (s == "--max-pose-global-faces") a.maxPoseGlobalFaces = std::strtoull(next(), nullptr, 10);
        else if (s == "--poses") a.poses = std::max(2, std::atoi(next()));
        else if (s == "--mesh") a.meshPath = next();
        else if (s == "--plot") a.plotPath = next();
        else if (s == "--json-file") a.jsonPath = next();
        else if (s == "--grid") a.grid = uint32_t(std::strtoul(next(), nullptr, 10));
        else if (s == "--eval-points") a.evalPoints = std::strtoull(next(), nullptr, 10);
        else if (s == "--osd-level") a.osdLevel = std::atoi(next());
        else if (s == "--threads") a.threads = unsigned(std::atoi(next()));
        else if (s == "--help" || s == "-h") {
            usage();
            std::exit(0);
        } else {
            std::fprintf(stderr, "quintess-bench: unknown option %s\n", s.c_str());
            usage();
            return std::nullopt;
        }
    }
    if (!a.maxFaces) a.maxFaces = a.quick ? 100000 : 1400000;
    if (!a.maxG1Faces) a.maxG1Faces = a.quick ? 5200 : 1400000;
    if (!a.maxPoseGlobalFaces) a.maxPoseGlobalFaces = a.quick ? 5200 : 20500;
    if (!a.grid) a.grid = a.quick ? 300 : 1000;
    if (!a.evalPoints) a.evalPoints = a.quick ? 500000 : 2000000;
    if (a.osdLevel < 1 || a.osdLevel > 10) a.osdLevel = 2;
    if (!a.threads) a.threads = std::max(1u, std::thread::hardware_concurrency());
    gEvictThreads = a.threads;
    return a;
}

// ---- machine -----------------------------------------------------------------------------------

std::string cpuModel() {
    std::ifstream f("/proc/cpuinfo");
    std::string line;
    while (std::getline(f, line))
        if (line.rfind("model name", 0) == 0) {
            const size_t colon = line.find(':');
            return colon == std::string::npos ? line : line.substr(colon + 2);
        }
    return "unknown";
}

double loadAverage() {
    std::ifstream f("/proc/loadavg");
    double l = 0.0;
    f >> l;
    return l;
}

// ---- construction --------------------------------------------------------------------------------

struct BuildRow {
    std::string name;
    size_t faces = 0;
    bool oursOk = false;
    std::string oursError;
    double oursSec = 0.0, osdSec = 0.0;
    int64_t oursPeak = 0, osdPeak = 0;        // heap growth during the build
    int64_t oursTable = 0, osdTable = 0;      // live heap of the result
    std::vector<std::pair<std::string, double>> phases; // ours, from G1Options::progress
    G1BuildReport report;
    std::optional<PatchTable> table; // ours, kept for the evaluation benchmark
};

// Runs after buildTopology accepted the mesh: OpenSubdiv corrupts memory on bad indices.
void measureOsdBuild(const TriangleMesh& mesh, int level, BuildRow& row, bool repeat) {
    const OsdMesh o = toOsd(mesh);
    row.osdSec = bestTime(
        [&] {
            Far::TopologyRefiner* r = osdRefiner(mesh, o);
            Far::PatchTable* pt = osdPatchTable(*r, level);
            delete pt;
            delete r;
        },
        repeat ? 0.3 : 0.0, repeat ? 5 : 1);
    const int64_t before = bench::liveBytes();
    bench::resetPeak();
    Far::TopologyRefiner* r = osdRefiner(mesh, o);
    Far::PatchTable* pt = osdPatchTable(*r, level);
    row.osdPeak = bench::peakBytes() - before;
    delete r;
    row.osdTable = bench::liveBytes() - before;
    delete pt;
}

// One run measures time, heap and phases together (the counting allocator costs a few atomics
// per allocation); fast builds are then timed again for the best of several.
void measureOursBuild(const TriangleMesh& mesh, BuildRow& row, bool repeat, unsigned threads) {
    G1Options opt;
    opt.threads = int(threads);  // the solve in parts (meshes above 12k faces)
    std::string stage;
    Clock::time_point stageStart;
    opt.progress = [&](const char* s, double) {
        const auto now = Clock::now();
        if (stage != s) {
            // Before the first report: topology, creases and normals.
            row.phases.emplace_back(stage.empty() ? "topology+normals" : stage, seconds(stageStart, now));
            stage = s;
            stageStart = now;
        }
    };
    const int64_t before = bench::liveBytes();
    bench::resetPeak();
    const auto t0 = Clock::now();
    stageStart = t0;
    Result<PatchTable> t = buildG1Patches(mesh, opt, &row.report);
    const auto t1 = Clock::now();
    if (!stage.empty()) row.phases.emplace_back(stage, seconds(stageStart, t1));
    row.oursPeak = bench::peakBytes() - before;
    row.oursTable = bench::liveBytes() - before;
    row.oursSec = seconds(t0, t1);
    row.oursOk = t.ok();
    if (!t.ok()) {
        row.oursError = t.error().message;
        return;
    }
    row.table = std::move(t).value();
    if (repeat && row.oursSec < 0.3)
        row.oursSec = std::min(row.oursSec, bestTime([&] { (void)buildG1Patches(mesh); }, 0.3, 5));
}

// ---- evaluation ----------------------------------------------------------------------------------

// K fixed samples inside the unit triangle (u, v >= 0, u + v <= 1), the same for every face.
std::vector<std::pair<double, double>> triangleSamples(size_t k) {
    std::vector<std::pair<double, double>> s;
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> d(0.0, 1.0);
    for (size_t i = 0; i < k; ++i) {
        double u = d(rng), v = d(rng);
        if (u + v > 1.0) {
            u = 1.0 - u;
            v = 1.0 - v;
        }
        s.emplace_back(u, v);
    }
    return s;
}

// Evicts the caches before a timed evaluation or bound run, so that each starts with its output
// (and input) in memory, not in cache (docs/PERFORMANCE.md: the bound is a fresh-cache bound):
// `threads` threads, one per core like the timed run (cores may have their own L3), each read
// their own 128 MB.
void forThreads(unsigned threads, size_t n, const std::function<void(size_t, size_t)>& f);
void evictCaches(unsigned threads) {
    static std::vector<uint64_t> junk;
    const size_t perThread = std::min<size_t>(size_t(128) << 20, (size_t(1) << 30) / std::max(1u, threads));
    const size_t words = perThread / sizeof(uint64_t) * threads;
    if (junk.size() != words) junk.assign(words, 1);
    static std::atomic<uint64_t> sink{0};
    forThreads(threads, words, [&](size_t a, size_t b) {
        uint64_t sum = 0;
        for (size_t i = a; i < b; ++i) sum += junk[i];
        sink += sum;
    });
}

struct EvalRow {
    std::string name;
    size_t patches = 0, points = 0;
    double oursPos = 0, oursD1 = 0;      // points / s, evaluatePatchesFast
    double refPos = 0, refD1 = 0;        // points / s, reference evaluatePatches
    double osdPos = 0, osdD1 = 0;        // points / s, Osd::CpuEvaluator (0: not measured)
    double maxDiff = 0;                  // max |fast - reference| (pos, du, dv) / bbox diagonal
    double memsetBound = 0, memcpyBound = 0; // points / s at 24 bytes per point, caches evicted
    double memsetWarm = 0, memcpyWarm = 0;   // the same without eviction (output left in cache)
    double bound() const { return std::max(memsetBound, memcpyBound); }
    double warmBound() const { return std::max(memsetWarm, memcpyWarm); }
};

void forThreads(unsigned threads, size_t n, const std::function<void(size_t, size_t)>& f) {
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t)
        pool.emplace_back([&, t] { f(n * t / threads, n * (t + 1) / threads); });
    f(0, n / threads);
    for (auto& th : pool) th.join();
}

// What every timed evaluation and bound run starts from (see evictCaches).
void coldStart() { evictCaches(gEvictThreads); }

// Best times of several functions measured alternately, round after round, so that a slow
// phase of a shared machine hits all of them alike: at least 3 rounds, at most `rounds`, and
// no more once `budget` seconds of timed runs are spent. `before[i]` (untimed) precedes every
// run of f[i].
std::vector<double> bestTimesInterleaved(const std::vector<std::function<void()>>& f,
                                         const std::vector<std::function<void()>>& before, int rounds,
                                         double budget) {
    std::vector<double> best(f.size(), 1e300);
    double spent = 0.0;
    for (int round = 0; round < rounds && (round < 3 || spent < budget); ++round)
        for (size_t i = 0; i < f.size(); ++i) {
            if (before[i]) before[i]();
            const auto t0 = Clock::now();
            f[i]();
            const double t = seconds(t0, Clock::now());
            best[i] = std::min(best[i], t);
            spent += t;
        }
    return best;
}

void measureOurs(const PatchTable& table, const std::vector<PatchCoord>& coords, unsigned threads,
                 EvalRow& row) {
    const size_t n = coords.size();
    std::vector<double> pos(3 * n), du(3 * n), dv(3 * n);
    EvalOutputs p;
    p.position = pos.data();
    EvalOutputs d1 = p;
    d1.du = du.data();
    d1.dv = dv.data();
    FastEvalOptions opt;
    opt.threads = threads;
    // Ours and the bandwidth bound, alternately. The bound: memset and memcpy (from a buffer as
    // large) of the very position output the evaluator writes (24 B per point), on as many
    // threads; "warm": the same run again right after itself, with its output still in cache.
    const size_t bytes = pos.size() * sizeof(double);
    std::vector<double> src(pos.size(), 1.0);
    char* out = reinterpret_cast<char*>(pos.data());
    auto set = [&] { forThreads(threads, bytes, [&](size_t x, size_t y) { std::memset(out + x, int(y & 0x7f), y - x); }); };
    auto copy = [&] {
        const char* from = reinterpret_cast<const char*>(src.data());
        forThreads(threads, bytes, [&](size_t x, size_t y) { std::memcpy(out + x, from + x, y - x); });
    };
    const std::vector<double> t = bestTimesInterleaved(
        {[&] { evaluatePatchesFast(table, coords.data(), n, p, opt); },
         [&] { evaluatePatchesFast(table, coords.data(), n, d1, opt); }, set, copy, set, copy},
        {coldStart, coldStart, coldStart, coldStart, set, copy}, 30, 1.0);
    row.oursPos = double(n) / t[0];
    row.oursD1 = double(n) / t[1];
    row.memsetBound = double(n) / t[2];
    row.memcpyBound = double(n) / t[3];
    row.memsetWarm = double(n) / t[4];
    row.memcpyWarm = double(n) / t[5];
    // The reference is ~50-100x slower: a prefix is enough for its rate.
    const size_t m = std::min<size_t>(n, 200000);
    row.refPos = double(m) / bestTime([&] { evaluatePatches(table, coords.data(), m, p); }, 0.2, 3, coldStart);
    row.refD1 = double(m) / bestTime([&] { evaluatePatches(table, coords.data(), m, d1); }, 0.2, 3, coldStart);
    // Agreement on this table: the same prefix through both, relative to the bounding box.
    std::vector<double> rpos(3 * m), rdu(3 * m), rdv(3 * m);
    EvalOutputs r;
    r.position = rpos.data();
    r.du = rdu.data();
    r.dv = rdv.data();
    evaluatePatches(table, coords.data(), m, r);
    evaluatePatchesFast(table, coords.data(), m, d1, opt);
    const double diag = std::max(boundingBox(table).diagonal(), 1e-300);
    for (size_t i = 0; i < 3 * m; ++i)
        row.maxDiff = std::max({row.maxDiff, std::abs(pos[i] - rpos[i]) / diag, std::abs(du[i] - rdu[i]) / diag,
                                std::abs(dv[i] - rdv[i]) / diag});
}

void measureOsdEval(const TriangleMesh& mesh, int level, const std::vector<std::pair<double, double>>& samples,
                    EvalRow& row) {
    const OsdMesh o = toOsd(mesh);
    Far::TopologyRefiner* r = osdRefiner(mesh, o);
    Far::PatchTable* pt = osdPatchTable(*r, level);
    const Far::StencilTable* st = osdPatchPointStencils(*r, *pt);
    const int coarse = int(mesh.positions.size());
    const int total = coarse + st->GetNumStencils();
    Osd::CpuVertexBuffer* vb = Osd::CpuVertexBuffer::Create(3, total);
    vb->UpdateData(o.positions.data(), 0, coarse);
    Osd::CpuEvaluator::EvalStencils(vb, Osd::BufferDescriptor(0, 3, 3), vb,
                                    Osd::BufferDescriptor(coarse * 3, 3, 3), st);
    Far::PatchMap map(*pt);
    std::vector<Osd::PatchCoord> coords;
    coords.reserve(mesh.triangles.size() * samples.size());
    for (size_t f = 0; f < mesh.triangles.size(); ++f)
        for (const auto& [u, v] : samples) {
            const Far::PatchTable::PatchHandle* h = map.FindPatch(int(f), u, v);
            if (h) coords.emplace_back(*h, float(u), float(v));
        }
    Osd::CpuPatchTable* cpt = Osd::CpuPatchTable::Create(pt);
    const int n = int(coords.size());
    std::vector<float> pos(3 * size_t(n)), du(3 * size_t(n)), dv(3 * size_t(n));
    const Osd::BufferDescriptor src(0, 3, 3), dst(0, 3, 3);
    const float* srcData = vb->BindCpuBuffer();
    row.osdPos = double(n) / bestTime([&] {
        Osd::CpuEvaluator::EvalPatches(srcData, src, pos.data(), dst, n, coords.data(), cpt->GetPatchArrayBuffer(),
                                       cpt->GetPatchIndexBuffer(), cpt->GetPatchParamBuffer());
    }, 1.0, 10, coldStart);
    row.osdD1 = double(n) / bestTime([&] {
        Osd::CpuEvaluator::EvalPatches(srcData, src, pos.data(), dst, du.data(), dst, dv.data(), dst, n, coords.data(),
                                       cpt->GetPatchArrayBuffer(), cpt->GetPatchIndexBuffer(),
                                       cpt->GetPatchParamBuffer());
    }, 1.0, 10, coldStart);
    delete cpt;
    delete vb;
    delete st;
    delete pt;
    delete r;
}

// ---- lavapipe --------------------------------------------------------------------------------------

struct GpuRow {
    bool available = false;
    std::string why;            // when not available
    std::string device, driver;
    double posRate = 0, d1Rate = 0; // points / s, evaluation only (coordinates already uploaded)
    double copyRate = 0;            // points / s of a kernel that only reads the coordinates and
                                    // writes 3 floats per point: lavapipe's ceiling for any evaluator
    double trianglesPerSec = 0;     // uniform tessellation evaluated by the compute evaluator
    uint32_t tessLevel = 0;
};

#if QUINTESS_BENCH_GPU
// The same memory traffic as the position-only evaluation (one 16-byte coordinate read, three
// floats written per point, the same workgroup size), with no evaluation: what lavapipe can do
// at best for any evaluator. 0 if anything fails.
double copyBoundRate(VulkanContext& ctx, const GpuPatchTable& gt, const std::vector<PatchCoord>& coords) {
    static const char* kSource = R"(#version 450
layout(local_size_x = 64) in;
layout(push_constant) uniform Push { uint count; } push;
layout(std430, set = 0, binding = 0) readonly buffer Coords { uvec4 coords[]; };
layout(std430, set = 0, binding = 1) writeonly buffer Out { float outputs[]; };
void main() {
    uint k = gl_GlobalInvocationID.x;
    if (k >= push.count) return;
    uvec4 c = coords[k];
    outputs[3 * k] = uintBitsToFloat(c.y);
    outputs[3 * k + 1] = uintBitsToFloat(c.z);
    outputs[3 * k + 2] = float(c.x);
}
)";
    Result<std::vector<uint32_t>> spirv = compileGlsl(ShaderStage::Compute, kSource, "bench_copy_bound.comp");
    if (!spirv) return 0.0;
    const uint32_t count = uint32_t(coords.size());
    Result<GpuBuffer> cb = uploadPatchCoords(ctx, gt, coords.data(), coords.size());
    Result<GpuBuffer> out = createBuffer(ctx, VkDeviceSize(count) * 3 * sizeof(float),
                                         VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::DeviceLocal);
    Result<StorageLayout> layout = createStorageLayout(ctx, 2, VK_SHADER_STAGE_COMPUTE_BIT, sizeof(uint32_t));
    double rate = 0.0;
    if (cb && out && layout) {
        const VkBuffer buffers[2] = {cb->buffer, out->buffer};
        Result<StorageSet> set = createStorageSet(ctx, *layout, buffers);
        Result<VkPipeline> pipeline = createComputePipeline(ctx, layout->layout, std::span<const uint32_t>(*spirv));
        if (set && pipeline) {
            bool failed = false;
            const double t = bestTime([&] {
                Status s = submitOneShot(ctx, [&](VkCommandBuffer cmd) {
                    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, *pipeline);
                    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout->layout, 0, 1,
                                            &set->set, 0, nullptr);
                    vkCmdPushConstants(cmd, layout->layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(count), &count);
                    vkCmdDispatch(cmd, (count + 63) / 64, 1, 1);
                });
                if (!s) failed = true;
            }, 0.5, 5);
            if (!failed) rate = double(count) / t;
        }
        if (pipeline) vkDestroyPipeline(ctx.device, *pipeline, nullptr);
        if (set) destroyStorageSet(ctx, *set);
    }
    if (layout) destroyStorageLayout(ctx, *layout);
    if (out) destroyBuffer(ctx, *out);
    if (cb) destroyBuffer(ctx, *cb);
    return rate;
}

GpuRow measureGpu(const PatchTable& table, const std::vector<PatchCoord>& coords, uint32_t tessLevel) {
    GpuRow g;
    VulkanContextOptions vo;
    vo.requiredFeatures.clear(); // compute only
    Result<std::unique_ptr<VulkanContext>> ctxR = createVulkanContext(vo);
    if (!ctxR) {
        g.why = "no Vulkan device: " + ctxR.error().message;
        return g;
    }
    VulkanContext& ctx = **ctxR;
    g.device = ctx.info.name;
    g.driver = ctx.info.driverName + " " + ctx.info.driverInfo;
    Result<GpuEvaluator> evR = createGpuEvaluator(ctx);
    Result<GpuPatchTable> tR = uploadPatchTable(ctx, table);
    if (!evR || !tR) {
        g.why = !evR ? evR.error().message : tR.error().message;
        return g;
    }
    GpuEvaluator& ev = *evR;
    GpuPatchTable& gt = *tR;
    // Rate of evaluating `list` (already on the GPU) into device-local outputs.
    auto rate = [&](const std::vector<PatchCoord>& list, bool d1) -> double {
        Result<GpuBuffer> cb = uploadPatchCoords(ctx, gt, list.data(), list.size());
        const VkDeviceSize bytes = VkDeviceSize(list.size()) * 3 * sizeof(float);
        Result<GpuBuffer> out[3] = {
            createBuffer(ctx, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::DeviceLocal),
            createBuffer(ctx, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::DeviceLocal),
            createBuffer(ctx, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::DeviceLocal)};
        if (!cb || !out[0] || !out[1] || !out[2]) {
            g.why = "buffer allocation failed";
            return 0.0;
        }
        GpuEvalOutputs o;
        o.position.buffer = out[0]->buffer;
        if (d1) {
            o.du.buffer = out[1]->buffer;
            o.dv.buffer = out[2]->buffer;
        }
        bool failed = false;
        const double t = bestTime([&] {
            Status s = submitOneShot(ctx, [&](VkCommandBuffer cmd) {
                if (!recordEvaluatePatches(ctx, ev, cmd, gt, cb->buffer, uint32_t(list.size()), o)) failed = true;
            });
            if (!s) failed = true;
            (void)resetGpuEvaluator(ctx, ev);
        }, 0.5, 5);
        for (auto& b : out) destroyBuffer(ctx, *b);
        destroyBuffer(ctx, *cb);
        if (failed) {
            g.why = "evaluation failed";
            return 0.0;
        }
        return double(list.size()) / t;
    };
    g.posRate = rate(coords, false);
    g.d1Rate = rate(coords, true);
    g.copyRate = copyBoundRate(ctx, gt, coords);
    // Uniform tessellation at level L: (L+1)(L+2)/2 vertices and L^2 triangles per triangle patch.
    g.tessLevel = tessLevel;
    std::vector<PatchCoord> tess;
    const uint32_t patches = std::min<uint32_t>(table.patchCount(), uint32_t(coords.size() / ((tessLevel + 1) * (tessLevel + 2) / 2) + 1));
    for (uint32_t p = 0; p < patches; ++p)
        for (uint32_t j = 0; j <= tessLevel; ++j)
            for (uint32_t i = 0; i + j <= tessLevel; ++i)
                tess.push_back({p, double(i) / tessLevel, double(j) / tessLevel});
    const double vps = rate(tess, false);
    const double trisPerPatch = double(tessLevel) * tessLevel;
    const double vertsPerPatch = double(tess.size()) / patches;
    g.trianglesPerSec = vps / vertsPerPatch * trisPerPatch;
    g.available = g.why.empty() && g.posRate > 0.0;
    destroyGpuPatchTable(ctx, gt);
    destroyGpuEvaluator(ctx, ev);
    return g;
}
#endif

// ---- output ---------------------------------------------------------------------------------------

// Per-face heap figures of a build, in the JSON and the table.
struct BytesPerFace {
    const char* key;
    int64_t BuildRow::*bytes;
};
const BytesPerFace kBuildBytes[] = {{"ours_peak_bytes_per_face", &BuildRow::oursPeak},
                                    {"osd_peak_bytes_per_face", &BuildRow::osdPeak},
                                    {"ours_table_bytes_per_face", &BuildRow::oursTable},
                                    {"osd_table_bytes_per_face", &BuildRow::osdTable}};

// The rates of an evaluation row in the JSON ("evals"), in order; divisor 1e6: Mpoints/s.
struct EvalField {
    const char* key;
    double EvalRow::*value;
    double divisor;
};
const EvalField kEvalFields[] = {
    {"ours_pos_mpts", &EvalRow::oursPos, 1e6},      {"ours_d1_mpts", &EvalRow::oursD1, 1e6},
    {"reference_pos_mpts", &EvalRow::refPos, 1e6}, {"reference_d1_mpts", &EvalRow::refD1, 1e6},
    {"osd_pos_mpts", &EvalRow::osdPos, 1e6},       {"osd_d1_mpts", &EvalRow::osdD1, 1e6},
    {"memset_mpts", &EvalRow::memsetBound, 1e6},   {"memcpy_mpts", &EvalRow::memcpyBound, 1e6},
    {"memset_warm_mpts", &EvalRow::memsetWarm, 1e6},
    {"fast_vs_reference_max_diff", &EvalRow::maxDiff, 1.0}, // pos, du, dv; relative to the bbox diagonal
    {"memcpy_warm_mpts", &EvalRow::memcpyWarm, 1e6},
};

// ---- the run, stage by stage ----------------------------------------------------------------------

using Say = std::function<void(const std::string&)>;

struct NamedMesh {
    std::string name;
    TriangleMesh mesh;
};

// Everything one run measured.
struct Results {
    double loadStart = 0.0;
    std::vector<BuildRow> builds;
    std::vector<EvalRow> evals;
    double bbBuildSec = 0.0;
    uint32_t bbPatches = 0;
    GpuRow gpu;
#if QUINTESS_BENCH_GPU
    CullRow cull;
#endif
    std::vector<PoseRow> poses;
};

// The largest flipped icosphere (quick: 20k faces, else 82k): on irregular meshes OpenSubdiv's
// stencil table is large (about 50 stencils and 500 weights per face) and slow to build.
uint32_t maxFlippedSubdivisions(const Args& args) { return args.quick ? 5 : 6; }

// Icospheres of 20 * 4^s faces up to --max-faces, the same with random edge flips up to
// maxFlippedSubdivisions, then the scan if given. 0, or the exit code.
int loadMeshes(const Args& args, std::vector<NamedMesh>& meshes) {
    std::vector<uint32_t> levels;
    for (uint32_t s = 2; s <= 8; ++s) {
        const size_t faces = size_t(20) << (2 * s);
        if (faces > args.maxFaces) break;
        if (faces < 1000 && args.maxFaces >= 1000) continue; // from ~1k up, unless told smaller
        meshes.push_back({"icosphere(" + std::to_string(s) + ")", makeIcosphere(s)});
        levels.push_back(s);
    }
    for (uint32_t s : levels)
        if (s <= maxFlippedSubdivisions(args)) {
            TriangleMesh m = makeFlippedIcosphere(s);
            meshes.push_back({m.sourceName, std::move(m)});
        }
    if (!args.meshPath.empty()) {
        Result<TriangleMesh> m = readMesh(args.meshPath);
        if (!m) {
            std::fprintf(stderr, "quintess-bench: %s\n", m.error().message.c_str());
            return 1;
        }
        meshes.push_back({args.meshPath.substr(args.meshPath.find_last_of('/') + 1), std::move(m).value()});
    }
    if (meshes.empty()) {
        std::fprintf(stderr, "quintess-bench: no mesh within --max-faces %llu\n", (unsigned long long)args.maxFaces);
        return 2;
    }
    return 0;
}

// Ours and OpenSubdiv's construction on every mesh. 0, or the exit code.
int measureBuilds(const Args& args, const std::vector<NamedMesh>& meshes, const Say& say, Results& out) {
    for (const NamedMesh& m : meshes) {
        BuildRow row;
        row.name = m.name;
        row.faces = m.mesh.triangles.size();
        Result<MeshTopology> topo = buildTopology(m.mesh);
        if (!topo) {
            std::fprintf(stderr, "quintess-bench: %s rejected: %s\n", m.name.c_str(), topo.error().message.c_str());
            return 1;
        }
        say("build " + m.name + " (" + std::to_string(row.faces) + " faces) ...");
        const bool repeat = row.faces <= 100000;
        measureOsdBuild(m.mesh, args.osdLevel, row, repeat);
        if (row.faces <= args.maxG1Faces) measureOursBuild(m.mesh, row, repeat, args.threads);
        else row.oursError = "skipped (above --max-g1-faces)";
        say(" OSD " + fmt("%.3f", row.osdSec) + " s, ours " +
            (row.oursOk ? fmt("%.3f", row.oursSec) + " s\n" : row.oursError + "\n"));
        out.builds.push_back(std::move(row));
    }
    return 0;
}

// The G1 table and coordinates the evaluators measure (the lavapipe evaluator too).
struct G1EvalInput {
    const PatchTable* table = nullptr;
    std::string name; // "G1 icosphere(n)"
    std::vector<PatchCoord> coords;
};

// On the largest icosphere that we built with at least kMinSamplesPerFace of the evalPoints per
// face (else the smallest one), evalPoints / faces samples per face, face after face (a
// tessellator's order); the same samples for OpenSubdiv. The floor keeps the input the same
// when --max-g1-faces grows: 2M points on icosphere(5), 97 per face.
G1EvalInput measureG1Evaluation(const Args& args, const std::vector<NamedMesh>& meshes, const Say& say,
                                Results& out) {
    constexpr size_t kMinSamplesPerFace = 91; // a uniform level-12 tessellation of a triangle
    size_t evalMesh = SIZE_MAX;
    for (size_t i = 0; i < meshes.size(); ++i) {
        if (meshes[i].name.rfind("icosphere", 0) != 0 || !out.builds[i].oursOk) continue;
        const size_t faces = meshes[i].mesh.triangles.size();
        if (evalMesh == SIZE_MAX || faces * kMinSamplesPerFace <= args.evalPoints) evalMesh = i;
    }
    G1EvalInput input;
    if (evalMesh == SIZE_MAX) return input;
    const TriangleMesh& mesh = meshes[evalMesh].mesh;
    const PatchTable& t = *out.builds[evalMesh].table;
    EvalRow row;
    row.name = "G1 " + meshes[evalMesh].name;
    const size_t k = std::max<size_t>(1, args.evalPoints / mesh.triangles.size());
    const auto samples = triangleSamples(k);
    for (uint32_t f = 0; f < t.patchCount(); ++f)
        for (const auto& [u, v] : samples) input.coords.push_back({f, u, v});
    row.patches = t.patchCount();
    row.points = input.coords.size();
    say("evaluate " + row.name + ": " + std::to_string(row.points) + " points ...\n");
    measureOurs(t, input.coords, args.threads, row);
    measureOsdEval(mesh, args.osdLevel, samples, row);
    out.evals.push_back(row);
    input.table = &t;
    input.name = row.name;
    return input;
}

// A --grid x --grid BB surface of jittered points and weights: its build, then our evaluation.
void measureBBGrid(const Args& args, const Say& say, Results& out) {
    const uint32_t n = args.grid;
    std::vector<glm::dvec3> pts;
    std::vector<double> w;
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> wd(0.6, 1.6), jd(-0.2, 0.2);
    for (uint32_t y = 0; y < n; ++y)
        for (uint32_t x = 0; x < n; ++x) {
            pts.push_back({x + jd(rng), y + jd(rng), std::sin(0.05 * x) * std::cos(0.03 * y) * 10.0});
            w.push_back(wd(rng));
        }
    say("build BB grid " + std::to_string(n) + "x" + std::to_string(n) + " ...\n");
    std::optional<BBSpline> spline;
    out.bbBuildSec = bestTime([&] {
        Result<BBSpline> s = buildBBSplineSurface(n, n, pts, w, EndCondition::Natural, EndCondition::Natural);
        if (s) spline = std::move(s).value();
    }, 0.0, 1);
    if (!spline) return;
    const PatchTable& t = spline->table;
    out.bbPatches = t.patchCount();
    EvalRow row;
    row.name = "BB grid " + std::to_string(n) + "x" + std::to_string(n);
    row.patches = t.patchCount();
    std::mt19937 r2(3);
    std::uniform_real_distribution<double> d(0.0, 1.0);
    const size_t k = std::max<size_t>(1, args.evalPoints / t.patchCount());
    std::vector<PatchCoord> coords;
    for (uint32_t p = 0; p < t.patchCount(); ++p)
        for (size_t i = 0; i < k; ++i) coords.push_back({p, d(r2), d(r2)});
    row.points = coords.size();
    measureOurs(t, coords, args.threads, row);
    out.evals.push_back(row);
}

GpuRow measureLavapipe([[maybe_unused]] const Args& args, [[maybe_unused]] const G1EvalInput& input,
                       [[maybe_unused]] const Say& say) {
    GpuRow gpu;
#if QUINTESS_BENCH_GPU
    if (!args.gpu) gpu.why = "skipped (--no-gpu)";
    else if (input.table) {
        say("lavapipe compute evaluator ...\n");
        gpu = measureGpu(*input.table, input.coords, 16);
    } else gpu.why = "no G1 table to evaluate";
#else
    gpu.why = "the bench was built without the GPU evaluator (host/src/vk/vk_evaluator.cpp absent at configure time)";
#endif
    return gpu;
}

#if QUINTESS_BENCH_GPU
// The control stage's culling on the G1 table the compute evaluator measured (a closed
// icosphere), uniform level 8 (quick: 4), 512^2 pixels: 10-30 s on lavapipe.
CullRow measureCullingStage(const Args& args, const G1EvalInput& input, const Say& say) {
    CullRow row;
    if (!args.gpu) row.why = "skipped (--no-gpu)";
    else if (!input.table) row.why = "no G1 table to draw";
    else {
        say("lavapipe culling ...\n");
        row = measureCulling(input.name, *input.table, args.quick ? 4.0f : 8.0f, 512);
    }
    return row;
}
#endif

// The per-pose update on every mesh.
void measurePoses(const Args& args, const std::vector<NamedMesh>& meshes, const Say& say, Results& out) {
    PoseArgs pa;
    pa.threads = args.threads;
    pa.maxGlobalFaces = args.maxPoseGlobalFaces;
    pa.osdLevel = args.osdLevel;
    pa.poses = args.poses;
    pa.gpu = args.gpu;
    for (const NamedMesh& m : meshes) {
        say("pose " + m.name + " ...");
        out.poses.push_back(measurePose(m.name, m.mesh, pa));
        const PoseRow& r = out.poses.back();
        say(" local " + fmt("%.4f", perFaceUs(r.localSec, r.faces)) + " us/face, OSD " +
            fmt("%.4f", perFaceUs(r.osdSec, r.faces)) + " us/face\n");
    }
}

// The build of the most faces we built, and the G1 evaluation row when OpenSubdiv ran on it.
const BuildRow* largestBuild(const Results& r) {
    const BuildRow* largest = nullptr;
    for (const BuildRow& b : r.builds)
        if (b.oursOk && (!largest || b.faces > largest->faces)) largest = &b;
    return largest;
}
const EvalRow* g1Eval(const Results& r) { return r.evals.empty() || r.evals[0].osdD1 == 0 ? nullptr : &r.evals[0]; }

// The contract keys first (docs/PERFORMANCE.md), then everything behind them.
Json summaryJson(const Args& args, const Results& r) {
    const BuildRow* largest = largestBuild(r);
    const EvalRow* ev = g1Eval(r);
    const GpuRow& gpu = r.gpu;
    const double oursBuildUs = largest && largest->oursOk ? perFaceUs(largest->oursSec, largest->faces) : 0.0;
    const double osdBuildUs = largest ? perFaceUs(largest->osdSec, largest->faces) : 0.0;
    Json j;
    j["build_time_ratio_vs_osd"] = osdBuildUs > 0 ? oursBuildUs / osdBuildUs : 0.0;
    j["eval_d1_speedup_vs_osd"] = ev ? ev->oursD1 / ev->osdD1 : 0.0;
    j["eval_pos_fraction_of_bandwidth"] = ev ? ev->oursPos / ev->bound() : 0.0;
    j["lavapipe_compute_vs_cpu"] = gpu.available && ev ? gpu.posRate / ev->oursPos : 0.0;
    j["osd_build_us_per_face"] = osdBuildUs;
    j["ours_build_us_per_face"] = oursBuildUs;
    j["osd_eval_d1_mpts"] = ev ? ev->osdD1 / 1e6 : 0.0;
    j["ours_eval_d1_mpts"] = ev ? ev->oursD1 / 1e6 : 0.0;
    j["ours_eval_pos_mpts"] = ev ? ev->oursPos / 1e6 : 0.0;
    j["bandwidth_bound_mpts"] = ev ? ev->bound() / 1e6 : 0.0;
    j["bandwidth_bound_warm_mpts"] = ev ? ev->warmBound() / 1e6 : 0.0; // output left in cache: not the bound
    j["lavapipe_compute_mpts"] = gpu.available ? gpu.posRate / 1e6 : 0.0;
    j["faces"] = largest ? largest->faces : 0;
    size_t osdLargest = 0;
    for (const BuildRow& b : r.builds) osdLargest = std::max(osdLargest, b.faces);
    j["osd_faces_largest"] = osdLargest;
    j["lavapipe_available"] = gpu.available;
    if (!gpu.available) j["lavapipe_unavailable_reason"] = gpu.why;
    j["lavapipe_compute_d1_mpts"] = gpu.d1Rate / 1e6;
    j["lavapipe_copy_bound_mpts"] = gpu.copyRate / 1e6;
    j["lavapipe_compute_fraction_of_copy_bound"] = gpu.copyRate > 0.0 ? gpu.posRate / gpu.copyRate : 0.0;
    j["lavapipe_tessellated_mtris"] = gpu.trianglesPerSec / 1e6;
    j["lavapipe_device"] = gpu.device;
    j["lavapipe_driver"] = gpu.driver;
    j["cpu_model"] = cpuModel();
    j["cpu_threads"] = std::thread::hardware_concurrency();
    j["eval_threads"] = args.threads;
    const SimdLevel simd = fastEvalSimdLevel();
    j["eval_simd"] = simd == SimdLevel::Avx512 ? "avx512" : simd == SimdLevel::Avx2 ? "avx2" : "baseline";
    j["eval_cold_caches"] = true; // every timed evaluation and bound run starts after evictCaches
    j["load_average_start"] = r.loadStart;
    j["load_average_end"] = loadAverage();
    j["osd_version"] = std::to_string(OPENSUBDIV_VERSION_MAJOR) + "." + std::to_string(OPENSUBDIV_VERSION_MINOR) + "." + std::to_string(OPENSUBDIV_VERSION_PATCH);
    j["osd_isolation_level"] = args.osdLevel;
    j["bb_grid_build_us_per_patch"] = r.bbPatches ? r.bbBuildSec / r.bbPatches * 1e6 : 0.0;
    Json jb = Json::array();
    for (const BuildRow& b : r.builds) {
        Json row;
        row["mesh"] = b.name;
        row["faces"] = b.faces;
        row["ours_ok"] = b.oursOk;
        if (!b.oursOk) row["ours_error"] = b.oursError;
        row["ours_us_per_face"] = b.oursOk ? perFaceUs(b.oursSec, b.faces) : 0.0;
        row["osd_us_per_face"] = perFaceUs(b.osdSec, b.faces);
        for (const BytesPerFace& f : kBuildBytes) row[f.key] = double(b.*f.bytes) / double(b.faces);
        Json ph = Json::object();
        for (const auto& [stage, sec] : b.phases) ph[stage] = ph.contains(stage) ? ph[stage].get<double>() + sec : sec;
        row["ours_phases_s"] = ph;
        row["g1_iterations"] = b.report.iterations;
        row["g1_residual"] = b.report.g1Residual;
        jb.push_back(row);
    }
    j["builds"] = jb;
    Json je = Json::array();
    for (const EvalRow& e : r.evals) {
        Json row;
        row["input"] = e.name;
        row["patches"] = e.patches;
        row["points"] = e.points;
        for (const EvalField& f : kEvalFields) row[f.key] = e.*f.value / f.divisor;
        je.push_back(row);
    }
    j["evals"] = je;
    poseJson(r.poses, j);
#if QUINTESS_BENCH_GPU
    cullJson(r.cull, j);
#endif
    return j;
}

// Construction time per face against mesh size, ours and OpenSubdiv's, on the icospheres.
void writePlot(const std::string& path, const Results& r) {
    std::vector<PlotSeries> series(2);
    series[0].label = "ours (G1)";
    series[0].rgb = {200, 40, 40};
    series[1].label = "OpenSubdiv (Loop)";
    series[1].rgb = {40, 80, 200};
    for (const BuildRow& b : r.builds) {
        if (b.name.rfind("icosphere", 0) != 0) continue;
        if (b.oursOk) series[0].points.emplace_back(double(b.faces), perFaceUs(b.oursSec, b.faces));
        series[1].points.emplace_back(double(b.faces), perFaceUs(b.osdSec, b.faces));
    }
    std::string err;
    if (!writeLogLogPlot(path, "faces", "us per face", series, &err))
        std::fprintf(stderr, "quintess-bench: plot: %s\n", err.c_str());
}

std::string bytesPerFace(int64_t bytes, size_t faces) { return fmt("%.0f", double(bytes) / double(faces)); }

void printConstruction(const Results& r) {
    std::printf("\nConstruction (best of up to 5 runs; memory: heap growth, bytes per face)\n");
    const std::vector<Column<BuildRow>> columns = {
        {"mesh", 22, [](const BuildRow& b) { return b.name; }},
        {"faces", 9, [](const BuildRow& b) { return std::to_string(b.faces); }},
        {"ours us/f", 11,
         [](const BuildRow& b) {
             return b.oursOk ? fmt("%.2f", perFaceUs(b.oursSec, b.faces))
                             : b.oursError.rfind("skipped", 0) == 0 ? "skipped" : "failed";
         }},
        {"OSD us/f", 11, [](const BuildRow& b) { return fmt("%.2f", perFaceUs(b.osdSec, b.faces)); }},
        {"ours/OSD", 8,
         [](const BuildRow& b) {
             return b.oursOk ? fmt("%.2f", perFaceUs(b.oursSec, b.faces) / perFaceUs(b.osdSec, b.faces)) : "-";
         }},
        {"ours peak", 11, [](const BuildRow& b) { return bytesPerFace(b.oursPeak, b.faces); }},
        {"OSD peak", 11, [](const BuildRow& b) { return bytesPerFace(b.osdPeak, b.faces); }},
        {"ours table", 11, [](const BuildRow& b) { return bytesPerFace(b.oursTable, b.faces); }},
        {"OSD table", 11, [](const BuildRow& b) { return bytesPerFace(b.osdTable, b.faces); }},
    };
    printTable(columns, r.builds);
    std::printf("\nG1 phases (s, from the builder's progress callback)\n");
    for (const BuildRow& b : r.builds) {
        std::printf("  %-20s", b.name.c_str());
        for (const auto& [stage, sec] : b.phases) std::printf(" %s %.3f", stage.c_str(), sec);
        std::printf("\n");
    }
}

void printEvaluation(const Args& args, const Results& r, const std::string& simd) {
    std::printf("\nEvaluation (Mpoints/s; ours = evaluatePatchesFast on %u threads, double, %s; OSD = CpuEvaluator, "
                "1 thread, float; bound = best of memset/memcpy of 24 B/point on %u threads; every timed run\n"
                "starts with the caches evicted; \"warm bound\": the same without eviction, for comparison)\n",
                args.threads, simd.c_str(), args.threads);
    auto rate = [](double EvalRow::*v) {
        return [v](const EvalRow& e) { return fmt("%.1f", e.*v / 1e6); };
    };
    auto orDash = [](double EvalRow::*v) {
        return [v](const EvalRow& e) { return e.*v ? fmt("%.1f", e.*v / 1e6) : "-"; };
    };
    const std::vector<Column<EvalRow>> columns = {
        {"input", 22, [](const EvalRow& e) { return e.name; }},
        {"points", 9, [](const EvalRow& e) { return std::to_string(e.points); }},
        {"ours pos", 9, rate(&EvalRow::oursPos)},
        {"ours d1", 9, rate(&EvalRow::oursD1)},
        {"ref pos", 9, rate(&EvalRow::refPos)},
        {"ref d1", 9, rate(&EvalRow::refD1)},
        {"OSD pos", 9, orDash(&EvalRow::osdPos)},
        {"OSD d1", 9, orDash(&EvalRow::osdD1)},
        {"bound", 9, [](const EvalRow& e) { return fmt("%.1f", e.bound() / 1e6); }},
        {"warm bnd", 9, [](const EvalRow& e) { return fmt("%.1f", e.warmBound() / 1e6); }},
        {"d1/OSD", 9, [](const EvalRow& e) { return e.osdD1 ? fmt("%.2f", e.oursD1 / e.osdD1) : "-"; }},
        {"pos/bound", 9, [](const EvalRow& e) { return fmt("%.3f", e.oursPos / e.bound()); }},
        {"fast/ref", 9, [](const EvalRow& e) { return fmt("%.1f", e.oursD1 / e.refD1); }},
    };
    printTable(columns, r.evals);
    for (const EvalRow& e : r.evals)
        std::printf("  %s bound detail: memset %.1f, memcpy %.1f (warm: %.1f, %.1f); fast vs reference: max "
                    "difference %.2g of the bbox diagonal\n", e.name.c_str(), e.memsetBound / 1e6,
                    e.memcpyBound / 1e6, e.memsetWarm / 1e6, e.memcpyWarm / 1e6, e.maxDiff);
}

void printLavapipe(const Results& r) {
    const GpuRow& gpu = r.gpu;
    const EvalRow* ev = g1Eval(r);
    std::printf("\nlavapipe: ");
    if (!gpu.available) {
        std::printf("unavailable: %s\n", gpu.why.c_str());
        return;
    }
    std::printf("%s (%s): compute %.2f Mpts/s positions, %.2f Mpts/s with d1 (%.2fx our CPU positions), "
                "%.2f M tessellated triangles/s (compute, uniform level %u)\n",
                gpu.device.c_str(), gpu.driver.c_str(), gpu.posRate / 1e6, gpu.d1Rate / 1e6,
                ev ? gpu.posRate / ev->oursPos : 0.0, gpu.trianglesPerSec / 1e6, gpu.tessLevel);
    std::printf("  lavapipe copy bound (read the coordinates, write 3 floats, no evaluation): %.2f Mpts/s; "
                "compute positions at %.2f of it; the bound is %.2fx our CPU positions\n",
                gpu.copyRate / 1e6, gpu.copyRate > 0.0 ? gpu.posRate / gpu.copyRate : 0.0,
                ev && ev->oursPos > 0.0 ? gpu.copyRate / ev->oursPos : 0.0);
}

int run(int argc, char** argv) {
    const std::optional<Args> parsed = parseArgs(argc, argv);
    if (!parsed) return 2;
    const Args& args = *parsed;
    Results results;
    results.loadStart = loadAverage();
    const Say say = [&](const std::string& s) {
        if (!args.json) {
            std::fputs(s.c_str(), stdout);
            std::fflush(stdout);
        }
    };
    say("quintess-bench: " + cpuModel() + ", " + std::to_string(std::thread::hardware_concurrency()) +
        " hardware threads, load average " + fmt("%.2f", results.loadStart) + "\n");

    std::vector<NamedMesh> meshes;
    if (const int code = loadMeshes(args, meshes)) return code;
    if (const int code = measureBuilds(args, meshes, say, results)) return code;
    const G1EvalInput g1 = measureG1Evaluation(args, meshes, say, results);
    measureBBGrid(args, say, results);
    results.gpu = measureLavapipe(args, g1, say);
#if QUINTESS_BENCH_GPU
    results.cull = measureCullingStage(args, g1, say);
#endif
    measurePoses(args, meshes, say, results);

    const Json j = summaryJson(args, results);
    if (!args.plotPath.empty()) writePlot(args.plotPath, results);
    if (!args.jsonPath.empty()) {
        std::ofstream f(args.jsonPath);
        f << j.dump(2) << "\n";
        if (!f) std::fprintf(stderr, "quintess-bench: cannot write %s\n", args.jsonPath.c_str());
    }
    if (args.json) {
        std::printf("%s\n", j.dump(2).c_str());
        return 0;
    }
    printConstruction(results);
    if (results.bbPatches)
        std::printf("\nBB grid %ux%u: build %.3f s, %.2f us per patch\n", args.grid, args.grid, results.bbBuildSec,
                    results.bbBuildSec / results.bbPatches * 1e6);
    printEvaluation(args, results, j["eval_simd"].get<std::string>());
    printLavapipe(results);
#if QUINTESS_BENCH_GPU
    printCulling(results.cull);
#endif
    PoseArgs pa;
    pa.threads = args.threads;
    printPose(results.poses, pa);
    std::printf("\nload average %.2f at start, %.2f at end (2 cores shared: compare ratios, not times)\n",
                results.loadStart, loadAverage());
    return 0;
}

} // namespace
} // namespace quintess::bench

int main(int argc, char** argv) { return quintess::bench::run(argc, argv); }
