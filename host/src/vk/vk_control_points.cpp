// Per-frame control-point updates through a staging ring (vk_control_points.h).
#include <cstring>
#include <string>
#include <vector>

#include "quintess/vk_control_points.h"
#include "quintess/vk_commands.h"
#include "vk_internal.h"

namespace quintess {
namespace {

// Checks the range and reserves it in the ring's slot; returns the byte offset in the ring.
Result<VkDeviceSize> reserve(const ControlPointRing& ring, const GpuPatchTable& table, size_t count,
                             uint32_t firstPoint) {
    const uint64_t tablePoints = table.controlPoints.size / sizeof(glm::vec4);
    if (uint64_t(firstPoint) + count > tablePoints)
        return Error{"recordControlPointUpdate: points [" + std::to_string(firstPoint) + ", " +
                     std::to_string(uint64_t(firstPoint) + count) + ") are past the end of the patch table's " +
                     std::to_string(tablePoints) + " control points"};
    if (ring.framesInFlight == 0 || !ring.buffer.mapped)
        return Error{"recordControlPointUpdate: the ring was not made by createControlPointRing"};
    if (uint64_t(ring.pointsUsed) + count > ring.pointsPerFrame)
        return Error{"recordControlPointUpdate: the control-point ring overflows: " + std::to_string(count) +
                     " points (" + vk::byteCount(VkDeviceSize(count) * sizeof(glm::vec4)) + ") asked for, " +
                     std::to_string(ring.pointsUsed) + " of the frame's " + std::to_string(ring.pointsPerFrame) +
                     " points (" + vk::byteCount(VkDeviceSize(ring.pointsPerFrame) * sizeof(glm::vec4)) +
                     ") already used; create the ring with more points per frame"};
    return (VkDeviceSize(ring.slot) * ring.pointsPerFrame + ring.pointsUsed) * sizeof(glm::vec4);
}

// Makes the written slot range visible to the device and records the copy with its barriers.
Status recordCopy(VulkanContext& ctx, VkCommandBuffer cmd, ControlPointRing& ring, const GpuPatchTable& table,
                  VkDeviceSize ringOffset, size_t count, uint32_t firstPoint) {
    const VkDeviceSize bytes = VkDeviceSize(count) * sizeof(glm::vec4);
    if (!ring.buffer.hostCoherent) {
        VkMappedMemoryRange range = vkStruct<VkMappedMemoryRange>(VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE);
        range.memory = ring.buffer.memory;
        range.size = VK_WHOLE_SIZE;
        const VkResult r = vkFlushMappedMemoryRanges(ctx.device, 1, &range);
        if (r != VK_SUCCESS)
            return Error{std::string(vkResultName(r)) + " from vkFlushMappedMemoryRanges for the control-point ring"};
    }
    ring.pointsUsed += uint32_t(count);
    const VkPipelineStageFlags readers = vk::controlPointReaderStages(ctx);
    // Before: the readers of the old points (write after read) and any earlier write of them (a
    // previous update, a compute construction).
    recordMemoryBarrier(cmd, readers | VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                  VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
                  VK_ACCESS_TRANSFER_WRITE_BIT);
    const VkBufferCopy region{ringOffset, VkDeviceSize(firstPoint) * sizeof(glm::vec4), bytes};
    vkCmdCopyBuffer(cmd, ring.buffer.buffer, table.controlPoints.buffer, 1, &region);
    // After: every later reader (and a later write, which waits on this barrier's stages too).
    recordMemoryBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT, readers,
                  VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_TRANSFER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT |
                      VK_ACCESS_TRANSFER_WRITE_BIT);
    return {};
}

template <class Point>
Status recordUpdate(VulkanContext& ctx, VkCommandBuffer cmd, ControlPointRing& ring, const GpuPatchTable& table,
                    std::span<const Point> points, uint32_t firstPoint) {
    Result<VkDeviceSize> offset = reserve(ring, table, points.size(), firstPoint);
    if (!offset) return offset.error();
    if (points.empty()) return {};
    auto* dst = reinterpret_cast<glm::vec4*>(static_cast<char*>(ring.buffer.mapped) + *offset);
    for (size_t i = 0; i < points.size(); ++i) dst[i] = glm::vec4(points[i]);
    return recordCopy(ctx, cmd, ring, table, *offset, points.size(), firstPoint);
}

} // namespace

Result<ControlPointRing> createControlPointRing(VulkanContext& ctx, uint32_t pointsPerFrame, uint32_t framesInFlight) {
    if (pointsPerFrame == 0 || framesInFlight == 0)
        return Error{"createControlPointRing: " + std::to_string(pointsPerFrame) + " points per frame and " +
                     std::to_string(framesInFlight) + " frames in flight; both must be at least 1"};
    const VkDeviceSize bytes = VkDeviceSize(pointsPerFrame) * framesInFlight * sizeof(glm::vec4);
    Result<GpuBuffer> buffer = createBuffer(ctx, bytes, 0, MemoryUsage::HostVisible,
                                            "control-point ring (" + std::to_string(framesInFlight) + " frames of " +
                                                std::to_string(pointsPerFrame) + " points)");
    if (!buffer) return buffer.error();
    ControlPointRing ring;
    ring.buffer = std::move(*buffer);
    ring.pointsPerFrame = pointsPerFrame;
    ring.framesInFlight = framesInFlight;
    return ring;
}

void beginControlPointFrame(ControlPointRing& ring, uint64_t frame) {
    ring.slot = ring.framesInFlight ? uint32_t(frame % ring.framesInFlight) : 0;
    ring.pointsUsed = 0;
}

Status recordControlPointUpdate(VulkanContext& ctx, VkCommandBuffer cmd, ControlPointRing& ring,
                                const GpuPatchTable& table, std::span<const glm::dvec4> points, uint32_t firstPoint) {
    return recordUpdate(ctx, cmd, ring, table, points, firstPoint);
}

Status recordControlPointUpdate(VulkanContext& ctx, VkCommandBuffer cmd, ControlPointRing& ring,
                                const GpuPatchTable& table, std::span<const glm::vec4> points, uint32_t firstPoint) {
    return recordUpdate(ctx, cmd, ring, table, points, firstPoint);
}

} // namespace quintess
