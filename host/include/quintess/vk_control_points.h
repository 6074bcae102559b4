// quintess — per-frame updates of a patch table's control points, recorded into the caller's
// command buffer (no waiting, no queue submission of the library's own).
//
//   Result<ControlPointRing> ring = createControlPointRing(ctx, pointsPerFrame, framesInFlight); // once
//   per frame f, once the fence of frame f - framesInFlight has been waited for:
//     beginControlPointFrame(*ring, f);
//     recordControlPointUpdate(ctx, cmd, *ring, table, newPoints);   // outside a render pass
//     ... tessellated draws / recordEvaluatePatches read the new points ...
//
// The points are converted to float on the host straight into the ring (a host-visible buffer
// with one slot per frame in flight), then copied into GpuPatchTable::controlPoints with
// vkCmdCopyBuffer between two barriers: one that waits for the readers of the old points (and
// for any earlier write of them: a previous update or a compute construction, vk_pose.h), one
// that makes the copy visible to every later reader. The texel views of the table see the new
// points too (they view the same buffer); the control indices never change.
//
// The compute construction of animated meshes (recordPosePatches, vk_pose.h) writes the same
// buffer from a compute pass. Both wait for each other's writes and for every reader before they
// write, so updates and poses of one table may be recorded in any order in one command buffer:
// the later write wins, point by point.
#pragma once

#include <cstdint>
#include <span>

#include <glm/glm.hpp>

#include "quintess/vk_buffers.h"
#include "quintess/vk_patch_table.h"

namespace quintess {

/// A host-visible staging ring of framesInFlight slots of pointsPerFrame control points each
/// (vec4). Move-only (its buffer is a GpuBuffer owner).
struct ControlPointRing {
    /// framesInFlight * pointsPerFrame vec4, mapped.
    GpuBuffer buffer;
    /// Control points one frame's updates may write in all (every table updated in that frame).
    uint32_t pointsPerFrame = 0;
    /// Slots: a slot is written again framesInFlight frames later.
    uint32_t framesInFlight = 0;
    /// The slot of the current frame (beginControlPointFrame) and the points written into it.
    ///@{
    uint32_t slot = 0;
    uint32_t pointsUsed = 0;
    ///@}
};

/// Creates the ring (HostVisible). Errors: pointsPerFrame or framesInFlight 0, a ring of more
/// than maxBufferSize or out of memory (naming its size).
Result<ControlPointRing> createControlPointRing(VulkanContext& ctx, uint32_t pointsPerFrame, uint32_t framesInFlight);

/// Starts frame `frame` (any counter that grows by one per frame): later updates write slot
/// frame % framesInFlight from its start. Precondition: the command buffers of frame
/// `frame - framesInFlight` (the slot's previous user) have completed (their fence waited for).
void beginControlPointFrame(ControlPointRing& ring, uint64_t frame);

/// Records the update of control points [firstPoint, firstPoint + points.size()) of `table`
/// (PatchTable::controlPoints order, homogeneous; converted to float as uploadPatchTable does)
/// into `cmd` (recording, outside a render pass): writes them into the ring's current slot and
/// records the copy and its two barriers (see the top of this header). Errors, with nothing
/// recorded: points past the table's end (naming the range and the table's count), more points
/// than the slot has left (naming the points asked for, those used this frame and
/// pointsPerFrame, and the bytes).
Status recordControlPointUpdate(VulkanContext& ctx, VkCommandBuffer cmd, ControlPointRing& ring,
                                const GpuPatchTable& table, std::span<const glm::dvec4> points,
                                uint32_t firstPoint = 0);
/// The same for points already in float (copied as they are).
Status recordControlPointUpdate(VulkanContext& ctx, VkCommandBuffer cmd, ControlPointRing& ring,
                                const GpuPatchTable& table, std::span<const glm::vec4> points,
                                uint32_t firstPoint = 0);

} // namespace quintess
