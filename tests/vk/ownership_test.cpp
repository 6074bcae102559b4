// The Vulkan owners are move-only and release in their destructors: a copy does not compile, a
// moved-from owner destroys nothing, the free destroy functions release early and idempotently.
#include <type_traits>
#include <utility>
#include <vector>

#include "quintess/vk_control_points.h"
#include "quintess/vk_pose.h"
#include "quintess/vk_tessellation.h"
#include "vk_test_util.h"

namespace quintess::test {
namespace {

template <class T>
constexpr bool kMoveOnlyOwner = !std::is_copy_constructible_v<T> && !std::is_copy_assignable_v<T> &&
                                std::is_nothrow_move_constructible_v<T> && std::is_nothrow_move_assignable_v<T> &&
                                std::is_nothrow_destructible_v<T>;
static_assert(kMoveOnlyOwner<GpuBuffer>);
static_assert(kMoveOnlyOwner<StorageLayout>);
static_assert(kMoveOnlyOwner<StorageSet>);
static_assert(kMoveOnlyOwner<GpuPatchTable>);
static_assert(kMoveOnlyOwner<GpuTessellator>);
static_assert(kMoveOnlyOwner<GpuEvaluator>);
static_assert(kMoveOnlyOwner<GpuPosePlan>);
static_assert(kMoveOnlyOwner<GpuPoseBinding>);
static_assert(kMoveOnlyOwner<ControlPointRing>);
static_assert(kMoveOnlyOwner<OffscreenTarget>);

using Ownership = VulkanTest;

// Moves, move assignments over live owners, early destroys, repeated destroys and scope exits:
// every allocation comes back (deviceMemoryInUse) and the validation layer (the fixture's
// TearDown) reports nothing, which it would for a handle destroyed twice or never.
TEST_F(Ownership, MovesAndDestroysReleaseEverythingOnce) {
    const VkDeviceSize before = deviceMemoryInUse(*ctx);
    const PatchTable t = randomQuinticTable(5, 3);
    {
        Result<GpuPatchTable> a = uploadPatchTable(*ctx, t);
        ASSERT_TRUE(a.ok()) << a.error().message;
        ASSERT_NE(a->controlPointTexels, VK_NULL_HANDLE);
        GpuPatchTable b = std::move(*a);          // a is empty now
        EXPECT_EQ(a->controlPoints.buffer, VK_NULL_HANDLE);
        EXPECT_EQ(a->controlPointTexels, VK_NULL_HANDLE);
        EXPECT_EQ(a->context, nullptr);
        EXPECT_EQ(b.patchCount, 5u);
        Result<GpuPatchTable> c = uploadPatchTable(*ctx, t);
        ASSERT_TRUE(c.ok()) << c.error().message;
        b = std::move(*c);                        // releases b's first table
        destroyGpuPatchTable(*ctx, b);            // early
        destroyGpuPatchTable(*ctx, b);            // idempotent
        EXPECT_EQ(b.controlPoints.buffer, VK_NULL_HANDLE);
        std::vector<GpuPatchTable> many;
        for (int i = 0; i < 5; ++i) {             // reallocations move the earlier tables
            Result<GpuPatchTable> g = uploadPatchTable(*ctx, t);
            ASSERT_TRUE(g.ok()) << g.error().message;
            many.push_back(std::move(*g));
        }
        many.erase(many.begin() + 1);             // move assignments down the vector
    } // the scope exit releases the vector's tables, c and a (empty) once each
    {
        Result<GpuEvaluator> e = createGpuEvaluator(*ctx);
        ASSERT_TRUE(e.ok()) << e.error().message;
        GpuEvaluator moved = std::move(*e);
        Result<GpuPatchTable> g = uploadPatchTable(*ctx, t);
        ASSERT_TRUE(g.ok()) << g.error().message;
        const std::vector<PatchCoord> coords = randomCoords(t, 4, 1);
        std::vector<double> out(coords.size() * kOutputStride);
        Status s = evaluatePatchesGpu(*ctx, moved, *g, coords.data(), coords.size(), wireAllOutputs(out));
        EXPECT_TRUE(s.ok()) << s.error().message; // the moved-to evaluator works
        GpuEvaluator other;
        other = std::move(moved);
        destroyGpuEvaluator(*ctx, moved);         // empty: nothing
    }
    {
        TessellationPipelineOptions o;
        Result<GpuTessellator> tess = createGpuTessellator(*ctx, o);
        ASSERT_TRUE(tess.ok()) << tess.error().message;
        GpuTessellator a = std::move(*tess);
        Result<GpuPatchTable> g = uploadPatchTable(*ctx, t);
        ASSERT_TRUE(g.ok()) << g.error().message;
        Result<StorageSet> set = createTessellationSet(*ctx, a, *g);
        ASSERT_TRUE(set.ok()) << set.error().message;
        StorageSet s1 = std::move(*set);
        StorageSet s2;
        s2 = std::move(s1);
        destroyStorageSet(*ctx, s2);
        destroyGpuTessellator(*ctx, a);
        Result<ControlPointRing> ring = createControlPointRing(*ctx, 16, 2);
        ASSERT_TRUE(ring.ok()) << ring.error().message;
        ControlPointRing r = std::move(*ring);
        EXPECT_EQ(ring->buffer.buffer, VK_NULL_HANDLE);
    }
    {
        Result<OffscreenTarget> a = createOffscreenTarget(*ctx, 16, 16);
        ASSERT_TRUE(a.ok()) << a.error().message;
        EXPECT_EQ(a->context, ctx.get());
        OffscreenTarget b = std::move(*a);        // a is empty now
        EXPECT_EQ(a->color, VK_NULL_HANDLE);
        EXPECT_EQ(a->context, nullptr);
        EXPECT_NE(b.colorView, VK_NULL_HANDLE);
        Result<OffscreenTarget> c = createOffscreenTarget(*ctx, 8, 8, VK_SAMPLE_COUNT_4_BIT);
        ASSERT_TRUE(c.ok()) << c.error().message;
        b = std::move(*c);                        // releases b's first target
        EXPECT_EQ(b.extent.width, 8u);
        EXPECT_NE(b.msaaColor, VK_NULL_HANDLE);
        destroyOffscreenTarget(*ctx, b);          // early
        destroyOffscreenTarget(*ctx, b);          // idempotent
        EXPECT_EQ(b.color, VK_NULL_HANDLE);
        std::vector<OffscreenTarget> many;
        for (int i = 0; i < 3; ++i) {
            Result<OffscreenTarget> made = createOffscreenTarget(*ctx, 4, 4);
            ASSERT_TRUE(made.ok()) << made.error().message;
            many.push_back(std::move(*made));
        }
        many.erase(many.begin());
    } // the scope exit releases the vector's targets once each
    EXPECT_EQ(deviceMemoryInUse(*ctx), before) << "every owner released its memory exactly once";
}

} // namespace
} // namespace quintess::test
