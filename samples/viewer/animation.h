// --animate: the loaded mesh moved by a built-in motion, its patches rebuilt every frame from a
// plan of the local construction (pose_plan.h). On the GPU (the default) the frame's command
// buffer records the compute construction (vk_pose.h) before the draw, writing the renderer's
// control points: nothing is read back. On the CPU (--pose-device cpu, to compare) PosePlan::update
// builds the pose and the control points are copied in.
//
// The motion advances a fixed step per frame, so `--frames N --screenshot` shows the same pose
// on every run; frame 1 is the rest pose.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include "frame_loop.h"
#include "quintess/mesh.h"
#include "quintess/pose_plan.h"
#include "quintess/status.h"
#include "quintess/vk_pose.h"

namespace quintess::viewer {

/// The built-in motions: a twist about the vertical (+y) axis through the mesh's centre, growing
/// with height; a travelling wave along x that lifts the mesh in y.
enum class Motion { Twist, Wave };
/// "twist" or "wave"; the error lists both.
Result<Motion> parseMotion(std::string_view name);

/// Where each frame's pose is constructed.
enum class PoseDevice { Vulkan, Cpu };
/// "vulkan" or "cpu"; the error lists both.
Result<PoseDevice> parsePoseDevice(std::string_view name);

/// Animation time of one frame, in seconds.
constexpr double kAnimationStep = 1.0 / 60.0;

/// The vertices `rest` moved by `motion` at `seconds` (0: unchanged), scaled to `box`, the rest
/// vertices' bounding box. `posed` has rest.size() elements.
void poseVertices(Motion motion, const BoundingBox& box, std::span<const glm::dvec3> rest, double seconds,
                  std::span<glm::dvec3> posed);

/// The bounding box of `points`.
BoundingBox pointsBox(std::span<const glm::dvec3> points);

/// One frame in flight's buffers: the posed vertices the construction reads (Vulkan), or the
/// CPU-built control points copied to the renderer (CPU); host-visible, written after the
/// slot's fence.
struct AnimationSlot {
    GpuBuffer buffer;
    bool timed = false; ///< the slot's timestamps hold a finished construction
};

/// A mesh's animation and its GPU resources (createAnimation; the destructor frees them, so the
/// device must be idle then).
struct Animation {
    VulkanContext* ctx = nullptr;
    Motion motion = Motion::Twist;
    PoseDevice device = PoseDevice::Vulkan;
    std::unique_ptr<PosePlan> plan;
    GpuPosePlan gpuPlan;             ///< Vulkan
    PatchTable posedTable;           ///< CPU: the pose's patches
    std::vector<glm::dvec3> rest, posed;
    BoundingBox restBox;
    AnimationSlot slots[kFramesInFlight];
    VkQueryPool timestamps = VK_NULL_HANDLE; ///< two per slot (Vulkan, where the queue has them)
    double timestampPeriod = 0.0;            ///< ns per tick
    uint32_t frame = 0;                      ///< the next frame recorded (0: the rest pose)
    double constructionMs = -1.0;            ///< the last measured construction; < 0: none yet
    uint32_t foldedCorners = 0;              ///< CPU: the last pose's folded corners

    Animation() = default;
    Animation(const Animation&) = delete;
    Animation& operator=(const Animation&) = delete;
    ~Animation();
};

/// Plans the local construction of `rest` (file normals are dropped: each pose's normals are
/// computed from its positions) and creates the buffers of `device`. `plan.restTable()` is what
/// the renderer must be made from.
Result<std::unique_ptr<Animation>> createAnimation(VulkanContext& ctx, TriangleMesh rest, Motion motion,
                                                   PoseDevice device);

/// Records frame `animation.frame`'s construction into `cmd` (outside any rendering scope) for
/// frame slot `slot`, whose previous frame has completed, writing the control points of
/// `target` (the renderer's table, uploaded from the plan's restTable()); then advances a frame.
/// The draws recorded after it in `cmd` see the pose.
Status recordAnimationFrame(Animation& animation, uint32_t slot, VkCommandBuffer cmd, const GpuPatchTable& target);

/// "construction 0.42 ms/frame (vulkan)" for the title; "" before the first measurement.
std::string constructionText(const Animation& animation);

} // namespace quintess::viewer
