// The per-pose stage. Every method gets the same poses: the rest mesh twisted about its
// bounding box's z axis and waved along it, a little more at each pose.
//
//   ours, local   PosePlan::update (G1Construction::Local), all threads and one thread;
//   ours, global  PosePlan::update (G1Construction::Global), PoseSolve::Reuse and Refactorise;
//   ours, lavapipe the Vulkan compute construction (vk_pose.h) of the local plan, GPU time by
//                 timestamps, beside vkCmdCopyBuffer moving the same bytes (the copy bound);
//   OpenSubdiv    Osd::CpuEvaluator::EvalStencils of the stencil table of every point its
//                 adaptive patch table (Gregory basis end caps) refers to, from the posed coarse
//                 vertices (float): the per-frame work of an animated Loop surface.
//
// Times are medians over the timed poses, after one warm-up round; the local update and
// OpenSubdiv are timed alternately, pose after pose, so that a slow phase of a shared machine
// hits them alike. Caches are not evicted: a pose runs on whatever the last one left, as in a
// render loop.
#include "bench_pose.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>

#include <time.h>

#include <opensubdiv/osd/bufferDescriptor.h>
#include <opensubdiv/osd/cpuEvaluator.h>

#include "bench_common.h"
#include "bench_meshes.h"
#include "bench_osd.h"
#include "quintess/pose_plan.h"
#if QUINTESS_BENCH_GPU
#include "quintess/vk_buffers.h"
#include "quintess/vk_check.h"
#include "quintess/vk_commands.h"
#include "quintess/vk_context.h"
#include "quintess/vk_patch_table.h"
#include "quintess/vk_pose.h"
#include "quintess/vk_resources.h"
#endif

namespace quintess::bench {

namespace Far = OpenSubdiv::Far;
namespace Osd = OpenSubdiv::Osd;
using Json = nlohmann::ordered_json;

namespace {

// The last pose's twist (radians, bottom to top of the bounding box) and wave (of the
// diagonal): consecutive poses differ by 1/count of it, a few frames of a brisk animation.
constexpr double kTwist = 0.2, kWave = 0.01;
// Poses of the global construction (the first is the warm-up): each solves the whole mesh.
constexpr size_t kGlobalPoses = 5;

std::vector<std::vector<glm::dvec3>> makePoses(const TriangleMesh& mesh, int count) {
    glm::dvec3 lo(HUGE_VAL), hi(-HUGE_VAL);
    for (const glm::dvec3& p : mesh.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
    const glm::dvec3 centre = 0.5 * (lo + hi);
    const double height = std::max(hi.z - lo.z, 1e-300), diagonal = glm::length(hi - lo);
    std::vector<std::vector<glm::dvec3>> poses(size_t(count), mesh.positions);
    for (int k = 0; k < count; ++k) {
        const double s = double(k + 1) / count;
        for (glm::dvec3& p : poses[size_t(k)]) {
            const double t = (p.z - lo.z) / height;
            const double a = kTwist * s * t, c = std::cos(a), sn = std::sin(a);
            const glm::dvec3 q = p - centre;
            p = centre + glm::dvec3(c * q.x - sn * q.y, sn * q.x + c * q.y, q.z);
            p.x += kWave * s * diagonal * std::sin(M_PI * (2.0 * t + s));
        }
    }
    return poses;
}

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// CPU time of the calling thread: what a single-threaded method costs whatever the load.
double threadSeconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

struct PoseTime {
    double wall = 0.0, cpu = 0.0; // medians; cpu: of the calling thread only
};

// Median times of each f(pose), the functions alternating pose after pose: one untimed round,
// then at least two timed rounds; after those, a function is timed on only until it has spent
// `budget` seconds (at most 50 rounds), so that a fast one gets enough poses without holding a
// slow one to as many. A function that returns false stops being timed (its medians are of
// what it had).
std::vector<PoseTime> medianPoseTimes(const std::vector<std::function<bool(size_t)>>& f, size_t poses,
                                      double budget, size_t& samples) {
    std::vector<std::vector<double>> wall(f.size()), cpu(f.size());
    std::vector<bool> failed(f.size(), false);
    std::vector<double> spent(f.size(), 0.0);
    for (int round = -1; round < 50; ++round) {
        for (size_t k = 0; k < poses; ++k)
            for (size_t i = 0; i < f.size(); ++i) {
                if (failed[i] || (round >= 2 && spent[i] >= budget)) continue;
                const double c0 = threadSeconds();
                const auto t0 = Clock::now();
                const bool ok = f[i](k);
                const double t = seconds(t0, Clock::now()), c = threadSeconds() - c0;
                if (!ok) failed[i] = true;
                else if (round >= 0) wall[i].push_back(t), cpu[i].push_back(c), spent[i] += t;
            }
        if (round >= 1 && *std::min_element(spent.begin(), spent.end()) >= budget) break;
    }
    std::vector<PoseTime> m;
    samples = 0;
    for (size_t i = 0; i < f.size(); ++i) {
        m.push_back({median(wall[i]), median(cpu[i])});
        samples = std::max(samples, wall[i].size());
    }
    return m;
}

// OpenSubdiv's per-frame path, built once: the stencils and a destination for their points.
struct OsdStencils {
    const Far::StencilTable* table = nullptr;
    std::vector<float> points;
    ~OsdStencils() { delete table; }
    bool apply(const float* coarse) {
        if (table->GetNumStencils() == 0) return true;
        return Osd::CpuEvaluator::EvalStencils(coarse, Osd::BufferDescriptor(0, 3, 3), points.data(),
                                               Osd::BufferDescriptor(0, 3, 3), table->GetSizes().data(),
                                               table->GetOffsets().data(), table->GetControlIndices().data(),
                                               table->GetWeights().data(), 0, table->GetNumStencils());
    }
};

void buildOsdStencils(const TriangleMesh& mesh, int level, OsdStencils& osd, PoseRow& row) {
    const auto t0 = Clock::now();
    const OsdMesh o = toOsd(mesh);
    Far::TopologyRefiner* refiner = osdRefiner(mesh, o);
    Far::PatchTable* patches = osdPatchTable(*refiner, level);
    osd.table = osdPatchPointStencils(*refiner, *patches);
    row.osdBuildSec = seconds(t0, Clock::now());
    delete patches;
    delete refiner;
    row.osdStencils = size_t(osd.table->GetNumStencils());
    row.osdWeights = osd.table->GetWeights().size();
    osd.points.assign(3 * row.osdStencils, 0.0f);
}

#if QUINTESS_BENCH_GPU
// Repetitions per submission: the timestamps then span several poses (or copies) back to back.
constexpr uint32_t kGpuRepeats = 4;

// One context for every mesh of the run (compute only); null with `why` when there is none.
VulkanContext* poseContext(std::string& why) {
    static std::unique_ptr<VulkanContext> ctx;
    static std::string error;
    static bool tried = false;
    if (!tried) {
        tried = true;
        VulkanContextOptions vo;
        vo.requiredFeatures.clear();
        Result<std::unique_ptr<VulkanContext>> c = createVulkanContext(vo);
        if (c) ctx = std::move(*c);
        else error = "no Vulkan device: " + c.error().message;
    }
    why = error;
    return ctx.get();
}

// GPU seconds between two timestamps around what `record` records, per repetition.
struct GpuTimer {
    VulkanContext& ctx;
    VkQueryPool pool = VK_NULL_HANDLE;
    double period = 0.0;
    explicit GpuTimer(VulkanContext& c) : ctx(c) {
        uint32_t n = 0;
        vkGetPhysicalDeviceQueueFamilyProperties(ctx.physicalDevice, &n, nullptr);
        std::vector<VkQueueFamilyProperties> families(n);
        vkGetPhysicalDeviceQueueFamilyProperties(ctx.physicalDevice, &n, families.data());
        if (ctx.queueFamily >= n || families[ctx.queueFamily].timestampValidBits == 0) return;
        VkQueryPoolCreateInfo info = vkStruct<VkQueryPoolCreateInfo>(VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO);
        info.queryType = VK_QUERY_TYPE_TIMESTAMP;
        info.queryCount = 2;
        if (vkCreateQueryPool(ctx.device, &info, nullptr, &pool) != VK_SUCCESS) pool = VK_NULL_HANDLE;
        period = ctx.info.limits.timestampPeriod;
    }
    ~GpuTimer() {
        if (pool) vkDestroyQueryPool(ctx.device, pool, nullptr);
    }
    // 0 when anything failed.
    double time(const std::function<bool(VkCommandBuffer)>& record) {
        if (!pool) return 0.0;
        bool ok = true;
        const Status s = submitOneShot(ctx, [&](VkCommandBuffer cmd) {
            vkCmdResetQueryPool(cmd, pool, 0, 2);
            vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, pool, 0);
            for (uint32_t r = 0; r < kGpuRepeats && ok; ++r) ok = record(cmd);
            vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, pool, 1);
        });
        uint64_t ticks[2] = {};
        if (!s || !ok ||
            vkGetQueryPoolResults(ctx.device, pool, 0, 2, sizeof ticks, ticks, sizeof(uint64_t),
                                  VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT) != VK_SUCCESS)
            return 0.0;
        return double(ticks[1] - ticks[0]) * period * 1e-9 / kGpuRepeats;
    }
};

// The bytes one pose of the compute construction reads and writes: the positions and the
// plan's arrays read, its scratch written and read back, the control points written.
double poseBytes(const GpuPosePlan& g, const GpuBuffer& positions, const GpuPatchTable& table) {
    return double(positions.size + g.plan.size + g.tilts.size + g.ends.size +
                  2 * (g.sectors.size + g.vertexFit.size + g.tangents.size) + table.controlPoints.size);
}

// The compute construction of every pose on lavapipe, and a copy of the same bytes, alternately
// (medians of GPU time, the same budget as the CPU methods).
void measureLavapipe(const PosePlan& plan, const std::vector<std::vector<float>>& posesF, const PoseArgs& args,
                     PoseRow& row) {
    VulkanContext* ctx = poseContext(row.lavapipeWhy);
    if (!ctx) return;
    Result<GpuPosePlan> g = createGpuPosePlan(*ctx, plan);
    Result<GpuPatchTable> table = g ? uploadPatchTable(*ctx, plan.restTable()) : Result<GpuPatchTable>(g.error());
    const VkDeviceSize positionBytes = VkDeviceSize(posesF[0].size() * sizeof(float));
    Result<GpuBuffer> positions = table ? createStorageBuffer(*ctx, posesF[0].data(), positionBytes, "posed vertices")
                                        : Result<GpuBuffer>(table.error());
    GpuTimer timer(*ctx);
    if (positions && !timer.pool) row.lavapipeWhy = "the queue has no timestamps";
    if (positions && timer.pool) {
        row.lavapipeBytes = poseBytes(*g, *positions, *table);
        // The copy moves the same bytes: half read, half written.
        const VkDeviceSize half = std::max<VkDeviceSize>(16, VkDeviceSize(row.lavapipeBytes / 2) / 16 * 16);
        Result<GpuBuffer> src = createBuffer(*ctx, half, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::DeviceLocal);
        Result<GpuBuffer> dst = createBuffer(*ctx, half, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::DeviceLocal);
        GpuPoseInputs inputs;
        inputs.positions = {positions->buffer, 0, 3, 3};
        auto construct = [&](VkCommandBuffer cmd) { return bool(recordPosePatches(*ctx, *g, cmd, inputs, *table)); };
        auto copy = [&](VkCommandBuffer cmd) {
            VkMemoryBarrier b = vkStruct<VkMemoryBarrier>(VK_STRUCTURE_TYPE_MEMORY_BARRIER);
            b.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT | VK_ACCESS_TRANSFER_READ_BIT;
            b.dstAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT | VK_ACCESS_TRANSFER_READ_BIT;
            vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 1, &b, 0,
                                 nullptr, 0, nullptr);
            const VkBufferCopy region{0, 0, half};
            vkCmdCopyBuffer(cmd, src->buffer, dst->buffer, 1, &region);
            return true;
        };
        std::vector<double> poseSec, copySec;
        double spent = 0.0;
        for (int round = 0; round < 50 && (round < 2 || spent < args.budget) && src && dst; ++round)
            for (size_t k = 0; k < posesF.size(); ++k) {
                if (!uploadBuffer(*ctx, *positions, posesF[k].data(), positionBytes)) break;
                const double p = timer.time(construct), c = timer.time(copy);
                if (p <= 0.0 || c <= 0.0) {
                    row.lavapipeWhy = "a timed submission failed";
                    round = 50;
                    break;
                }
                poseSec.push_back(p);
                copySec.push_back(c);
                spent += kGpuRepeats * (p + c);
            }
        if (row.lavapipeWhy.empty() && !poseSec.empty()) {
            row.lavapipeSec = median(poseSec);
            row.lavapipeCopySec = median(copySec);
        } else if (row.lavapipeWhy.empty()) row.lavapipeWhy = "buffer allocation failed";
        if (src) destroyBuffer(*ctx, *src);
        if (dst) destroyBuffer(*ctx, *dst);
    }
    if (!g || !table || !positions)
        row.lavapipeWhy = (!g ? g.error() : !table ? table.error() : positions.error()).message;
    if (positions) destroyBuffer(*ctx, *positions);
    if (table) destroyGpuPatchTable(*ctx, *table);
    if (g) destroyGpuPosePlan(*ctx, *g);
}
#endif

// The local construction (all threads, one thread) and OpenSubdiv, alternately.
void measureLocalAndOsd(const TriangleMesh& mesh, const std::vector<std::vector<glm::dvec3>>& poses,
                        const PoseArgs& args, PoseRow& row) {
    G1Options options;
    options.construction = G1Construction::Local;
    PoseOptions all, one;
    all.threads = args.threads;
    one.threads = 1;
    const auto t0 = Clock::now();
    Result<PosePlan> plan = PosePlan::create(mesh, options, all);
    row.localPlanSec = seconds(t0, Clock::now());
    Result<PosePlan> plan1 = plan ? PosePlan::create(mesh, options, one) : plan.error();
    if (!plan || !plan1) {
        row.localError = (plan ? plan1 : plan).error().message;
        return;
    }
    PatchTable table = plan->restTable(), table1 = plan1->restTable();
    OsdStencils osd;
    buildOsdStencils(mesh, args.osdLevel, osd, row);
    std::vector<std::vector<float>> posesF(poses.size());
    for (size_t k = 0; k < poses.size(); ++k)
        for (const glm::dvec3& p : poses[k]) posesF[k].insert(posesF[k].end(), {float(p.x), float(p.y), float(p.z)});
    auto ours = [&](PosePlan& p, PatchTable& t) {
        return [&](size_t k) {
            PoseReport report;
            const Status s = p.update(poses[k], t, &report);
            if (!s) row.localError = s.error().message;
            row.foldedCorners = std::max(row.foldedCorners, report.foldedCorners);
            return bool(s);
        };
    };
    const std::vector<PoseTime> t = medianPoseTimes(
        {ours(*plan, table), ours(*plan1, table1), [&](size_t k) { return osd.apply(posesF[k].data()); }},
        poses.size(), args.budget, row.samples);
    if (row.localError.empty()) {
        row.localSec = t[0].wall;
        row.local1Sec = t[1].wall;
        row.local1CpuSec = t[1].cpu;
    }
    row.osdSec = t[2].wall;
    row.osdCpuSec = t[2].cpu;
#if QUINTESS_BENCH_GPU
    if (args.gpu && row.localError.empty()) measureLavapipe(*plan, posesF, args, row);
    else row.lavapipeWhy = args.gpu ? "the local plan failed" : "--no-gpu";
#else
    row.lavapipeWhy = "the bench was built without Vulkan (QUINTESS_BENCH_GPU off)";
#endif
}

// The global construction, both per-pose solves: a warm-up pose, then the others in order
// (Reuse depends on the previous pose), one run each.
void measureGlobal(const TriangleMesh& mesh, const std::vector<std::vector<glm::dvec3>>& poses, PoseRow& row) {
    for (const PoseSolve solve : {PoseSolve::Reuse, PoseSolve::Refactorise}) {
        G1Options options;
        options.construction = G1Construction::Global;
        PoseOptions po;
        po.solve = solve;
        const auto t0 = Clock::now();
        Result<PosePlan> plan = PosePlan::create(mesh, options, po);
        if (solve == PoseSolve::Reuse) row.globalPlanSec = seconds(t0, Clock::now());
        if (!plan) {
            row.globalError = plan.error().message;
            return;
        }
        PatchTable table = plan->restTable();
        std::vector<double> times;
        uint32_t refactorised = 0, iterations = 0;
        for (size_t k = 0; k < poses.size(); ++k) {
            PoseReport report;
            const auto t1 = Clock::now();
            const Status s = plan->update(poses[k], table, &report);
            const double sec = seconds(t1, Clock::now());
            if (!s) {
                row.globalError = s.error().message;
                return;
            }
            if (k == 0) continue;
            times.push_back(sec);
            refactorised += report.refactorised;
            iterations += report.iterations;
        }
        const double n = double(times.size());
        row.globalSamples = uint32_t(times.size());
        if (solve == PoseSolve::Reuse) {
            row.globalReuseSec = median(times);
            row.globalReuseRefactorised = refactorised;
            row.globalReuseIterations = iterations / n;
        } else {
            row.globalRefactoriseSec = median(times);
            row.globalRefactoriseIterations = iterations / n;
        }
    }
}

} // namespace

PoseRow measurePose(const std::string& name, const TriangleMesh& mesh, const PoseArgs& args) {
    PoseRow row;
    row.mesh = name;
    row.faces = mesh.triangles.size();
    row.vertices = mesh.positions.size();
    row.irregularVertices = irregularVertexCount(mesh);
    const std::vector<std::vector<glm::dvec3>> poses = makePoses(mesh, args.poses);
    measureLocalAndOsd(mesh, poses, args, row);
    if (row.faces <= args.maxGlobalFaces) {
        const size_t n = std::min<size_t>(kGlobalPoses, poses.size());
        measureGlobal(mesh, std::vector(poses.begin(), poses.begin() + ptrdiff_t(n)), row);
    } else row.globalError = "skipped (above --max-pose-global-faces)";
    return row;
}

namespace {

// The row of the ratio: the largest irregular mesh on which `measured` holds (the largest mesh
// if none is irregular).
const PoseRow* largestRow(const std::vector<PoseRow>& rows, const std::function<bool(const PoseRow&)>& measured) {
    const PoseRow* best = nullptr;
    for (const PoseRow& r : rows) {
        if (!measured(r)) continue;
        if (!best || (r.irregular() && !best->irregular()) ||
            (r.irregular() == best->irregular() && r.faces > best->faces))
            best = &r;
    }
    return best;
}

double globalSec(const PoseRow& r) {
    if (r.globalReuseSec > 0.0 && r.globalRefactoriseSec > 0.0) return std::min(r.globalReuseSec, r.globalRefactoriseSec);
    return std::max(r.globalReuseSec, r.globalRefactoriseSec);
}

double usPerFace(double sec, const PoseRow& r) { return perFaceUs(sec, r.faces); }

} // namespace

void poseJson(const std::vector<PoseRow>& rows, Json& j) {
    const PoseRow* local = largestRow(rows, [](const PoseRow& r) { return r.localSec > 0.0 && r.osdSec > 0.0; });
    const PoseRow* global = largestRow(rows, [](const PoseRow& r) { return globalSec(r) > 0.0; });
    const PoseRow* gpu = largestRow(rows, [](const PoseRow& r) { return r.lavapipeSec > 0.0; });
    j["deform_local_us_per_face"] = local ? usPerFace(local->localSec, *local) : 0.0;
    j["deform_global_us_per_face"] = global ? usPerFace(globalSec(*global), *global) : 0.0;
    j["deform_lavapipe_us_per_face"] = gpu ? usPerFace(gpu->lavapipeSec, *gpu) : 0.0;
    j["osd_deform_us_per_face"] = local ? usPerFace(local->osdSec, *local) : 0.0;
    j["deform_local_vs_osd"] = local ? local->localSec / local->osdSec : 0.0;
    j["lavapipe_construct_fraction_of_copy_bound"] = gpu ? gpu->lavapipeCopySec / gpu->lavapipeSec : 0.0;
    j["deform_mesh"] = local ? local->mesh : "";
    j["deform_faces"] = local ? local->faces : 0;
    j["deform_local_1thread_us_per_face"] = local ? usPerFace(local->local1Sec, *local) : 0.0;
    j["deform_local_1thread_vs_osd"] = local ? local->local1Sec / local->osdSec : 0.0;
    j["deform_local_1thread_vs_osd_cpu"] = local && local->osdCpuSec > 0.0 ? local->local1CpuSec / local->osdCpuSec : 0.0;
    j["osd_deform_stencils"] = local ? local->osdStencils : 0;
    j["osd_deform_weights"] = local ? local->osdWeights : 0;
    j["deform_global_mesh"] = global ? global->mesh : "";
    j["deform_global_faces"] = global ? global->faces : 0;
    j["deform_global_solve"] = !global ? "" : globalSec(*global) == global->globalReuseSec ? "reuse" : "refactorise";
    j["lavapipe_pose_available"] = gpu != nullptr;
    if (!gpu && !rows.empty()) j["lavapipe_pose_unavailable_reason"] = rows.back().lavapipeWhy;
    Json jr = Json::array();
    for (const PoseRow& r : rows) {
        Json row;
        row["mesh"] = r.mesh;
        row["faces"] = r.faces;
        row["vertices"] = r.vertices;
        row["irregular_vertices"] = r.irregularVertices;
        row["timed_poses"] = r.samples;
        row["local_ok"] = r.localError.empty();
        if (!r.localError.empty()) row["local_error"] = r.localError;
        row["local_us_per_face"] = usPerFace(r.localSec, r);
        row["local_1thread_us_per_face"] = usPerFace(r.local1Sec, r);
        row["local_1thread_cpu_us_per_face"] = usPerFace(r.local1CpuSec, r);
        row["local_plan_us_per_face"] = usPerFace(r.localPlanSec, r);
        row["local_folded_corners"] = r.foldedCorners;
        row["global_ok"] = r.globalError.empty();
        if (!r.globalError.empty()) row["global_error"] = r.globalError;
        row["global_reuse_us_per_face"] = usPerFace(r.globalReuseSec, r);
        row["global_refactorise_us_per_face"] = usPerFace(r.globalRefactoriseSec, r);
        row["global_plan_us_per_face"] = usPerFace(r.globalPlanSec, r);
        row["global_timed_poses"] = r.globalSamples;
        row["global_reuse_refactorised"] = r.globalReuseRefactorised;
        row["global_reuse_iterations"] = r.globalReuseIterations;
        row["global_refactorise_iterations"] = r.globalRefactoriseIterations;
        row["osd_us_per_face"] = usPerFace(r.osdSec, r);
        row["osd_cpu_us_per_face"] = usPerFace(r.osdCpuSec, r);
        row["osd_us_per_pose"] = r.osdSec * 1e6;
        row["osd_stencils"] = r.osdStencils;
        row["osd_weights"] = r.osdWeights;
        row["osd_build_us_per_face"] = usPerFace(r.osdBuildSec, r);
        row["local_vs_osd"] = r.osdSec > 0.0 ? r.localSec / r.osdSec : 0.0;
        row["local_1thread_vs_osd_cpu"] = r.osdCpuSec > 0.0 ? r.local1CpuSec / r.osdCpuSec : 0.0;
        row["lavapipe_us_per_face"] = usPerFace(r.lavapipeSec, r);
        row["lavapipe_bytes_per_face"] = r.faces ? r.lavapipeBytes / double(r.faces) : 0.0;
        row["lavapipe_copy_us_per_face"] = usPerFace(r.lavapipeCopySec, r);
        row["lavapipe_fraction_of_copy_bound"] = r.lavapipeSec > 0.0 ? r.lavapipeCopySec / r.lavapipeSec : 0.0;
        jr.push_back(row);
    }
    j["poses"] = jr;
}

void printPose(const std::vector<PoseRow>& rows, const PoseArgs& args) {
    std::printf("\nPer-pose update (us per face, median of the timed poses; ours local on %u threads and on 1, "
                "double; global on the whole mesh; OSD = CpuEvaluator::EvalStencils, 1 thread, float;\n"
                "\"cpu\": the thread's CPU time, which the load of a shared machine inflates less; cpu/OSD: one "
                "thread each)\n",
                args.threads);
    auto us = [](double PoseRow::*v) {
        return [v](const PoseRow& r) { return r.*v > 0.0 ? fmt("%.4f", usPerFace(r.*v, r)) : std::string("-"); };
    };
    auto ratio = [](double PoseRow::*v) {
        return [v](const PoseRow& r) { return r.*v > 0.0 && r.osdSec > 0.0 ? fmt("%.2f", r.*v / r.osdSec) : std::string("-"); };
    };
    const std::vector<Column<PoseRow>> columns = {
        {"mesh", 24, [](const PoseRow& r) { return r.mesh; }},
        {"faces", 9, [](const PoseRow& r) { return std::to_string(r.faces); }},
        {"irreg %", 7, [](const PoseRow& r) { return fmt("%.0f", 100.0 * r.irregularVertices / double(r.vertices)); }},
        {"stencils", 9, [](const PoseRow& r) { return std::to_string(r.osdStencils); }},
        {"weights", 10, [](const PoseRow& r) { return std::to_string(r.osdWeights); }},
        {"local", 8, us(&PoseRow::localSec)},
        {"local 1t", 8, us(&PoseRow::local1Sec)},
        {"1t cpu", 8, us(&PoseRow::local1CpuSec)},
        {"glob reuse", 10, us(&PoseRow::globalReuseSec)},
        {"glob refac", 10, us(&PoseRow::globalRefactoriseSec)},
        {"OSD", 8, us(&PoseRow::osdSec)},
        {"OSD cpu", 8, us(&PoseRow::osdCpuSec)},
        {"local/OSD", 9, ratio(&PoseRow::localSec)},
        {"1t/OSD", 7, ratio(&PoseRow::local1Sec)},
        {"cpu/OSD", 7, [](const PoseRow& r) { return r.osdCpuSec > 0.0 ? fmt("%.2f", r.local1CpuSec / r.osdCpuSec) : std::string("-"); }},
        {"lavapipe", 8, us(&PoseRow::lavapipeSec)},
        {"lvp/copy", 8, [](const PoseRow& r) { return r.lavapipeSec > 0.0 ? fmt("%.2f", r.lavapipeCopySec / r.lavapipeSec) : std::string("-"); }},
    };
    printTable(columns, rows);
    for (const PoseRow& r : rows) {
        std::printf("  %s: %zu timed poses, OSD %.1f us per pose; plan: local %.2f us/face, OSD build %.2f us/face",
                    r.mesh.c_str(), r.samples, r.osdSec * 1e6, usPerFace(r.localPlanSec, r), usPerFace(r.osdBuildSec, r));
        if (r.foldedCorners) std::printf("; %u folded corners", r.foldedCorners);
        if (!r.localError.empty()) std::printf("; local: %s", r.localError.c_str());
        if (!r.globalError.empty()) std::printf("; global: %s", r.globalError.c_str());
        else
            std::printf("; global: plan %.1f us/face, reuse %.1f iterations (%u of %u refactorised), refactorise %.1f",
                        usPerFace(r.globalPlanSec, r), r.globalReuseIterations, r.globalReuseRefactorised, r.globalSamples,
                        r.globalRefactoriseIterations);
        std::printf("\n");
    }
    if (!rows.empty() && rows.back().lavapipeSec == 0.0) std::printf("  lavapipe: %s\n", rows.back().lavapipeWhy.c_str());
}

} // namespace quintess::bench
