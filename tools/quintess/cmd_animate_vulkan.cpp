// quintess animate --device vulkan: each pose through the Vulkan compute construction
// (quintess/vk_pose.h), read back into the patch table that cmd_animate.cpp writes. With
// validation on (QUINTESS_VALIDATION=1), a pose during which the layer reported anything fails.
#include <cstdio>
#include <memory>

#include "commands.h"
#include "quintess/vk_pose.h"

namespace quintess::cli {

namespace {

// The Vulkan objects of one animation, destroyed with the last copy of the update function.
struct VulkanPose {
    std::unique_ptr<VulkanContext> ctx;
    GpuPosePlan plan;
    GpuPatchTable table;
    ~VulkanPose() {
        if (!ctx) return;
        destroyGpuPatchTable(*ctx, table);
        destroyGpuPosePlan(*ctx, plan);
    }
};

} // namespace

Result<PoseUpdate> vulkanPoseUpdate(const PosePlan& plan) {
    auto state = std::make_shared<VulkanPose>();
    Result<std::unique_ptr<VulkanContext>> ctx = createVulkanContext();
    if (!ctx) return Error{"--device vulkan: " + ctx.error().message};
    state->ctx = std::move(*ctx);
    Result<GpuPosePlan> gpuPlan = createGpuPosePlan(*state->ctx, plan);
    if (!gpuPlan) return gpuPlan.error();
    state->plan = std::move(*gpuPlan);
    Result<GpuPatchTable> table = uploadPatchTable(*state->ctx, plan.restTable());
    if (!table) return table.error();
    state->table = std::move(*table);
    std::printf("device: %s\n", state->ctx->info.name.c_str());
    return PoseUpdate([state](const TriangleMesh& pose, PatchTable& out, PoseReport& report, double& gpuMicroseconds) {
        VulkanContext& c = *state->ctx;
        GpuPoseReport gpu;
        Status s = posePatchesGpu(c, state->plan, state->table, pose.positions, pose.cornerNormals, out, &gpu);
        if (!s) return s;
        if (c.validation && validationIssueCount(c) > 0) {
            const std::string messages = validationReport(c);
            clearValidationMessages(c);
            return Status(Error{"the Vulkan validation layer reported problems:\n" + messages});
        }
        report.foldedCorners = gpu.foldedCorners;
        report.firstFoldedVertex = gpu.firstFoldedVertex;
        gpuMicroseconds = gpu.gpuMicroseconds;
        return Status();
    });
}

} // namespace quintess::cli
