// The Vulkan compute construction (vk_pose.h): a local PosePlan's arrays on the GPU, and the
// five passes of shaders/quintess_pose.glsl recorded into a caller's command buffer.
// PosePlan's planned data is read through pose_internal.h, header only: this folder does not
// link the pose folder.
#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "g1/g1_local.h"
#include "pose/pose_internal.h"
#include "quintess/vk_commands.h"
#include "quintess/vk_pose.h"
#include "vk_internal.h"

namespace quintess {

// The shader's numbers are the plan's.
static_assert(uint32_t(g1::PoseNormals::Angle) == QUINTESS_POSE_NORMALS_ANGLE &&
              uint32_t(g1::PoseNormals::Area) == QUINTESS_POSE_NORMALS_AREA &&
              uint32_t(g1::PoseNormals::Sphere) == QUINTESS_POSE_NORMALS_SPHERE &&
              uint32_t(g1::PoseNormals::Given) == QUINTESS_POSE_NORMALS_GIVEN);
static_assert(g1::kEndG1 == QUINTESS_POSE_END_G1 && g1::kEndFrozen == QUINTESS_POSE_END_FROZEN);

namespace {

// The index arrays of `plan` one after the other; `params` receives where each starts.
std::vector<uint32_t> packPlan(const g1::LocalPlan& plan, gpu::GpuPoseParams& params) {
    std::vector<uint32_t> words;
    auto section = [&words](uint32_t& start, const auto& array) {
        start = uint32_t(words.size());
        words.insert(words.end(), array.begin(), array.end());
    };
    section(params.triangles, plan.triangles);
    section(params.edgeOf, plan.edgeOf);
    section(params.canonical, plan.canonical);
    section(params.cornerSector, plan.cornerSector);
    section(params.sectorStart, plan.sectorStart);
    section(params.sectorCorner, plan.sectorCorner);
    section(params.vertexStart, plan.vertexStart);
    section(params.vertexCorner, plan.vertexCorner);
    section(params.vertexExcluded, plan.vertexExcluded);
    return words;
}

std::vector<gpu::GpuPoseEnd> packEnds(const g1::LocalPlan& plan) {
    std::vector<gpu::GpuPoseEnd> ends(plan.ends.size());
    for (size_t i = 0; i < ends.size(); ++i) {
        const g1::EdgeEnd& e = plan.ends[i];
        ends[i] = {e.vertex, e.other, e.sector, e.otherSector, e.flags,
                   float(plan.frozen[i].x), float(plan.frozen[i].y), 0u};
    }
    return ends;
}

Status checkPlan(const VulkanContext& ctx, const PosePlan& plan) {
    const PosePlan::Impl& m = plan.impl();
    if (m.construction != G1Construction::Local)
        return Error{"createGpuPosePlan: the plan is of the global construction; the Vulkan compute construction "
                     "is the local one (G1Construction::Local)"};
    if (m.loopNormals)
        return Error{"createGpuPosePlan: the plan uses Loop normals, which only the CPU computes per pose "
                     "(PosePlan::update); plan with another normal mode for the GPU"};
    const VkPhysicalDeviceLimits& limits = ctx.info.limits;
    if (limits.maxPerStageDescriptorStorageBuffers < QUINTESS_POSE_BINDING_COUNT)
        return Error{"createGpuPosePlan: the construction binds " + std::to_string(QUINTESS_POSE_BINDING_COUNT) +
                     " storage buffers, more than maxPerStageDescriptorStorageBuffers (" +
                     std::to_string(limits.maxPerStageDescriptorStorageBuffers) + ") of device '" + ctx.info.name + "'"};
    // the plan buffer's words (packPlan) and the control points, as 32-bit indices
    const uint64_t words = 2 * uint64_t(m.local.vertexCount) + m.local.edgeCount + 15 * uint64_t(m.local.faceCount) +
                           m.local.sectorCount + 2;
    const uint64_t points = uint64_t(m.local.vertexCount) + 4 * uint64_t(m.local.edgeCount) + 9 * uint64_t(m.local.faceCount);
    if (words > UINT32_MAX || points > UINT32_MAX || points == 0)
        return Error{"createGpuPosePlan: a plan of " + std::to_string(m.local.faceCount) +
                     " triangles does not fit the construction's 32-bit indices"};
    return {};
}

// A device-local buffer of `bytes` (one storage-buffer binding) that the passes write.
Result<GpuBuffer> createScratch(VulkanContext& ctx, VkDeviceSize bytes, const std::string& what) {
    bytes = std::max<VkDeviceSize>(bytes, 16);
    QUINTESS_TRY(vk::checkStorageBufferRange(ctx, bytes, what));
    return createBuffer(ctx, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::DeviceLocal, what);
}

Status uploadArrays(VulkanContext& ctx, const g1::LocalPlan& local, GpuPosePlan& g) {
    const std::vector<uint32_t> words = packPlan(local, g.params);
    Result<GpuBuffer> plan = createStorageBuffer(ctx, words.data(), words.size() * sizeof(uint32_t),
                                                 "pose plan: index arrays (" + std::to_string(words.size()) + " uints)");
    if (!plan) return plan.error();
    g.plan = std::move(*plan);
    std::vector<glm::vec4> tilts(local.sectorTilt.begin(), local.sectorTilt.end());
    Result<GpuBuffer> tiltBuffer = createStorageBuffer(ctx, tilts.data(), tilts.size() * sizeof(glm::vec4),
                                                       "pose plan: sector tilts (" + std::to_string(tilts.size()) + ")");
    if (!tiltBuffer) return tiltBuffer.error();
    g.tilts = std::move(*tiltBuffer);
    const std::vector<gpu::GpuPoseEnd> ends = packEnds(local);
    Result<GpuBuffer> endBuffer = createStorageBuffer(ctx, ends.data(), ends.size() * sizeof(gpu::GpuPoseEnd),
                                                      "pose plan: edge ends (" + std::to_string(ends.size()) + ")");
    if (!endBuffer) return endBuffer.error();
    g.ends = std::move(*endBuffer);
    Result<GpuBuffer> sectors = createScratch(ctx, VkDeviceSize(local.sectorCount) * sizeof(gpu::GpuPoseSector),
                                              "pose scratch: sectors (" + std::to_string(local.sectorCount) + ")");
    if (!sectors) return sectors.error();
    g.sectors = std::move(*sectors);
    Result<GpuBuffer> fit = createScratch(ctx, local.fitted ? VkDeviceSize(local.vertexCount) * sizeof(glm::vec2) : 0,
                                          "pose scratch: vertex fit (" + std::to_string(local.vertexCount) + ")");
    if (!fit) return fit.error();
    g.vertexFit = std::move(*fit);
    Result<GpuBuffer> tangents = createScratch(ctx, VkDeviceSize(local.ends.size()) * sizeof(glm::vec4),
                                               "pose scratch: tangents (" + std::to_string(local.ends.size()) + ")");
    if (!tangents) return tangents.error();
    g.tangents = std::move(*tangents);
    return {};
}

Status createPipelines(VulkanContext& ctx, const g1::LocalPlan& local, GpuPosePlan& g) {
    Result<StorageLayout> layout = createStorageLayout(ctx, QUINTESS_POSE_BINDING_COUNT, VK_SHADER_STAGE_COMPUTE_BIT,
                                                       sizeof(gpu::GpuPoseParams));
    if (!layout) return layout.error();
    g.layout = std::move(*layout);
    static constexpr const char* kStages[QUINTESS_POSE_PASS_COUNT] = {
        "quintess_pose_sectors.comp", "quintess_pose_vertices.comp", "quintess_pose_ends.comp",
        "quintess_pose_curves.comp", "quintess_pose_rows.comp"};
    const uint32_t values[2] = {uint32_t(local.normals), local.fitted ? 1u : 0u};
    const VkSpecializationMapEntry entries[2] = {{QUINTESS_SPEC_POSE_NORMALS, 0, sizeof(uint32_t)},
                                                 {QUINTESS_SPEC_POSE_FITTED, 4, sizeof(uint32_t)}};
    const VkSpecializationInfo spec{2, entries, sizeof(values), values};
    for (uint32_t pass = 0; pass < QUINTESS_POSE_PASS_COUNT; ++pass) {
        Result<VkPipeline> pipeline = createComputePipeline(ctx, g.layout.layout, kStages[pass], &spec);
        if (!pipeline) return pipeline.error();
        g.pipelines[pass] = *pipeline;
    }
    return {};
}

// Timestamp queries for posePatchesGpu, where the queue has them.
Status createTimestamps(VulkanContext& ctx, GpuPosePlan& g) {
    Result<VkQueryPool> pool = createTimestampQueryPool(ctx, 2);
    if (!pool) return pool.error();
    g.timestamps = *pool;
    if (g.timestamps) g.timestampPeriod = ctx.info.limits.timestampPeriod;
    return {};
}

Status checkDescriptor(const char* what, const GpuBufferDescriptor& d) {
    if (!d.buffer) return Error{std::string("recordPosePatches: no ") + what + " buffer"};
    if (d.length != 3 || d.stride < 3)
        return Error{std::string("recordPosePatches: ") + what + " length must be 3 and stride at least 3 (floats), got length " +
                     std::to_string(d.length) + ", stride " + std::to_string(d.stride)};
    return {};
}

// The descriptor set of these buffers: made on first use, then reused.
Result<VkDescriptorSet> bindingFor(VulkanContext& ctx, GpuPosePlan& g, VkBuffer positions, VkBuffer normals,
                                   VkBuffer controlPoints) {
    for (const GpuPoseBinding& b : g.bindings)
        if (b.positions == positions && b.cornerNormals == normals && b.controlPoints == controlPoints) return b.set.set;
    if (g.bindings.size() >= g.maxBindings)
        return Error{"recordPosePatches: the plan's " + std::to_string(g.maxBindings) +
                     " descriptor sets (maxBindings) are in use by other buffers; call resetGpuPosePlan once the "
                     "command buffers that used them have completed"};
    VkBuffer buffers[QUINTESS_POSE_BINDING_COUNT] = {};
    buffers[QUINTESS_POSE_BINDING_PLAN] = g.plan.buffer;
    buffers[QUINTESS_POSE_BINDING_TILTS] = g.tilts.buffer;
    buffers[QUINTESS_POSE_BINDING_ENDS] = g.ends.buffer;
    buffers[QUINTESS_POSE_BINDING_POSITIONS] = positions;
    buffers[QUINTESS_POSE_BINDING_NORMALS] = normals;
    buffers[QUINTESS_POSE_BINDING_SECTORS] = g.sectors.buffer;
    buffers[QUINTESS_POSE_BINDING_VERTEX_FIT] = g.vertexFit.buffer;
    buffers[QUINTESS_POSE_BINDING_TANGENTS] = g.tangents.buffer;
    buffers[QUINTESS_POSE_BINDING_CONTROL_POINTS] = controlPoints;
    Result<StorageSet> set = createStorageSet(ctx, g.layout, buffers);
    if (!set) return set.error();
    g.bindings.push_back({positions, normals, controlPoints, std::move(*set)});
    return g.bindings.back().set.set;
}

} // namespace

Result<GpuPosePlan> createGpuPosePlan(VulkanContext& ctx, const PosePlan& plan, uint32_t maxBindings) {
    QUINTESS_TRY(checkPlan(ctx, plan));
    const PosePlan::Impl& m = plan.impl();
    const g1::LocalPlan& local = m.local;
    GpuPosePlan g;
    g.context = &ctx;
    g.vertexCount = local.vertexCount;
    g.triangleCount = local.faceCount;
    g.edgeCount = local.edgeCount;
    g.sectorCount = local.sectorCount;
    g.controlPointCount = local.pointCount();
    g.needsNormals = m.needsNormals;
    g.maxBindings = std::max(1u, maxBindings);
    g.params.vertexCount = local.vertexCount;
    g.params.edgeCount = local.edgeCount;
    g.cornerSector = local.cornerSector;
    g.triangles = m.triangles;
    Status s = uploadArrays(ctx, local, g);
    if (s) s = createPipelines(ctx, local, g);
    if (s) s = createTimestamps(ctx, g);
    if (!s) {
        destroyGpuPosePlan(ctx, g);
        return s.error();
    }
    return g;
}

void destroyGpuPosePlan(VulkanContext& ctx, GpuPosePlan& g) {
    resetGpuPosePlan(ctx, g);
    for (VkPipeline p : g.pipelines)
        if (p) vkDestroyPipeline(ctx.device, p, nullptr);
    destroyStorageLayout(ctx, g.layout);
    if (g.timestamps) vkDestroyQueryPool(ctx.device, g.timestamps, nullptr);
    for (GpuBuffer* b : {&g.plan, &g.tilts, &g.ends, &g.sectors, &g.vertexFit, &g.tangents, &g.hostPositions,
                         &g.hostNormals, &g.hostPoints, &g.hostSectors})
        destroyBuffer(ctx, *b);
    g.context = nullptr; // the emptied state below then releases nothing
    g = GpuPosePlan{};
}

void GpuPosePlan::swap(GpuPosePlan& o) noexcept {
    std::swap(vertexCount, o.vertexCount);
    std::swap(triangleCount, o.triangleCount);
    std::swap(edgeCount, o.edgeCount);
    std::swap(sectorCount, o.sectorCount);
    std::swap(controlPointCount, o.controlPointCount);
    std::swap(needsNormals, o.needsNormals);
    for (GpuBuffer GpuPosePlan::*b : {&GpuPosePlan::plan, &GpuPosePlan::tilts, &GpuPosePlan::ends,
                                      &GpuPosePlan::sectors, &GpuPosePlan::vertexFit, &GpuPosePlan::tangents,
                                      &GpuPosePlan::hostPositions, &GpuPosePlan::hostNormals,
                                      &GpuPosePlan::hostPoints, &GpuPosePlan::hostSectors})
        (this->*b).swap(o.*b);
    std::swap(params, o.params);
    layout.swap(o.layout);
    std::swap(pipelines, o.pipelines);
    bindings.swap(o.bindings);
    std::swap(maxBindings, o.maxBindings);
    cornerSector.swap(o.cornerSector);
    triangles.swap(o.triangles);
    std::swap(timestamps, o.timestamps);
    std::swap(timestampPeriod, o.timestampPeriod);
    std::swap(context, o.context);
}

GpuPosePlan& GpuPosePlan::operator=(GpuPosePlan&& o) noexcept {
    GpuPosePlan old(std::move(o));
    swap(old); // old releases what this held
    return *this;
}

GpuPosePlan::~GpuPosePlan() {
    if (context) destroyGpuPosePlan(*context, *this);
}

void resetGpuPosePlan(VulkanContext& ctx, GpuPosePlan& g) {
    for (GpuPoseBinding& b : g.bindings) destroyStorageSet(ctx, b.set);
    g.bindings.clear();
}

VkPipelineStageFlags vk::controlPointReaderStages(const VulkanContext& ctx) {
    VkPipelineStageFlags stages = VK_PIPELINE_STAGE_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT |
                                  VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT;
    if (ctx.info.enabled.tessellationShader)
        stages |= VK_PIPELINE_STAGE_TESSELLATION_CONTROL_SHADER_BIT | VK_PIPELINE_STAGE_TESSELLATION_EVALUATION_SHADER_BIT;
    if (ctx.info.enabled.geometryShader) stages |= VK_PIPELINE_STAGE_GEOMETRY_SHADER_BIT;
    return stages;
}

Status recordPosePatches(VulkanContext& ctx, GpuPosePlan& g, VkCommandBuffer cmd, const GpuPoseInputs& inputs,
                         const GpuPatchTable& table, const GpuPoseBarriers& barriers) {
    QUINTESS_TRY(checkDescriptor("positions", inputs.positions));
    if (g.needsNormals) QUINTESS_TRY(checkDescriptor("corner normals", inputs.cornerNormals));
    if (table.type != PatchType::GregoryTriangle || table.patchCount != g.triangleCount ||
        table.controlPoints.size < VkDeviceSize(g.controlPointCount) * sizeof(glm::vec4))
        return Error{"recordPosePatches: the patch table (" + std::to_string(table.patchCount) + " patches, " +
                     std::to_string(table.controlPoints.size / sizeof(glm::vec4)) +
                     " control points) is not the plan's (" + std::to_string(g.triangleCount) +
                     " Gregory triangles, " + std::to_string(g.controlPointCount) +
                     " control points): upload the plan's restTable()"};
    // The normals binding needs some buffer where the plan reads none: the positions serve.
    const VkBuffer normals = g.needsNormals ? inputs.cornerNormals.buffer : inputs.positions.buffer;
    Result<VkDescriptorSet> set = bindingFor(ctx, g, inputs.positions.buffer, normals, table.controlPoints.buffer);
    if (!set) return set.error();

    const VkPipelineStageFlags readers = barriers.outputStages ? barriers.outputStages : vk::controlPointReaderStages(ctx);
    const VkAccessFlags reads = barriers.outputAccess ? barriers.outputAccess
                                                      : VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_TRANSFER_READ_BIT;
    constexpr VkAccessFlags kPassAccess = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT;
    // Before: the caller's writes of the inputs, the previous pose's readers of the control points
    // and the previous pose's passes (the scratch is shared).
    recordMemoryBarrier(cmd, barriers.inputStages | readers | VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                  barriers.inputAccess | VK_ACCESS_SHADER_WRITE_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, kPassAccess);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, g.layout.layout, 0, 1, &*set, 0, nullptr);
    gpu::GpuPoseParams params = g.params;
    params.positionOffset = inputs.positions.offset;
    params.positionStride = inputs.positions.stride;
    params.normalOffset = g.needsNormals ? inputs.cornerNormals.offset : 0;
    params.normalStride = g.needsNormals ? inputs.cornerNormals.stride : 3;
    const uint32_t items[QUINTESS_POSE_PASS_COUNT] = {g.sectorCount, g.vertexCount, 2 * g.edgeCount, g.edgeCount,
                                                3 * g.triangleCount};
    const uint32_t perDispatch = uint32_t(std::min<uint64_t>(
        UINT32_MAX / 2, uint64_t(ctx.info.limits.maxComputeWorkGroupCount[0]) * QUINTESS_POSE_WORKGROUP_SIZE));
    // Each pass reads what the passes before it wrote, except that the rows read only the edge
    // ends (and sectors), not the curves: those two share one barrier.
    constexpr bool kBarrierBefore[QUINTESS_POSE_PASS_COUNT] = {false, true, true, true, false};
    for (uint32_t pass = 0; pass < QUINTESS_POSE_PASS_COUNT; ++pass) {
        if (kBarrierBefore[pass])
            recordMemoryBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                          VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, kPassAccess);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, g.pipelines[pass]);
        for (params.first = 0; params.first < items[pass]; params.first += params.count) {
            params.count = std::min(items[pass] - params.first, perDispatch);
            vkCmdPushConstants(cmd, g.layout.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(params), &params);
            vkCmdDispatch(cmd, (params.count + QUINTESS_POSE_WORKGROUP_SIZE - 1) / QUINTESS_POSE_WORKGROUP_SIZE, 1, 1);
        }
    }
    // After: the readers of the control points; the caller's next writes of the inputs wait too.
    recordMemoryBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                  readers | barriers.inputStages, reads);
    return {};
}

} // namespace quintess
