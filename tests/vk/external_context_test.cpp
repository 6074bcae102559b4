// The renderer's own Vulkan objects (wrapVulkanContext): quintess evaluates through them,
// destroys none of them, and refuses objects it cannot work with, naming why. Validation
// messages reach the caller's callback as they happen.
#include <atomic>
#include <string>
#include <vector>

#include "quintess/vk_check.h"
#include "vk_test_util.h"

namespace quintess::test {
namespace {

ExternalVulkanObjects objectsOf(const VulkanContext& owner) {
    ExternalVulkanObjects o;
    o.instance = owner.instance;
    o.physicalDevice = owner.physicalDevice;
    o.device = owner.device;
    o.queueFamily = owner.queueFamily;
    o.queue = owner.queue;
    o.enabledFeatures = owner.info.enabled;
    o.dynamicRenderingEnabled = true; // createVulkanContext enables it
    return o;
}

// Largest |GPU - CPU| position difference of a random quintic table evaluated through `ctx`.
double evaluateThrough(VulkanContext& ctx) {
    const PatchTable table = randomQuinticTable(16, 5);
    const std::vector<PatchCoord> coords = randomCoords(table, 8, 6);
    Result<GpuEvaluator> evaluator = createGpuEvaluator(ctx);
    EXPECT_TRUE(evaluator.ok()) << (evaluator.ok() ? "" : evaluator.error().message);
    if (!evaluator) return 1e300;
    Result<GpuPatchTable> gpuTable = uploadPatchTable(ctx, table);
    EXPECT_TRUE(gpuTable.ok()) << (gpuTable.ok() ? "" : gpuTable.error().message);
    double worst = 1e300;
    if (gpuTable) {
        std::vector<double> positions(coords.size() * 3, 0.0);
        EvalOutputs out;
        out.position = positions.data();
        out.positionDesc = {0, 3, 3};
        const Status s = evaluatePatchesGpu(ctx, *evaluator, *gpuTable, coords.data(), coords.size(), out);
        EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().message);
        worst = 0.0;
        for (size_t i = 0; i < coords.size(); ++i) {
            const glm::dvec3 p = evaluatePatch(table, coords[i], 0).position;
            for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(positions[i * 3 + c] - p[c]));
        }
        destroyGpuPatchTable(ctx, *gpuTable);
    }
    destroyGpuEvaluator(ctx, *evaluator);
    return worst;
}

class ExternalContextTest : public VulkanTest {};

} // namespace

TEST_F(ExternalContextTest, WrappedContextEvaluatesAndDestroysNoneOfTheRenderersObjects) {
    {
        Result<std::unique_ptr<VulkanContext>> wrapped = wrapVulkanContext(objectsOf(*ctx));
        ASSERT_TRUE(wrapped.ok()) << wrapped.error().message;
        VulkanContext& w = **wrapped;
        EXPECT_FALSE(w.ownsDevice);
        EXPECT_EQ(w.device, ctx->device);
        EXPECT_EQ(w.info.name, ctx->info.name);
        EXPECT_EQ(w.info.index, ctx->info.index);
        EXPECT_EQ(w.info.limits.maxStorageBufferRange, ctx->info.limits.maxStorageBufferRange);
        EXPECT_NE(w.commandPool, VK_NULL_HANDLE);
        EXPECT_NE(w.commandPool, ctx->commandPool);
        // random nets in [-1,1]^3: float evaluation is good to ~1e-6 (measured 2.4e-7)
        EXPECT_LT(evaluateThrough(w), 1e-5);
        EXPECT_EQ(deviceMemoryInUse(w), 0u); // everything it allocated was freed
    }
    // The owner's device, queue and instance still work after the wrapper is gone (and the
    // owner's validation layer saw nothing wrong in what the wrapper did: TearDown checks).
    EXPECT_EQ(vkDeviceWaitIdle(ctx->device), VK_SUCCESS);
    EXPECT_LT(evaluateThrough(*ctx), 1e-5);
}

TEST_F(ExternalContextTest, WrappingObjectsQuintessCannotUseIsAnErrorNamingWhy) {
    auto messageOf = [](const ExternalVulkanObjects& o) {
        Result<std::unique_ptr<VulkanContext>> r = wrapVulkanContext(o);
        return r.ok() ? std::string("(accepted)") : r.error().message;
    };
    ExternalVulkanObjects noDevice = objectsOf(*ctx);
    noDevice.device = VK_NULL_HANDLE;
    EXPECT_NE(messageOf(noDevice).find("the device is VK_NULL_HANDLE"), std::string::npos) << messageOf(noDevice);

    ExternalVulkanObjects noTessellation = objectsOf(*ctx);
    noTessellation.enabledFeatures.tessellationShader = VK_FALSE;
    EXPECT_NE(messageOf(noTessellation).find("without the required feature tessellationShader"), std::string::npos)
        << messageOf(noTessellation);

    ExternalVulkanObjects noDynamicRendering = objectsOf(*ctx);
    noDynamicRendering.dynamicRenderingEnabled = false;
    EXPECT_NE(messageOf(noDynamicRendering).find("dynamicRendering"), std::string::npos) << messageOf(noDynamicRendering);

    ExternalVulkanObjects badFamily = objectsOf(*ctx);
    badFamily.queueFamily = 99;
    EXPECT_NE(messageOf(badFamily).find("queue family 99 does not exist"), std::string::npos) << messageOf(badFamily);

    ExternalVulkanObjects unknownFeature = objectsOf(*ctx);
    unknownFeature.requiredFeatures.push_back("noSuchFeature");
    EXPECT_NE(messageOf(unknownFeature).find("'noSuchFeature'"), std::string::npos) << messageOf(unknownFeature);
}

TEST(ValidationCallback, ReceivesEachMessageAsItHappens) {
    std::atomic<int> calls{0};
    std::string lastId;
    VulkanContextOptions o;
    o.validation = true;
    o.onValidationMessage = [&](const ValidationMessage& m) {
        ++calls;
        lastId = m.id;
    };
    Result<std::unique_ptr<VulkanContext>> created = createVulkanContext(o);
    ASSERT_TRUE(created.ok()) << created.error().message;
    VulkanContext& ctx = **created;
    ASSERT_EQ(calls.load(), 0) << validationReport(ctx);
    // A deliberate misuse: a buffer of size 0 (VUID-VkBufferCreateInfo-size-00912).
    VkBufferCreateInfo info = vkStruct<VkBufferCreateInfo>(VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO);
    info.size = 0;
    info.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    VkBuffer buffer = VK_NULL_HANDLE;
    const VkResult r = vkCreateBuffer(ctx.device, &info, nullptr, &buffer);
    if (r == VK_SUCCESS && buffer) vkDestroyBuffer(ctx.device, buffer, nullptr);
    EXPECT_GE(calls.load(), 1);
    EXPECT_NE(lastId.find("VkBufferCreateInfo-size"), std::string::npos) << lastId;
    EXPECT_EQ(validationIssueCount(ctx), size_t(calls.load())) << "recorded and called back alike";
    clearValidationMessages(ctx);
    EXPECT_EQ(validationIssueCount(ctx), 0u);
}

} // namespace quintess::test
