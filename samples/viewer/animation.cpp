// See animation.h.
#include "animation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "quintess/vk_check.h"
#include "quintess/vk_commands.h"
#include "quintess/vk_resources.h"

namespace quintess::viewer {
namespace {

// The motions' sizes: visible at a glance, far from folding the fans of typical meshes.
constexpr double kTwistRadians = 0.8;  // at half a diagonal above the centre, at the swing's peak
constexpr double kTwistPeriod = 2.0;   // seconds per swing back and forth
constexpr double kWaveHeight = 0.06;   // of the bounding-box diagonal
constexpr double kWavePeriod = 1.5;    // seconds
constexpr double kWaveRampIn = 0.5;    // seconds from rest to the full height

// The stages that read the renderer's control points (its draw).
constexpr VkPipelineStageFlags kDrawStages = VK_PIPELINE_STAGE_VERTEX_SHADER_BIT |
                                             VK_PIPELINE_STAGE_TESSELLATION_CONTROL_SHADER_BIT |
                                             VK_PIPELINE_STAGE_TESSELLATION_EVALUATION_SHADER_BIT |
                                             VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT;

Status flushIfNeeded(VulkanContext& ctx, const GpuBuffer& b) {
    if (b.hostCoherent) return {};
    VkMappedMemoryRange range = vkStruct<VkMappedMemoryRange>(VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE);
    range.memory = b.memory;
    range.size = VK_WHOLE_SIZE;
    QUINTESS_VK_CHECK(vkFlushMappedMemoryRanges(ctx.device, 1, &range));
    return {};
}

Status createSlots(VulkanContext& ctx, Animation& a) {
    const bool gpu = a.device == PoseDevice::Vulkan;
    const VkDeviceSize bytes = gpu ? VkDeviceSize(a.rest.size()) * 3 * sizeof(float)
                                   : VkDeviceSize(a.posedTable.controlPoints.size()) * sizeof(glm::vec4);
    for (AnimationSlot& slot : a.slots) {
        Result<GpuBuffer> b = createBuffer(ctx, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::HostVisible,
                                           gpu ? "animated vertex positions" : "animated control points");
        if (!b) return b.error();
        slot.buffer = std::move(*b);
    }
    if (!gpu) return {};
    Result<VkQueryPool> pool = createTimestampQueryPool(ctx, 2 * kFramesInFlight);
    if (!pool) return pool.error();
    a.timestamps = std::move(*pool);
    if (a.timestamps) a.timestampPeriod = ctx.info.limits.timestampPeriod;
    return {};
}

/// The construction on the GPU, between the slot's timestamps; reads the slot's previous ones.
Status recordGpuPose(Animation& a, uint32_t slotIndex, VkCommandBuffer cmd, const GpuPatchTable& target) {
    VulkanContext& ctx = *a.ctx;
    AnimationSlot& slot = a.slots[slotIndex];
    float* dst = static_cast<float*>(slot.buffer.mapped);
    for (size_t i = 0; i < a.posed.size(); ++i)
        for (int k = 0; k < 3; ++k) dst[3 * i + k] = float(a.posed[i][k]);
    QUINTESS_TRY(flushIfNeeded(ctx, slot.buffer));
    const uint32_t first = 2 * slotIndex;
    if (a.timestamps && slot.timed) {
        uint64_t ticks[2] = {};
        if (vkGetQueryPoolResults(ctx.device, a.timestamps, first, 2, sizeof ticks, ticks, sizeof(uint64_t),
                                  VK_QUERY_RESULT_64_BIT) == VK_SUCCESS)
            a.constructionMs = double(ticks[1] - ticks[0]) * a.timestampPeriod * 1e-6;
    }
    if (a.timestamps) {
        vkCmdResetQueryPool(cmd, a.timestamps, first, 2);
        vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, a.timestamps, first);
    }
    GpuPoseInputs inputs;
    inputs.positions = {slot.buffer.buffer, 0, 3, 3};
    QUINTESS_TRY(recordPosePatches(ctx, a.gpuPlan, cmd, inputs, target));
    if (a.timestamps) {
        vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, a.timestamps, first + 1);
        slot.timed = true;
    }
    return {};
}

/// PosePlan::update on the CPU, its control points copied into `target` after the previous
/// frame's draw and before this one's.
Status recordCpuPose(Animation& a, uint32_t slotIndex, VkCommandBuffer cmd, const GpuPatchTable& target) {
    const auto t0 = std::chrono::steady_clock::now();
    PoseReport report;
    QUINTESS_TRY(a.plan->update(a.posed, a.posedTable, &report));
    a.constructionMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    a.foldedCorners = report.foldedCorners;
    AnimationSlot& slot = a.slots[slotIndex];
    glm::vec4* dst = static_cast<glm::vec4*>(slot.buffer.mapped);
    for (size_t i = 0; i < a.posedTable.controlPoints.size(); ++i) dst[i] = glm::vec4(a.posedTable.controlPoints[i]);
    QUINTESS_TRY(flushIfNeeded(*a.ctx, slot.buffer));
    recordMemoryBarrier(cmd, kDrawStages, 0, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT);
    const VkBufferCopy copy{0, 0, VkDeviceSize(a.posedTable.controlPoints.size()) * sizeof(glm::vec4)};
    vkCmdCopyBuffer(cmd, slot.buffer.buffer, target.controlPoints.buffer, 1, &copy);
    recordMemoryBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT, kDrawStages,
                  VK_ACCESS_SHADER_READ_BIT);
    return {};
}

} // namespace

Result<Motion> parseMotion(std::string_view name) {
    if (name == "twist") return Motion::Twist;
    if (name == "wave") return Motion::Wave;
    return Error{"unknown motion '" + std::string(name) + "' (twist or wave)"};
}

Result<PoseDevice> parsePoseDevice(std::string_view name) {
    if (name == "vulkan") return PoseDevice::Vulkan;
    if (name == "cpu") return PoseDevice::Cpu;
    return Error{"unknown pose device '" + std::string(name) + "' (vulkan or cpu)"};
}

BoundingBox pointsBox(std::span<const glm::dvec3> points) {
    BoundingBox box;
    if (points.empty()) return box;
    box.min = box.max = points[0];
    for (const glm::dvec3& p : points) {
        box.min = glm::min(box.min, p);
        box.max = glm::max(box.max, p);
    }
    return box;
}

void poseVertices(Motion motion, const BoundingBox& box, std::span<const glm::dvec3> rest, double seconds,
                  std::span<glm::dvec3> posed) {
    const glm::dvec3 centre = 0.5 * (box.min + box.max), extent = box.max - box.min;
    constexpr double kTau = 2.0 * std::numbers::pi;
    if (motion == Motion::Twist) {
        // Per half diagonal, not per half height: a flat mesh twists less instead of shearing.
        const double halfDiagonal = std::max(0.5 * box.diagonal(), 1e-300);
        const double swing = kTwistRadians * std::sin(kTau * seconds / kTwistPeriod);
        for (size_t i = 0; i < rest.size(); ++i) {
            const glm::dvec3 p = rest[i] - centre;
            const double angle = swing * p.y / halfDiagonal, c = std::cos(angle), s = std::sin(angle);
            posed[i] = centre + glm::dvec3(c * p.x + s * p.z, p.y, -s * p.x + c * p.z);
        }
        return;
    }
    const double height = kWaveHeight * box.diagonal() * std::min(seconds / kWaveRampIn, 1.0);
    const double wavelength = std::max({extent.x, extent.z, 1e-300});
    for (size_t i = 0; i < rest.size(); ++i) {
        const double phase = kTau * ((rest[i].x - box.min.x) / wavelength - seconds / kWavePeriod);
        posed[i] = rest[i] + glm::dvec3(0.0, height * std::sin(phase), 0.0);
    }
}

Animation::~Animation() {
    if (!ctx) return;
    for (AnimationSlot& slot : slots)
        if (slot.buffer.buffer) destroyBuffer(*ctx, slot.buffer);
    if (timestamps) vkDestroyQueryPool(ctx->device, timestamps, nullptr);
    destroyGpuPosePlan(*ctx, gpuPlan);
}

Result<std::unique_ptr<Animation>> createAnimation(VulkanContext& ctx, TriangleMesh rest, Motion motion,
                                                   PoseDevice device) {
    rest.cornerNormals.clear(); // a pose's file normals would have to move with it
    G1Options options;
    options.construction = G1Construction::Local;
    Result<PosePlan> plan = PosePlan::create(rest, options);
    if (!plan) return plan.error();
    auto a = std::make_unique<Animation>();
    a->ctx = &ctx;
    a->motion = motion;
    a->device = device;
    a->plan = std::make_unique<PosePlan>(std::move(*plan));
    a->rest = rest.positions;
    a->posed = rest.positions;
    a->restBox = pointsBox(a->rest);
    if (device == PoseDevice::Vulkan) {
        Result<GpuPosePlan> gpu = createGpuPosePlan(ctx, *a->plan, kFramesInFlight);
        if (!gpu) return gpu.error();
        a->gpuPlan = std::move(*gpu);
    } else {
        a->posedTable = a->plan->restTable();
    }
    QUINTESS_TRY(createSlots(ctx, *a));
    return a;
}

Status recordAnimationFrame(Animation& a, uint32_t slot, VkCommandBuffer cmd, const GpuPatchTable& target) {
    poseVertices(a.motion, a.restBox, a.rest, a.frame * kAnimationStep, a.posed);
    QUINTESS_TRY(a.device == PoseDevice::Vulkan ? recordGpuPose(a, slot, cmd, target) : recordCpuPose(a, slot, cmd, target));
    ++a.frame;
    return {};
}

std::string constructionText(const Animation& a) {
    if (a.constructionMs < 0.0) return "";
    char text[96];
    std::snprintf(text, sizeof text, "construction %.3f ms/frame (%s)", a.constructionMs,
                  a.device == PoseDevice::Vulkan ? "vulkan" : "cpu");
    return text;
}

} // namespace quintess::viewer
