// The Vulkan runtime: device selection, feature checks, error values, validation counting.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "quintess/vk_tessellation.h"
#include "quintess_shared.h"
#include "vk_test_util.h"

namespace quintess::test {
namespace {

// Restores an environment variable when the test ends.
struct ScopedEnv {
    std::string name, old;
    bool had;
    ScopedEnv(const char* n, const char* value) : name(n) {
        const char* o = std::getenv(n);
        had = o != nullptr;
        if (had) old = o;
        if (value) setenv(n, value, 1); else unsetenv(n);
    }
    ~ScopedEnv() { if (had) setenv(name.c_str(), old.c_str(), 1); else unsetenv(name.c_str()); }
};

TEST(VulkanContextTest, CreatesValidatedContextOnSomeDevice) {
    auto ctx = test::makeValidatedContext();
    ASSERT_NE(ctx, nullptr);
    EXPECT_NE(ctx->device, VK_NULL_HANDLE);
    EXPECT_NE(ctx->messenger, VK_NULL_HANDLE);
    EXPECT_TRUE(ctx->info.enabled.tessellationShader);
    EXPECT_TRUE(ctx->info.enabled.vertexPipelineStoresAndAtomics);
    EXPECT_FALSE(ctx->info.name.empty());
    EXPECT_GE(ctx->info.limits.maxTessellationPatchSize, 32u);
    EXPECT_EQ(validationIssueCount(*ctx), 0u) << validationReport(*ctx);
}

const DriverWorkaround* findWorkaround(const std::vector<DriverWorkaround>& all, const std::string& name) {
    for (const DriverWorkaround& w : all)
        if (w.name == name) return &w;
    ADD_FAILURE() << "no workaround named '" << name << "'";
    return nullptr;
}

// The lavapipe workarounds are named as needed on lavapipe (by driver id and limits) and not on a
// device whose driver and limits do not call for them; every one says what it does there.
TEST(VulkanContextTest, DriverWorkaroundsNameWhatThisDeviceNeeds) {
    auto ctx = test::makeValidatedContext();
    ASSERT_NE(ctx, nullptr);
    const std::vector<DriverWorkaround> here = driverWorkarounds(ctx->info);
    ASSERT_GE(here.size(), 5u);
    const bool lavapipe = ctx->info.driverId == VK_DRIVER_ID_MESA_LLVMPIPE;
    if (ctx->info.name.find("llvmpipe") != std::string::npos) {
        EXPECT_TRUE(lavapipe) << "driverId " << ctx->info.driverId;
    }
    for (const char* name : {"batched tessellated draws", "stripe widths from the interpolated normal",
                             "repeated captured primitives dropped"}) {
        const DriverWorkaround* w = findWorkaround(here, name);
        ASSERT_NE(w, nullptr);
        EXPECT_EQ(w->needed, lavapipe) << name;
        // Batching is the one with a cost on GPUs (draw calls): only CPU devices get it.
        if (std::string(name) == "batched tessellated draws") {
            EXPECT_EQ(w->active, ctx->info.type == VK_PHYSICAL_DEVICE_TYPE_CPU) << name;
        } else {
            EXPECT_TRUE(w->active) << name;
        }
    }
    if (lavapipe) {
        EXPECT_TRUE(findWorkaround(here, "push constants within 128 bytes")->needed);
        EXPECT_TRUE(findWorkaround(here, "compute evaluator unrolled per patch type")->needed);
        EXPECT_NE(findWorkaround(here, "push constants within 128 bytes")->effect.find("128 here: 32 bytes"),
                  std::string::npos);
    }
    // A made-up discrete GPU with larger limits needs none of the lavapipe ones.
    VulkanDeviceInfo gpu = ctx->info;
    gpu.driverId = VK_DRIVER_ID_NVIDIA_PROPRIETARY;
    gpu.type = VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU;
    gpu.limits.maxPushConstantsSize = 256;
    gpu.limits.maxTessellationPatchSize = 32;
    for (const DriverWorkaround& w : driverWorkarounds(gpu)) {
        EXPECT_FALSE(w.effect.empty()) << w.name;
        if (w.name != "displacement sampled by hand") {
            EXPECT_FALSE(w.needed) << w.name;
        }
    }
    EXPECT_NE(findWorkaround(driverWorkarounds(gpu), "push constants within 128 bytes")->effect.find("256 here: 160 bytes"),
              std::string::npos);
    EXPECT_FALSE(findWorkaround(driverWorkarounds(gpu), "batched tessellated draws")->active);
}

// The draws of recordTessellatedDraw, tessellateToMesh and the renderer are batched on CPU
// devices (lavapipe garbles larger ones) and are one vkCmdDraw on GPUs.
TEST(VulkanContextTest, TessellatedDrawsAreBatchedOnlyOnCpuDevices) {
    VulkanDeviceInfo lavapipe;
    lavapipe.driverId = VK_DRIVER_ID_MESA_LLVMPIPE;
    lavapipe.type = VK_PHYSICAL_DEVICE_TYPE_CPU;
    VulkanDeviceInfo otherCpu;
    otherCpu.driverId = VK_DRIVER_ID_GOOGLE_SWIFTSHADER;
    otherCpu.type = VK_PHYSICAL_DEVICE_TYPE_CPU;
    VulkanDeviceInfo gpu;
    gpu.driverId = VK_DRIVER_ID_AMD_OPEN_SOURCE;
    gpu.type = VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU;
    VulkanDeviceInfo integrated = gpu;
    integrated.driverId = VK_DRIVER_ID_INTEL_OPEN_SOURCE_MESA;
    integrated.type = VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU;
    EXPECT_TRUE(batchesTessellatedDraws(lavapipe));
    EXPECT_TRUE(batchesTessellatedDraws(otherCpu));
    EXPECT_FALSE(batchesTessellatedDraws(gpu));
    EXPECT_FALSE(batchesTessellatedDraws(integrated));
    for (float level : {1.0f, 7.0f, 16.0f, 64.0f, 129.0f}) {
        TessellationParams p;
        p.uniformLevel = level;
        EXPECT_EQ(tessellationPatchesPerDraw(lavapipe, p), tessellationPatchesPerDraw(p)) << level;
        EXPECT_LE(tessellationPatchesPerDraw(lavapipe, p), 64u) << level;
        EXPECT_EQ(tessellationPatchesPerDraw(gpu, p), UINT32_MAX) << level;
    }
    TessellationParams adaptive;
    adaptive.adaptivePixels = 8.0f;
    EXPECT_EQ(tessellationPatchesPerDraw(otherCpu, adaptive), tessellationPatchesPerDraw(adaptive));
    EXPECT_EQ(tessellationPatchesPerDraw(integrated, adaptive), UINT32_MAX);
}

TEST(VulkanContextTest, DeviceSelectorByIndexAndName) {
    Result<std::vector<VulkanDeviceInfo>> devices = listVulkanDevices();
    ASSERT_TRUE(devices.ok()) << devices.error().message;
    ASSERT_FALSE(devices->empty());
    const VulkanDeviceInfo& last = devices->back();
    VulkanContextOptions byIndex;
    byIndex.device = std::to_string(last.index);
    Result<std::unique_ptr<VulkanContext>> a = createVulkanContext(byIndex);
    ASSERT_TRUE(a.ok()) << a.error().message;
    EXPECT_EQ((*a)->info.name, last.name);
    VulkanContextOptions byName;
    byName.device = last.name.substr(0, 4); // a substring, any case
    for (char& c : byName.device) c = char(std::toupper(static_cast<unsigned char>(c)));
    Result<std::unique_ptr<VulkanContext>> b = createVulkanContext(byName);
    ASSERT_TRUE(b.ok()) << b.error().message;
    // the device chosen by name is the first one in enumeration order whose name contains it
    auto lower = [](std::string x) {
        for (char& c : x) c = char(std::tolower(static_cast<unsigned char>(c)));
        return x;
    };
    const VulkanDeviceInfo* expected = nullptr;
    for (const VulkanDeviceInfo& d : *devices)
        if (!expected && lower(d.name).find(lower(byName.device)) != std::string::npos) expected = &d;
    ASSERT_NE(expected, nullptr);
    EXPECT_EQ((*b)->info.name, expected->name);
    EXPECT_EQ((*b)->info.index, expected->index);
}

TEST(VulkanContextTest, SelectorNamingNoDeviceIsAnError) {
    VulkanContextOptions o;
    o.device = "no-such-gpu-xyz";
    Result<std::unique_ptr<VulkanContext>> ctx = createVulkanContext(o);
    ASSERT_FALSE(ctx.ok());
    EXPECT_NE(ctx.error().message.find("no-such-gpu-xyz"), std::string::npos) << ctx.error().message;
    EXPECT_NE(ctx.error().message.find("names no Vulkan device"), std::string::npos) << ctx.error().message;

    ScopedEnv env("QUINTESS_DEVICE", "99");
    Result<std::unique_ptr<VulkanContext>> byEnv = createVulkanContext({});
    ASSERT_FALSE(byEnv.ok());
    EXPECT_NE(byEnv.error().message.find("QUINTESS_DEVICE='99'"), std::string::npos) << byEnv.error().message;
}

TEST(VulkanContextTest, MissingRequiredFeatureNamesFeatureAndDevice) {
    Result<std::vector<VulkanDeviceInfo>> devices = listVulkanDevices();
    ASSERT_TRUE(devices.ok()) << devices.error().message;
    const VulkanDeviceInfo& dev = devices->front();
    // The first VkPhysicalDeviceFeatures member this device lacks (lavapipe: sparseBinding).
    std::string missing;
    for (const char* f : {"sparseBinding", "sparseResidencyBuffer", "sparseResidencyImage2D",
                          "sparseResidency16Samples", "sparseResidencyAliased", "variableMultisampleRate"})
        if (!*findFeature(dev.supported, f)) { missing = f; break; }
    ASSERT_FALSE(missing.empty()) << "device '" << dev.name << "' has every probed feature";
    VulkanContextOptions o;
    o.device = std::to_string(dev.index);
    o.requiredFeatures.push_back(missing);
    Result<std::unique_ptr<VulkanContext>> ctx = createVulkanContext(o);
    ASSERT_FALSE(ctx.ok());
    EXPECT_NE(ctx.error().message.find(missing), std::string::npos) << ctx.error().message;
    EXPECT_NE(ctx.error().message.find(dev.name), std::string::npos) << ctx.error().message;

    o.requiredFeatures = {"noSuchFeature"};
    Result<std::unique_ptr<VulkanContext>> bad = createVulkanContext(o);
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().message.find("noSuchFeature"), std::string::npos) << bad.error().message;
}

// Without any ICD the loader finds no driver: a clear error, no crash. Run in-process (the
// loader rescans manifests on every vkCreateInstance) and, by ctest test vk_no_driver, in a
// process whose environment names a nonexistent ICD from the start.
TEST(NoDriver, CreateContextReportsNoDriver) {
    ScopedEnv driver("VK_DRIVER_FILES", "/nonexistent/quintess_no_icd.json");
    ScopedEnv legacy("VK_ICD_FILENAMES", "/nonexistent/quintess_no_icd.json");
    Result<std::unique_ptr<VulkanContext>> ctx = createVulkanContext({});
    ASSERT_FALSE(ctx.ok());
    const std::string& m = ctx.error().message;
    EXPECT_TRUE(m.find("no Vulkan driver") != std::string::npos ||
                m.find("no Vulkan device") != std::string::npos) << m;
    Result<std::vector<VulkanDeviceInfo>> devices = listVulkanDevices();
    EXPECT_FALSE(devices.ok());
}

TEST(VulkanContextTest, ValidationMessagesAreCounted) {
    auto ctx = test::makeValidatedContext();
    ASSERT_NE(ctx, nullptr);
    // A deliberate error: a buffer of size 0 (VUID-VkBufferCreateInfo-size-00912).
    VkBufferCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO;
    info.size = 0;
    info.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    VkBuffer buffer = VK_NULL_HANDLE;
    vkCreateBuffer(ctx->device, &info, nullptr, &buffer);
    if (buffer) vkDestroyBuffer(ctx->device, buffer, nullptr);
    EXPECT_GE(validationIssueCount(*ctx), 1u);
    EXPECT_NE(validationReport(*ctx).find("VUID-VkBufferCreateInfo-size"), std::string::npos)
        << validationReport(*ctx);
    clearValidationMessages(*ctx);
    EXPECT_EQ(validationIssueCount(*ctx), 0u);
}

TEST(VulkanContextTest, EmbeddedShadersAreRegistered) {
    for (const char* name : {"evaluate.comp", "tess.vert", "tess.tesc", "tess_triangle.tese",
                             "tess_quad.tese", "tess_isoline.tese", "tess.frag"}) {
        std::span<const uint32_t> spirv = findEmbeddedSpirv(name);
        ASSERT_GT(spirv.size(), 5u) << name;
        EXPECT_EQ(spirv[0], 0x07230203u) << name; // SPIR-V magic
    }
    EXPECT_TRUE(findEmbeddedSpirv("nope.comp").empty());
}

class VulkanBufferTest : public test::VulkanTest {};

TEST_F(VulkanBufferTest, DeviceLocalRoundTripThroughStaging) {
    std::vector<uint32_t> data(10000);
    for (size_t i = 0; i < data.size(); ++i) data[i] = uint32_t(i * 2654435761u);
    Result<GpuBuffer> b = createBuffer(*ctx, data.size() * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                       MemoryUsage::DeviceLocal);
    ASSERT_TRUE(b.ok()) << b.error().message;
    ASSERT_TRUE(uploadBuffer(*ctx, *b, data.data(), data.size() * 4).ok());
    std::vector<uint32_t> back(data.size());
    ASSERT_TRUE(readbackBuffer(*ctx, *b, back.data(), back.size() * 4).ok());
    EXPECT_EQ(back, data);
    destroyBuffer(*ctx, *b);
}

} // namespace
} // namespace quintess::test
