// quintess-embed-sample --animate: an animated mesh in a renderer's own frames (docs/RENDERER.md,
// "Animated meshes"). Once: plan the local construction of the rest mesh (pose_plan.h), upload
// its rest patches and the plan (vk_pose.h). Every frame, in ONE command buffer:
//
//   1. the renderer's own "skinning" pass: a compute shader of ours, compiled at run time, that
//      twists the rest vertices into an interleaved vertex buffer (xyz + one spare float)
//   2. the construction pass: recordPosePatches turns the posed vertices into control points
//   3. the tessellated draw of those control points (dynamic rendering into an offscreen image)
//
// After the last frame the image is written as PNG, and the GPU's control points are read back
// and compared with PosePlan::update on the CPU for the same pose (the same twist in double).
#include "animate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "quintess/image.h"
#include "quintess/mesh.h"
#include "quintess/pose_plan.h"
#include "quintess/vk_buffers.h"
#include "quintess/vk_context.h"
#include "quintess/vk_glsl_compiler.h"
#include "quintess/vk_pipelines.h"
#include "quintess/vk_pose.h"
#include "quintess/vk_targets.h"
#include "quintess/vk_tessellation.h"

namespace quintess::embed {
namespace {

// The renderer's skinning stand-in: a twist about +y through `centre`, growing with height.
// It writes vec4s (xyz + a spare float), as an interleaved vertex buffer would hold them.
const char* kSkinningShader = R"(#version 450
layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer RestPositions { float rest[]; };
layout(std430, binding = 1) writeonly buffer PosedVertices { vec4 posed[]; };
layout(push_constant) uniform Twist { vec4 centre; float radiansPerUnit; uint vertexCount; } twist;
void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= twist.vertexCount) return;
    vec3 p = vec3(rest[3 * i], rest[3 * i + 1], rest[3 * i + 2]) - twist.centre.xyz;
    float a = twist.radiansPerUnit * p.y, c = cos(a), s = sin(a);
    posed[i] = vec4(twist.centre.xyz + vec3(c * p.x + s * p.z, p.y, -s * p.x + c * p.z), 1.0);
}
)";

struct TwistConstants {
    float centre[4];
    float radiansPerUnit;
    uint32_t vertexCount;
};

// Frame k's twist: radians per unit of height, swinging with a 24-frame period.
double twistRate(uint32_t frame, double halfDiagonal) {
    return 0.7 * std::sin(2.0 * std::numbers::pi * double(frame) / 24.0) / halfDiagonal;
}

// The same twist on the CPU (double), for the check.
std::vector<glm::dvec3> twisted(const std::vector<glm::dvec3>& rest, glm::dvec3 centre, double rate) {
    std::vector<glm::dvec3> posed(rest.size());
    for (size_t i = 0; i < rest.size(); ++i) {
        const glm::dvec3 p = rest[i] - centre;
        const double a = rate * p.y, c = std::cos(a), s = std::sin(a);
        posed[i] = centre + glm::dvec3(c * p.x + s * p.z, p.y, -s * p.x + c * p.z);
    }
    return posed;
}

int fail(const std::string& what, const std::string& message) {
    std::fprintf(stderr, "quintess-embed-sample --animate: %s: %s\n", what.c_str(), message.c_str());
    return 1;
}

// Everything the walkthrough creates, destroyed in reverse order (GPU idle) by release().
struct Resources {
    VulkanContext* ctx = nullptr;
    GpuBuffer restPositions, posedVertices;
    StorageLayout skinningLayout;
    StorageSet skinningSet;
    VkPipeline skinning = VK_NULL_HANDLE;
    GpuPosePlan posePlan;
    GpuPatchTable patches;
    GpuTessellator tessellator;
    StorageSet drawSet;
    OffscreenTarget target;
    VkCommandPool pool = VK_NULL_HANDLE;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VkFence fence = VK_NULL_HANDLE;

    ~Resources() {
        if (!ctx) return;
        VulkanContext& c = *ctx;
        vkDeviceWaitIdle(c.device);
        if (fence) vkDestroyFence(c.device, fence, nullptr);
        if (pool) vkDestroyCommandPool(c.device, pool, nullptr);
        destroyOffscreenTarget(c, target);
        destroyStorageSet(c, drawSet);
        destroyGpuTessellator(c, tessellator);
        destroyGpuPatchTable(c, patches);
        destroyGpuPosePlan(c, posePlan);
        if (skinning) vkDestroyPipeline(c.device, skinning, nullptr);
        destroyStorageSet(c, skinningSet);
        destroyStorageLayout(c, skinningLayout);
        destroyBuffer(c, posedVertices);
        destroyBuffer(c, restPositions);
    }
};

// ---- once: the skinning pass (ours), the construction's plan, the draw --------------------------
Status createSkinning(VulkanContext& ctx, const TriangleMesh& mesh, Resources& r) {
    std::vector<float> rest;
    for (const glm::dvec3& p : mesh.positions) rest.insert(rest.end(), {float(p.x), float(p.y), float(p.z)});
    Result<GpuBuffer> restBuffer = createStorageBuffer(ctx, rest.data(), rest.size() * sizeof(float), "rest positions");
    if (!restBuffer) return restBuffer.error();
    r.restPositions = std::move(*restBuffer);
    // The posed vertices: device-local, written by the skinning pass, read by the construction.
    Result<GpuBuffer> posed = createBuffer(ctx, mesh.positions.size() * 4 * sizeof(float),
                                           VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::DeviceLocal, "posed vertices");
    if (!posed) return posed.error();
    r.posedVertices = std::move(*posed);
    Result<std::vector<uint32_t>> spirv = compileGlsl(ShaderStage::Compute, kSkinningShader, "skinning.comp");
    if (!spirv) return spirv.error();
    Result<StorageLayout> layout = createStorageLayout(ctx, 2, VK_SHADER_STAGE_COMPUTE_BIT, sizeof(TwistConstants));
    if (!layout) return layout.error();
    r.skinningLayout = std::move(*layout);
    const VkBuffer buffers[2] = {r.restPositions.buffer, r.posedVertices.buffer};
    Result<StorageSet> set = createStorageSet(ctx, r.skinningLayout, buffers);
    if (!set) return set.error();
    r.skinningSet = std::move(*set);
    Result<VkPipeline> pipeline = createComputePipeline(ctx, r.skinningLayout.layout, *spirv);
    if (!pipeline) return pipeline.error();
    r.skinning = std::move(*pipeline);
    return {};
}

Status createDraw(VulkanContext& ctx, const PosePlan& plan, uint32_t size, Resources& r) {
    // The rest pose's table: its indices never change, every frame rewrites its control points.
    Result<GpuPatchTable> patches = uploadPatchTable(ctx, plan.restTable());
    if (!patches) return patches.error();
    r.patches = std::move(*patches);
    Result<GpuPosePlan> posePlan = createGpuPosePlan(ctx, plan);
    if (!posePlan) return posePlan.error();
    r.posePlan = std::move(*posePlan);
    Result<OffscreenTarget> target = createOffscreenTarget(ctx, size, size);
    if (!target) return target.error();
    r.target = std::move(*target);
    TessellationPipelineOptions options;
    options.type = plan.restTable().type; // Gregory triangles
    Result<GpuTessellator> tessellator = createGpuTessellator(ctx, options);
    if (!tessellator) return tessellator.error();
    r.tessellator = std::move(*tessellator);
    Result<StorageSet> drawSet = createTessellationSet(ctx, r.tessellator, r.patches);
    if (!drawSet) return drawSet.error();
    r.drawSet = std::move(*drawSet);
    VkCommandPoolCreateInfo poolInfo{};
    poolInfo.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO;
    poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    poolInfo.queueFamilyIndex = ctx.queueFamily;
    if (vkCreateCommandPool(ctx.device, &poolInfo, nullptr, &r.pool) != VK_SUCCESS) return Error{"vkCreateCommandPool"};
    VkCommandBufferAllocateInfo alloc{};
    alloc.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
    alloc.commandPool = r.pool;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    if (vkAllocateCommandBuffers(ctx.device, &alloc, &r.cmd) != VK_SUCCESS) return Error{"vkAllocateCommandBuffers"};
    VkFenceCreateInfo fenceInfo{};
    fenceInfo.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
    if (vkCreateFence(ctx.device, &fenceInfo, nullptr, &r.fence) != VK_SUCCESS) return Error{"vkCreateFence"};
    return {};
}

TessellationParams frameTheBox(const BoundingBox& box, uint32_t size) {
    const glm::dvec3 center = 0.5 * (box.min + box.max);
    const double radius = 0.5 * box.diagonal();
    const double distance = radius / std::sin(glm::radians(20.0));
    const glm::dvec3 eye = center + glm::normalize(glm::dvec3(1.0, 0.8, 1.3)) * distance;
    glm::dmat4 projection = glm::perspectiveRH_ZO(glm::radians(40.0), 1.0, 0.1 * distance, distance + 2.0 * radius);
    projection[1][1] *= -1.0;
    TessellationParams params;
    params.viewProjection = glm::mat4(projection * glm::lookAtRH(eye, center, glm::dvec3(0, 1, 0)));
    params.viewport = {float(size), float(size)};
    params.adaptivePixels = 4.0f;
    return params;
}

// ---- every frame: skinning -> construction -> draw, in one command buffer -----------------------
Status recordAndSubmitFrame(VulkanContext& ctx, Resources& r, const TwistConstants& twist,
                            const TessellationParams& params, const float clear[4]) {
    VkCommandBuffer cmd = r.cmd;
    VkCommandBufferBeginInfo begin{};
    begin.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    if (vkBeginCommandBuffer(cmd, &begin) != VK_SUCCESS) return Error{"vkBeginCommandBuffer"};

    // 1. skinning: rest positions -> posed vertices (stride 4 floats). recordPosePatches's closing
    // barrier waited for the previous frame's reads of them, so no barrier of ours is needed.
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, r.skinning);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, r.skinningLayout.layout, 0, 1, &r.skinningSet.set, 0,
                            nullptr);
    vkCmdPushConstants(cmd, r.skinningLayout.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof twist, &twist);
    vkCmdDispatch(cmd, (twist.vertexCount + 63) / 64, 1, 1);

    // 2. the construction: its opening barrier waits for the skinning's writes (compute, the
    // default GpuPoseBarriers), its closing one makes the control points visible to the draw.
    GpuPoseInputs inputs;
    inputs.positions = {r.posedVertices.buffer, /*offset*/ 0, /*length*/ 3, /*stride*/ 4};
    if (Status s = recordPosePatches(ctx, r.posePlan, cmd, inputs, r.patches); !s) {
        vkEndCommandBuffer(cmd);
        return s;
    }

    // 3. the draw. The target is drawn every frame: order this frame's attachment writes after
    // the previous frame's.
    VkMemoryBarrier attachments{};
    attachments.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER;
    attachments.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    attachments.dstAccessMask = attachments.srcAccessMask | VK_ACCESS_COLOR_ATTACHMENT_READ_BIT |
                                VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT;
    const VkPipelineStageFlags attachmentStages = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT |
                                                  VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT |
                                                  VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
    vkCmdPipelineBarrier(cmd, attachmentStages, attachmentStages, 0, 1, &attachments, 0, nullptr, 0, nullptr);
    recordBeginRendering(cmd, r.target, clear);
    recordTessellatedDraw(cmd, r.tessellator, r.drawSet.set, r.patches, params);
    vkCmdEndRendering(cmd);
    if (vkEndCommandBuffer(cmd) != VK_SUCCESS) return Error{"vkEndCommandBuffer"};

    VkSubmitInfo submit{};
    submit.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cmd;
    if (vkQueueSubmit(ctx.queue, 1, &submit, r.fence) != VK_SUCCESS) return Error{"vkQueueSubmit"};
    // A renderer would keep frames in flight (one posed-vertex buffer and, for overlapping
    // constructions, one patch table each); the sample waits, to read the last frame back.
    if (vkWaitForFences(ctx.device, 1, &r.fence, VK_TRUE, UINT64_MAX) != VK_SUCCESS) return Error{"vkWaitForFences"};
    vkResetFences(ctx.device, 1, &r.fence);
    return {};
}

// The last frame's control points (read back) against PosePlan::update of the same pose.
int checkAgainstCpu(VulkanContext& ctx, Resources& r, PosePlan& plan, const std::vector<glm::dvec3>& posed) {
    const PatchTable& rest = plan.restTable();
    std::vector<glm::vec4> gpu(rest.controlPoints.size());
    if (Status s = readbackBuffer(ctx, r.patches.controlPoints, gpu.data(), gpu.size() * sizeof(glm::vec4)); !s)
        return fail("reading the control points back", s.error().message);
    PatchTable cpu = rest;
    if (Status s = plan.update(posed, cpu); !s) return fail("posing on the CPU", s.error().message);
    const double diagonal = boundingBox(cpu).diagonal();
    double worst = 0.0, moved = 0.0;
    for (size_t i = 0; i < gpu.size(); ++i) {
        worst = std::max(worst, glm::length(glm::dvec3(gpu[i]) - glm::dvec3(cpu.controlPoints[i])) / diagonal);
        moved = std::max(moved, glm::length(glm::dvec3(cpu.controlPoints[i]) - glm::dvec3(rest.controlPoints[i])) / diagonal);
    }
    std::printf("last frame's control points: GPU vs CPU %.3g of the diagonal (limit 1e-5), moved %.3g from rest\n",
                worst, moved);
    return worst <= 1e-5 && moved > 1e-3 ? 0 : 5;
}

Status writeImage(VulkanContext& ctx, const OffscreenTarget& target, const std::string& path) {
    Result<std::vector<uint8_t>> pixels = readbackColor(ctx, target);
    if (!pixels) return pixels.error();
    Image image;
    image.width = target.extent.width;
    image.height = target.extent.height;
    image.rgba = std::move(*pixels);
    return writePng(image, path);
}

} // namespace

int runAnimated(const AnimateArgs& args) {
    // Once, on the CPU: every discrete decision of the construction, taken at the rest pose.
    Result<TriangleMesh> mesh = readMesh(args.meshPath);
    if (!mesh) return fail("reading mesh", mesh.error().message);
    mesh->cornerNormals.clear(); // the pass computes each pose's normals from its positions
    G1Options g1;
    g1.construction = G1Construction::Local;
    Result<PosePlan> plan = PosePlan::create(*mesh, g1);
    if (!plan) return fail("planning the construction", plan.error().message);

    VulkanContextOptions contextOptions;
    contextOptions.validation = args.validation;
    contextOptions.synchronizationValidation = args.validation;
    Result<std::unique_ptr<VulkanContext>> created = createVulkanContext(contextOptions);
    if (!created) return fail("creating the Vulkan context", created.error().message);
    VulkanContext& ctx = **created;
    std::printf("mesh %s: %zu triangles -> %u Gregory patches, posed on %s for %u frames, validation %s\n",
                args.meshPath.c_str(), mesh->triangles.size(), plan->restTable().patchCount(), ctx.info.name.c_str(),
                args.frames, ctx.validation ? "on" : "off");
    int code = 0;
    {
        Resources r;
        r.ctx = &ctx;
        if (Status s = createSkinning(ctx, *mesh, r); !s) return fail("creating the skinning pass", s.error().message);
        if (Status s = createDraw(ctx, *plan, args.size, r); !s) return fail("creating the draw", s.error().message);

        BoundingBox box;
        box.min = box.max = mesh->positions.front();
        for (const glm::dvec3& p : mesh->positions) {
            box.min = glm::min(box.min, p);
            box.max = glm::max(box.max, p);
        }
        const glm::dvec3 centre = 0.5 * (box.min + box.max);
        const double halfDiagonal = 0.5 * box.diagonal();
        // The rest box frames every frame (the twist keeps the mesh near its axis).
        const TessellationParams params = frameTheBox(box, args.size);
        TwistConstants twist{{float(centre.x), float(centre.y), float(centre.z), 0.0f}, 0.0f,
                             uint32_t(mesh->positions.size())};
        for (uint32_t frame = 0; frame < args.frames; ++frame) {
            twist.radiansPerUnit = float(twistRate(frame, halfDiagonal));
            if (Status s = recordAndSubmitFrame(ctx, r, twist, params, args.clear); !s)
                return fail("frame " + std::to_string(frame), s.error().message);
        }
        if (Status s = writeImage(ctx, r.target, args.pngPath); !s) return fail("writing the PNG", s.error().message);
        std::printf("wrote %s (%ux%u), frame %u\n", args.pngPath.c_str(), args.size, args.size, args.frames - 1);
        // The CPU pose from the same float inputs the shader had (its rate and centre).
        std::vector<glm::dvec3> rest;
        for (const glm::dvec3& p : mesh->positions) rest.push_back(glm::dvec3(glm::vec3(p)));
        code = checkAgainstCpu(ctx, r, *plan,
                               twisted(rest, glm::dvec3(glm::vec3(centre)), double(twist.radiansPerUnit)));
    }
    if (args.validation && validationIssueCount(ctx) > 0) {
        std::fprintf(stderr, "quintess-embed-sample --animate: validation messages:\n%s\n", validationReport(ctx).c_str());
        return 3;
    }
    return code;
}

} // namespace quintess::embed
