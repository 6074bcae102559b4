// Tessellation pipelines for every patch type (vk_tessellation.h); shaders: tess.vert,
// tess.tesc, tess_{triangle,quad,isoline}.tese, tess.frag.
#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "quintess/vk_tessellation.h"
#include "quintess/vk_commands.h"
#include "vk_internal.h"

namespace quintess {
namespace {

constexpr VkShaderStageFlags kStages = kTessellationPushConstantStages;
constexpr uint32_t kBindings = QUINTESS_BINDING_DISPLACEMENT + 1;
constexpr VkDeviceSize kCaptureHeader = 16;
// Tessellated vertices per draw: below the 65,536 past which lavapipe corrupts a draw.
constexpr uint32_t kVerticesPerDraw = 60000;
constexpr uint32_t kMaxPatchesPerDraw = 64;

// `capture`: the variant that passes each vertex's coordinates on to the capture stage;
// `varyings`: the one with the tangent frame and patch coordinate outputs. All surface variants
// displace (bindings 5 and 6); tess_{triangle,quad}.tese are the same without displacement.
const char* evaluationShader(PatchType type, bool capture, bool varyings) {
    switch (type) {
    case PatchType::QuinticTriangle:
    case PatchType::GregoryTriangle:
        return capture ? "tess_triangle_capture.tese" : varyings ? "tess_triangle_varyings.tese" : "tess_triangle_displace.tese";
    case PatchType::BBSurface:
        return capture ? "tess_quad_capture.tese" : varyings ? "tess_quad_varyings.tese" : "tess_quad_displace.tese";
    case PatchType::BBCurve:
        return capture ? "tess_isoline_capture.tese" : varyings ? "tess_isoline_varyings.tese" : "tess_isoline.tese";
    }
    return "";
}

// Replaces `layout`'s pipeline layout by one with the caller's sets after set 0 and its push
// constants after the library's (one range for all: Vulkan allows one range per stage).
Status addCallerLayout(VulkanContext& ctx, StorageLayout& layout, const TessellationPipelineOptions& o) {
    if (o.setLayouts.empty() && o.pushConstantRanges.empty()) return {};
    std::vector<VkDescriptorSetLayout> sets{layout.setLayout};
    sets.insert(sets.end(), o.setLayouts.begin(), o.setLayouts.end());
    VkPushConstantRange range{kStages, 0, sizeof(gpu::GpuTessParams)};
    for (const VkPushConstantRange& r : o.pushConstantRanges) {
        if ((r.stageFlags & ~kStages) != 0)
            return Error{"createGpuTessellator: a push-constant range's stages (" + std::to_string(r.stageFlags) +
                         ") must be among kTessellationPushConstantStages (" + std::to_string(kStages) + ")"};
        if (r.offset < sizeof(gpu::GpuTessParams) || r.size == 0 ||
            r.offset + r.size > ctx.info.limits.maxPushConstantsSize)
            return Error{"createGpuTessellator: push-constant range [" + std::to_string(r.offset) + ", " +
                         std::to_string(r.offset + r.size) + ") must lie in [" +
                         std::to_string(sizeof(gpu::GpuTessParams)) + ", " +
                         std::to_string(ctx.info.limits.maxPushConstantsSize) +
                         ") (after GpuTessParams, within maxPushConstantsSize)"};
        range.size = std::max(range.size, r.offset + r.size);
    }
    VkPipelineLayoutCreateInfo info = vkStruct<VkPipelineLayoutCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO);
    info.setLayoutCount = uint32_t(sets.size());
    info.pSetLayouts = sets.data();
    info.pushConstantRangeCount = 1;
    info.pPushConstantRanges = &range;
    VkPipelineLayout made = VK_NULL_HANDLE;
    QUINTESS_VK_CHECK(vkCreatePipelineLayout(ctx.device, &info, nullptr, &made));
    vkDestroyPipelineLayout(ctx.device, layout.layout, nullptr);
    layout.layout = made;
    return {};
}

} // namespace

Result<GpuTessellator> createGpuTessellator(VulkanContext& ctx, const TessellationPipelineOptions& o) {
    GpuTessellator t;
    t.context = &ctx;
    t.type = o.type;
    t.capturePrimitives = o.capturePrimitives;
    if (o.capturePrimitives && !ctx.info.enabled.geometryShader)
        return Error{"capturePrimitives needs the geometryShader feature, which device '" + ctx.info.name +
                     "' lacks"};
    Result<StorageLayout> layout = createStorageLayout(ctx, kBindings, kStages, sizeof(gpu::GpuTessParams));
    if (!layout) return layout.error();
    t.layout = std::move(*layout);
    if (Status s = addCallerLayout(ctx, t.layout, o); !s) return s.error();
    TessellationPipelineDesc d;
    d.layout = t.layout.layout;
    d.vertexShader = "tess.vert";
    d.controlShader = "tess.tesc";
    d.evaluationShader = evaluationShader(o.type, o.capturePrimitives, o.varyings);
    d.fragmentShader = "tess.frag";
    if (o.capturePrimitives) {
        // Capture only: the geometry stage emits nothing, so no fragment stage (whose inputs
        // would then have no producer).
        d.geometryShader = o.type == PatchType::BBCurve ? "tess_capture_lines.geom" : "tess_capture.geom";
        d.fragmentShader = {};
        d.fragmentModule = VK_NULL_HANDLE;
    }
    d.fragmentModule = o.fragmentShader;
    d.polygonMode = o.polygonMode;
    d.colorFormat = o.colorFormat;
    d.depthFormat = o.depthFormat;
    d.renderPass = o.renderPass;
    d.subpass = o.subpass;
    d.samples = o.samples;
    d.cullMode = o.cullMode;
    d.frontFace = o.frontFace;
    d.depthTest = o.depthTest;
    d.depthWrite = o.depthWrite;
    d.depthCompare = o.depthCompare;
    d.blend = o.blend;
    Result<VkPipeline> pipeline = createTessellationPipeline(ctx, d);
    if (!pipeline) {
        destroyGpuTessellator(ctx, t);
        return pipeline.error();
    }
    t.pipeline = *pipeline;
    Result<GpuBuffer> dummy = createBuffer(ctx, kCaptureHeader + sizeof(gpu::GpuTessVertex),
                                           VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::DeviceLocal,
                                           "the tessellator's placeholder capture buffer");
    if (!dummy) {
        destroyGpuTessellator(ctx, t);
        return dummy.error();
    }
    t.dummyCapture = std::move(*dummy);
    // Zero: a primitive capture stage bound to the dummy then sees capacity 0 and writes nothing.
    const std::vector<uint8_t> zeros(size_t(t.dummyCapture.size), 0);
    Status zeroed = uploadBuffer(ctx, t.dummyCapture, zeros.data(), zeros.size());
    if (!zeroed) {
        destroyGpuTessellator(ctx, t);
        return zeroed.error();
    }
    return t;
}

void destroyGpuTessellator(VulkanContext& ctx, GpuTessellator& t) {
    if (t.pipeline) vkDestroyPipeline(ctx.device, t.pipeline, nullptr);
    destroyStorageLayout(ctx, t.layout);
    destroyBuffer(ctx, t.dummyCapture);
    t.context = nullptr; // the emptied state below then releases nothing
    t = GpuTessellator{};
}

void GpuTessellator::swap(GpuTessellator& o) noexcept {
    std::swap(type, o.type);
    layout.swap(o.layout);
    std::swap(pipeline, o.pipeline);
    std::swap(capturePrimitives, o.capturePrimitives);
    dummyCapture.swap(o.dummyCapture);
    std::swap(context, o.context);
}

GpuTessellator& GpuTessellator::operator=(GpuTessellator&& o) noexcept {
    GpuTessellator old(std::move(o));
    swap(old); // old releases what this held
    return *this;
}

GpuTessellator::~GpuTessellator() {
    if (context) destroyGpuTessellator(*context, *this);
}

Result<StorageSet> createTessellationSet(VulkanContext& ctx, const GpuTessellator& t, const GpuPatchTable& table,
                                         VkBuffer capture, VkBuffer primitives, VkBuffer instances,
                                         VkBuffer displacement) {
    if (table.type != t.type) return Error{"createTessellationSet: the patch table's type differs from the pipeline's"};
    // Without instances nothing reads binding 4 (QUINTESS_TESS_FLAG_INSTANCES off): any buffer does.
    // The displacement placeholder is zero: a displacement header with enabled = 0.
    const VkBuffer buffers[kBindings] = {table.controlPoints.buffer, table.controlIndices.buffer,
                                         capture ? capture : t.dummyCapture.buffer,
                                         primitives ? primitives : t.dummyCapture.buffer,
                                         instances ? instances : t.dummyCapture.buffer,
                                         table.attributeValues.buffer ? table.attributeValues.buffer : t.dummyCapture.buffer,
                                         displacement ? displacement : t.dummyCapture.buffer};
    return createStorageSet(ctx, t.layout, buffers);
}

gpu::GpuTessInstance tessellationInstance(const glm::mat4& model) {
    gpu::GpuTessInstance i{};
    i.model = model;
    i.normal = glm::mat4(glm::transpose(glm::inverse(glm::mat3(model))));
    return i;
}

gpu::GpuTessParams tessellationPushConstants(const TessellationParams& p, PatchType type) {
    gpu::GpuTessParams g{};
    // glm is column-major: row i of M is (M[0][i], M[1][i], M[2][i], M[3][i]).
    const glm::mat4 rows = glm::transpose(p.viewProjection);
    g.viewProjRow0 = rows[0];
    g.viewProjRow1 = rows[1];
    g.viewProjRow2 = rows[2];
    g.viewProjRow3 = rows[3];
    const uint32_t flags = (p.cullOutsideFrustum ? QUINTESS_TESS_FLAG_FRUSTUM : 0u) |
                           (p.instanceTransforms ? QUINTESS_TESS_FLAG_INSTANCES : 0u) |
                           (p.cullBackFaces ? QUINTESS_TESS_FLAG_BACK_FACES : 0u) |
                           (p.reverseDepth ? QUINTESS_TESS_FLAG_REVERSE_DEPTH : 0u) |
                           ((tessellationSplit(p) - 1u) << QUINTESS_TESS_SPLIT_SHIFT);
    g.viewport = {p.viewport.x, p.viewport.y, float(flags), p.displacementBound};
    g.uniformLevel = p.uniformLevel;
    g.adaptivePixels = p.adaptivePixels;
    g.patchType = uint32_t(type);
    g.captureCapacity = p.captureCapacity;
    return g;
}

void recordTessellatedDraw(VkCommandBuffer cmd, const GpuTessellator& t, VkDescriptorSet set,
                           const GpuPatchTable& table, const TessellationParams& params) {
    const gpu::GpuTessParams push = tessellationPushConstants(params, t.type);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, t.pipeline);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, t.layout.layout, 0, 1, &set, 0, nullptr);
    vkCmdPushConstants(cmd, t.layout.layout, kStages, 0, sizeof(push), &push);
    // An empty tessellator (no context) draws nothing that matters: the safe batches then.
    const uint32_t perDraw = t.context ? tessellationPatchesPerDraw(t.context->info, params) : tessellationPatchesPerDraw(params);
    recordPatchDraws(cmd, 0, table.patchCount * tessellationSubPatches(tessellationSplit(params), t.type), perDraw,
                     params.instanceCount, params.firstInstance);
}

uint32_t tessellationSplit(const TessellationParams& params) {
    const float level = params.adaptivePixels > 0.0f ? params.maxLevel : params.uniformLevel;
    if (!(level > float(QUINTESS_TESS_MAX_LEVEL))) return 1;
    const float segments = std::ceil(level / (float(QUINTESS_TESS_MAX_LEVEL) - 1.0f));
    return uint32_t(std::min(segments, float(QUINTESS_TESS_MAX_SPLIT)));
}

uint32_t tessellationSubPatches(uint32_t split, PatchType type) {
    const uint32_t k = std::clamp(split, 1u, uint32_t(QUINTESS_TESS_MAX_SPLIT));
    return type == PatchType::BBCurve ? k : k * k;
}

uint32_t tessellationPatchesPerDraw(float level) {
    // Bound of the vertices of one patch at fractional odd level L: (L + 3)^2 (a quad's (n + 1)^2
    // with n <= L + 2 segments per edge; a triangle has fewer). The 64-patch cap is what the
    // library's renderer drew correctly on lavapipe at every level before (docs/LAVAPIPE.md).
    const float l = level > 0.0f ? std::clamp(level, 1.0f, float(QUINTESS_TESS_MAX_LEVEL)) : float(QUINTESS_TESS_MAX_LEVEL);
    const uint32_t perPatch = uint32_t((l + 3.0f) * (l + 3.0f));
    return std::clamp(kVerticesPerDraw / perPatch, 1u, kMaxPatchesPerDraw);
}

uint32_t tessellationPatchesPerDraw(const TessellationParams& params) {
    // Split patches: each sub-patch has at most the odd level above uniformLevel / K.
    const uint32_t k = tessellationSplit(params);
    return tessellationPatchesPerDraw(params.adaptivePixels > 0.0f ? 0.0f
                                      : k == 1                      ? params.uniformLevel
                                                                    : params.uniformLevel / float(k) + 2.0f);
}

bool batchesTessellatedDraws(const VulkanDeviceInfo& device) {
    return device.type == VK_PHYSICAL_DEVICE_TYPE_CPU || device.driverId == VK_DRIVER_ID_MESA_LLVMPIPE;
}

uint32_t tessellationPatchesPerDraw(const VulkanDeviceInfo& device, const TessellationParams& params) {
    return batchesTessellatedDraws(device) ? tessellationPatchesPerDraw(params) : UINT32_MAX;
}

void recordPatchDraws(VkCommandBuffer cmd, uint32_t firstPatch, uint32_t patchCount, uint32_t patchesPerDraw,
                      uint32_t instanceCount, uint32_t firstInstance) {
    // The driver limit is on the vertices of one draw, all its instances together.
    const uint32_t perDraw = std::max(1u, patchesPerDraw);
    const uint32_t instances = std::clamp(instanceCount, 1u, perDraw);
    const uint32_t batch = std::max(1u, perDraw / instances);
    for (uint32_t i = 0; i < instanceCount; i += instances)
        for (uint32_t done = 0; done < patchCount; done += batch)
            vkCmdDraw(cmd, std::min(batch, patchCount - done), std::min(instances, instanceCount - i),
                      firstPatch + done, firstInstance + i);
}

namespace {

// One capture: records of type Record (GpuTessVertex: vertex capture at binding 2, capacity in
// the push constants; GpuTessPrimitive: primitive capture at binding 3, capacity in the header).
template <class Record>
struct CaptureJob {
    const char* who;               // names the caller in errors ("tessellateAndCapture")
    const char* what;              // the buffer ("vertex capture buffer")
    const char* records;           // "vertices", "primitives"
    bool primitives = false;
    uint32_t perPatch = 0;         // the most records one patch can produce at the job's level
    uint32_t subPatches = 1;       // patch vertices per patch (tessellationSubPatches)
};

// Records of `job` that one capture buffer holds: the buffer is bound whole, so no more than
// one storage-buffer binding, and at most 2^24.
template <class Record>
uint32_t captureCapacityLimit(const VulkanContext& ctx) {
    const VkDeviceSize fit = (ctx.info.limits.maxStorageBufferRange - kCaptureHeader) / sizeof(Record);
    return uint32_t(std::min<VkDeviceSize>(fit, 1u << 24));
}

// Draws every patch of `table` with `params` and returns what the capture stage recorded: in
// groups of patches whose records fit one capture buffer of `capacity` records, one submission
// per group (the draws of a group batched by recordPatchDraws). A group that overflows the
// buffer is drawn again as smaller groups; a single patch that overflows it is an error.
template <class Record>
Result<std::vector<Record>> captureInGroups(VulkanContext& ctx, const GpuTessellator& t, const GpuPatchTable& table,
                                            const OffscreenTarget& target, TessellationParams params,
                                            const CaptureJob<Record>& job, uint32_t capacity, VkBuffer displacement) {
    params.cullOutsideFrustum = false; // every patch, seen or not
    params.cullBackFaces = false;
    params.instanceTransforms = false; // one untransformed instance: the set has no instance buffer
    params.instanceCount = 1;
    params.firstInstance = 0;
    params.captureCapacity = job.primitives ? 0 : capacity;
    const uint32_t patches = table.patchCount;
    uint32_t group = std::clamp(capacity / std::max(1u, job.perPatch), 1u, std::max(1u, patches));
    const std::string what = std::string(job.who) + ": " + job.what + " (" + std::to_string(capacity) + " " +
                             job.records + ")";
    const VkDeviceSize bytes = kCaptureHeader + VkDeviceSize(capacity) * sizeof(Record);
    QUINTESS_TRY(vk::checkStorageBufferRange(ctx, bytes, what));
    Result<GpuBuffer> buf = createBuffer(ctx, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::HostVisible, what);
    if (!buf) return buf.error();
    Result<StorageSet> set =
        job.primitives ? createTessellationSet(ctx, t, table, VK_NULL_HANDLE, buf->buffer, VK_NULL_HANDLE, displacement)
                       : createTessellationSet(ctx, t, table, buf->buffer, VK_NULL_HANDLE, VK_NULL_HANDLE, displacement);
    if (!set) return set.error();
    std::vector<Record> out;
    const gpu::GpuTessParams push = tessellationPushConstants(params, t.type);
    const uint32_t perDraw = tessellationPatchesPerDraw(ctx.info, params);
    for (uint32_t first = 0; first < patches;) {
        const uint32_t count = std::min(group, patches - first);
        const uint32_t header[4] = {0, job.primitives ? capacity : 0u, 0, 0};
        Status s = uploadBuffer(ctx, *buf, header, sizeof(header));
        const float clear[4] = {0, 0, 0, 0};
        if (s) s = submitOneShot(ctx, [&](VkCommandBuffer cmd) {
            recordBeginRendering(cmd, target, clear);
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, t.pipeline);
            vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, t.layout.layout, 0, 1, &set->set, 0, nullptr);
            vkCmdPushConstants(cmd, t.layout.layout, kStages, 0, sizeof(push), &push);
            recordPatchDraws(cmd, first * job.subPatches, count * job.subPatches, perDraw);
            vkCmdEndRendering(cmd);
            recordHostReadBarrier(cmd);
        });
        uint32_t captured = 0;
        if (s) s = readbackBuffer(ctx, *buf, &captured, sizeof(captured));
        if (!s) return s.error();
        if (captured > capacity) {
            // More than the estimate: capture fewer patches per submission.
            if (count == 1)
                return Error{std::string(job.who) + ": patch " + std::to_string(first) + " alone produced " +
                             std::to_string(captured) + " " + job.records + ", more than the " +
                             std::to_string(capacity) + " the capture buffer holds"};
            group = std::max(1u, uint32_t(uint64_t(count) * capacity / captured / 2));
            continue;
        }
        const size_t at = out.size();
        out.resize(at + captured);
        s = readbackBuffer(ctx, *buf, out.data() + at, captured * sizeof(Record), kCaptureHeader);
        if (!s) return s.error();
        first += count;
    }
    return out;
}

// Vertices a patch can produce at `params`' highest level: (L + 3)^2 per sub-patch of level L
// (a triangle has at most ~3.2k distinct vertices at 64, a quad ~4.3k).
uint32_t verticesPerPatch(const TessellationParams& params, PatchType type) {
    const uint32_t k = tessellationSplit(params);
    const float level = params.adaptivePixels > 0 ? float(QUINTESS_TESS_MAX_LEVEL)
                        : k == 1                  ? std::clamp(params.uniformLevel, 1.0f, 64.0f)
                                                  : std::min(64.0f, params.uniformLevel / float(k) + 2.0f);
    return tessellationSubPatches(k, type) * uint32_t((level + 3) * (level + 3));
}

// Primitives a patch can produce (triangles: fewer than two per vertex).
uint32_t primitivesPerPatch(const TessellationParams& params, PatchType type) {
    return 2 * verticesPerPatch(params, type);
}

} // namespace

Result<std::vector<gpu::GpuTessVertex>> tessellateAndCapture(VulkanContext& ctx, const GpuTessellator& t,
                                                            const GpuPatchTable& table,
                                                            const OffscreenTarget& target,
                                                            TessellationParams params, VkBuffer displacement) {
    QUINTESS_TRY(vk::checkTessellationHostMemory("tessellateAndCapture", t.type, table.patchCount, params, false));
    const uint32_t perPatch = verticesPerPatch(params, t.type);
    uint32_t capacity = params.captureCapacity;
    if (capacity == 0)
        capacity = std::max(1024u, uint32_t(std::min<uint64_t>(uint64_t(table.patchCount) * perPatch, 1u << 24)));
    // At least one patch's worth, so that every group of one patch fits.
    capacity = std::min(std::max(capacity, perPatch), captureCapacityLimit<gpu::GpuTessVertex>(ctx));
    const CaptureJob<gpu::GpuTessVertex> job{"tessellateAndCapture", "vertex capture buffer", "vertices", false, perPatch,
                                             tessellationSubPatches(tessellationSplit(params), t.type)};
    return captureInGroups(ctx, t, table, target, params, job, capacity, displacement);
}

namespace {

// Every primitive the geometry stage captured while drawing `table` (tessellateToMesh), in as
// many submissions as one storage-buffer binding of primitives needs (captureInGroups).
Result<std::vector<gpu::GpuTessPrimitive>> drawAndCapturePrimitives(VulkanContext& ctx, const GpuTessellator& t,
                                                                    const PatchTable& table,
                                                                    TessellationParams params,
                                                                    const Displacement* displacement) {
    const uint32_t perPatch = primitivesPerPatch(params, t.type);
    const uint32_t capacity = uint32_t(std::clamp<uint64_t>(uint64_t(table.patchCount()) * perPatch, 1024u,
                                                            captureCapacityLimit<gpu::GpuTessPrimitive>(ctx)));
    Result<GpuPatchTable> gpuTable = uploadPatchTable(ctx, table);
    if (!gpuTable) return gpuTable.error();
    Result<GpuBuffer> heights = displacement ? uploadDisplacement(ctx, table, *displacement) : Result<GpuBuffer>(GpuBuffer{});
    if (!heights) return heights.error();
    Result<OffscreenTarget> target = createOffscreenTarget(ctx, 1, 1);
    if (!target) return target.error();
    const CaptureJob<gpu::GpuTessPrimitive> job{"tessellateToMesh", "primitive capture buffer", "primitives", true,
                                                perPatch, tessellationSubPatches(tessellationSplit(params), t.type)};
    Result<std::vector<gpu::GpuTessPrimitive>> prims = captureInGroups(ctx, t, *gpuTable, *target, params, job, capacity, heights->buffer);
    destroyOffscreenTarget(ctx, *target);
    return prims;
}

} // namespace

Result<TessellatedMesh> tessellateToMesh(VulkanContext& ctx, const GpuTessellator& t, const PatchTable& table,
                                         TessellationParams params, double /*weldTolerance: unused*/) {
    return tessellateToMesh(ctx, t, table, params, nullptr);
}

Result<TessellatedMesh> tessellateToMesh(VulkanContext& ctx, const GpuTessellator& t, const PatchTable& table,
                                         TessellationParams params, const Displacement* displacement) {
    if (!t.capturePrimitives) return Error{"tessellateToMesh needs a tessellator created with capturePrimitives"};
    if (table.type != t.type) return Error{"tessellateToMesh: the patch table's type differs from the pipeline's"};
    params.displacementBound = displacement ? float(displacementBound(*displacement)) : 0.0f;
    QUINTESS_TRY(vk::checkTessellationHostMemory("tessellateToMesh", table, params, true));
    Result<std::vector<gpu::GpuTessPrimitive>> prims = drawAndCapturePrimitives(ctx, t, table, params, displacement);
    if (!prims) return prims.error();
    return vk::shareTessellatedVertices(*prims, table);
}

} // namespace quintess
