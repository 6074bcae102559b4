// Per-frame control-point updates recorded into the caller's command buffers (vk_control_points.h):
// two frames in flight, two updates in one command buffer, each followed by an evaluation that
// must see exactly that pose; synchronization validation on (the fixture).
#include <array>
#include <cstring>
#include <string>
#include <vector>

#include "quintess/vk_check.h"
#include "quintess/vk_commands.h"
#include "quintess/vk_control_points.h"
#include "vk_test_util.h"

#define EXPECT_CONTAINS(text, part) \
    EXPECT_NE(std::string(text).find(part), std::string::npos) << "expected \"" << (part) << "\" in: " << (text)

namespace quintess::test {
namespace {

// Pose k of the table: its points scaled and moved by k (homogeneous: w stays).
PatchTable posed(const PatchTable& rest, int k) {
    PatchTable t = rest;
    for (glm::dvec4& p : t.controlPoints) {
        const glm::dvec3 x = glm::dvec3(p) / p.w * (1.0 + 0.25 * k) + glm::dvec3(0.5 * k, -0.3 * k, 0.1 * k);
        p = glm::dvec4(x * p.w, p.w);
    }
    return t;
}

class ControlPointUpdate : public EvaluatorTest {};

TEST_F(ControlPointUpdate, FramesInFlightSeeTheirOwnPose) {
    const PatchTable rest = randomQuinticTable(7, 11);
    const uint32_t points = uint32_t(rest.controlPoints.size());
    Result<GpuPatchTable> table = uploadPatchTable(*ctx, rest);
    ASSERT_TRUE(table.ok()) << table.error().message;
    const std::vector<PatchCoord> coords = randomCoords(rest, 9, 5);
    const uint32_t n = uint32_t(coords.size());
    Result<GpuBuffer> coordBuffer = uploadPatchCoords(*ctx, *table, coords.data(), n);
    ASSERT_TRUE(coordBuffer.ok()) << coordBuffer.error().message;

    constexpr uint32_t kFramesInFlight = 2, kFrames = 4;
    // Frame 0 updates twice (pose 0 then pose 1, each evaluated); frame f > 0 once (pose f + 1).
    Result<ControlPointRing> ring = createControlPointRing(*ctx, 2 * points, kFramesInFlight);
    ASSERT_TRUE(ring.ok()) << ring.error().message;
    constexpr uint32_t kPoses = kFrames + 1;
    std::vector<GpuBuffer> outputs;
    for (uint32_t k = 0; k < kPoses; ++k) {
        Result<GpuBuffer> b = createBuffer(*ctx, VkDeviceSize(n) * 3 * sizeof(float), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                           MemoryUsage::HostVisible, "pose output");
        ASSERT_TRUE(b.ok()) << b.error().message;
        outputs.push_back(std::move(*b));
    }
    std::array<VkCommandBuffer, kFramesInFlight> cmds{};
    VkCommandBufferAllocateInfo alloc = vkStruct<VkCommandBufferAllocateInfo>(VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO);
    alloc.commandPool = ctx->commandPool;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = kFramesInFlight;
    ASSERT_EQ(vkAllocateCommandBuffers(ctx->device, &alloc, cmds.data()), VK_SUCCESS);
    std::array<VkFence, kFramesInFlight> fences{};
    for (VkFence& f : fences) {
        VkFenceCreateInfo fi = vkStruct<VkFenceCreateInfo>(VK_STRUCTURE_TYPE_FENCE_CREATE_INFO);
        fi.flags = VK_FENCE_CREATE_SIGNALED_BIT;
        ASSERT_EQ(vkCreateFence(ctx->device, &fi, nullptr, &f), VK_SUCCESS);
    }
    auto evaluate = [&](VkCommandBuffer cmd, uint32_t pose) {
        GpuEvalOutputs out;
        out.position = {outputs[pose].buffer, 0, 3, 3};
        Status s = recordEvaluatePatches(*ctx, evaluator, cmd, *table, coordBuffer->buffer, n, out);
        EXPECT_TRUE(s.ok()) << s.error().message;
    };
    auto update = [&](VkCommandBuffer cmd, uint32_t pose) {
        const PatchTable p = posed(rest, int(pose));
        Status s = recordControlPointUpdate(*ctx, cmd, *ring, *table, std::span<const glm::dvec4>(p.controlPoints));
        EXPECT_TRUE(s.ok()) << s.error().message;
    };
    uint32_t pose = 0;
    for (uint32_t frame = 0; frame < kFrames; ++frame) {
        const uint32_t slot = frame % kFramesInFlight;
        ASSERT_EQ(vkWaitForFences(ctx->device, 1, &fences[slot], VK_TRUE, UINT64_MAX), VK_SUCCESS);
        ASSERT_EQ(vkResetFences(ctx->device, 1, &fences[slot]), VK_SUCCESS);
        VkCommandBuffer cmd = cmds[slot];
        ASSERT_EQ(vkResetCommandBuffer(cmd, 0), VK_SUCCESS);
        VkCommandBufferBeginInfo begin = vkStruct<VkCommandBufferBeginInfo>(VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO);
        begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
        ASSERT_EQ(vkBeginCommandBuffer(cmd, &begin), VK_SUCCESS);
        beginControlPointFrame(*ring, frame);
        for (int times = frame == 0 ? 2 : 1; times > 0; --times, ++pose) {
            update(cmd, pose);
            evaluate(cmd, pose);
        }
        recordHostReadBarrier(cmd);
        ASSERT_EQ(vkEndCommandBuffer(cmd), VK_SUCCESS);
        VkSubmitInfo submit = vkStruct<VkSubmitInfo>(VK_STRUCTURE_TYPE_SUBMIT_INFO);
        submit.commandBufferCount = 1;
        submit.pCommandBuffers = &cmd;
        ASSERT_EQ(vkQueueSubmit(ctx->queue, 1, &submit, fences[slot]), VK_SUCCESS); // not waited for here
    }
    ASSERT_EQ(vkWaitForFences(ctx->device, kFramesInFlight, fences.data(), VK_TRUE, UINT64_MAX), VK_SUCCESS);
    ASSERT_EQ(pose, kPoses);

    std::vector<double> previous;
    for (uint32_t k = 0; k < kPoses; ++k) {
        const PatchTable p = posed(rest, int(k));
        std::vector<double> cpu(size_t(n) * 3);
        EvalOutputs e;
        e.position = cpu.data();
        evaluatePatches(p, coords.data(), n, e);
        std::vector<float> gpu(size_t(n) * 3);
        ASSERT_TRUE(readbackBuffer(*ctx, outputs[k], gpu.data(), gpu.size() * sizeof(float)).ok());
        const double diag = boundingBox(p).diagonal();
        double worst = 0.0, moved = 0.0;
        for (size_t i = 0; i < cpu.size(); ++i) {
            worst = std::max(worst, std::abs(double(gpu[i]) - cpu[i]) / diag);
            if (!previous.empty()) moved = std::max(moved, std::abs(cpu[i] - previous[i]) / diag);
        }
        EXPECT_LT(worst, 1e-5) << "pose " << k << ": the evaluation saw other control points";
        if (k > 0) {
            EXPECT_GT(moved, 1e-2) << "pose " << k << " must differ from the one before";
        }
        previous = cpu;
    }
    for (VkFence f : fences) vkDestroyFence(ctx->device, f, nullptr);
    vkFreeCommandBuffers(ctx->device, ctx->commandPool, kFramesInFlight, cmds.data());
    EXPECT_TRUE(resetGpuEvaluator(*ctx, evaluator).ok());
}

TEST_F(ControlPointUpdate, OverflowAndRangeAreErrorsNamingTheSizes) {
    const PatchTable rest = randomQuinticTable(2, 4); // 42 points
    Result<GpuPatchTable> table = uploadPatchTable(*ctx, rest);
    ASSERT_TRUE(table.ok()) << table.error().message;
    Result<ControlPointRing> ring = createControlPointRing(*ctx, 50, 2);
    ASSERT_TRUE(ring.ok()) << ring.error().message;
    const std::span<const glm::dvec4> all(rest.controlPoints);
    Status s = submitOneShot(*ctx, [&](VkCommandBuffer cmd) {
        beginControlPointFrame(*ring, 7);
        Status first = recordControlPointUpdate(*ctx, cmd, *ring, *table, all);
        EXPECT_TRUE(first.ok()) << first.error().message;
        Status second = recordControlPointUpdate(*ctx, cmd, *ring, *table, all);
        ASSERT_FALSE(second.ok());
        EXPECT_CONTAINS(second.error().message, "overflows: 42 points (672 bytes) asked for, 42 of the frame's 50 "
                                                "points (800 bytes) already used");
        Status past = recordControlPointUpdate(*ctx, cmd, *ring, *table, all.subspan(0, 5), 40);
        ASSERT_FALSE(past.ok());
        EXPECT_CONTAINS(past.error().message, "points [40, 45) are past the end of the patch table's 42 control points");
    });
    EXPECT_TRUE(s.ok()) << s.error().message;
    EXPECT_EQ(ring->slot, 1u);
    EXPECT_EQ(ring->pointsUsed, 42u);
    EXPECT_FALSE(createControlPointRing(*ctx, 0, 2).ok());
}

} // namespace
} // namespace quintess::test
