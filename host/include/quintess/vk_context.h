// quintess — the Vulkan runtime: instance, device, queue, validation.
//
// One VulkanContext per device. It works with no display (offscreen only) and on CPU devices
// (Mesa lavapipe), which many samples' selection code skips. Device choice, in order:
// VulkanContextOptions::device, else env QUINTESS_DEVICE (a device index in enumeration order,
// or a case-insensitive substring of the device name), else the first device that has every
// required feature, preferring discrete > integrated > virtual > CPU.
//
// Errors (no Vulkan driver, no matching device, a missing required feature, a failed Vulkan
// call, device memory exhausted) come back as an Error value naming the VkResult / feature /
// device / allocation; nothing exits.
//
// Device memory: every allocation quintess makes goes through allocateDeviceMemory
// (vk_buffers.h), which checks the heap size, maxMemoryAllocationSize and an optional simulated
// budget (VulkanContextOptions::deviceMemoryLimit, env QUINTESS_DEVICE_MEMORY_LIMIT) first and
// names what was being allocated, how many bytes and which heap or limit when it fails.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "quintess/status.h"

namespace quintess {

/// "VK_ERROR_DEVICE_LOST" etc.; "VkResult(\<n\>)" for values it does not know.
const char* vkResultName(VkResult result);

/// Features quintess requires by default; their names are VkPhysicalDeviceFeatures members.
/// tessellationShader (tessellation pipelines), vertexPipelineStoresAndAtomics (the TES writes
/// what it evaluated into a storage buffer), fillModeNonSolid (wireframe rendering).
inline const std::vector<std::string> kDefaultRequiredFeatures = {
    "tessellationShader", "vertexPipelineStoresAndAtomics", "fillModeNonSolid"};
/// Enabled when present, never required.
inline const std::vector<std::string> kDefaultOptionalFeatures = {
    "shaderFloat64", "geometryShader", "wideLines", "fragmentStoresAndAtomics",
    "pipelineStatisticsQuery"};

/// One message of the validation layer (warnings and errors only).
struct ValidationMessage {
    /// Warning or error.
    VkDebugUtilsMessageSeverityFlagBitsEXT severity;
    std::string id; ///< pMessageIdName, e.g. "VUID-vkCmdDraw-None-02699"
    /// The message text (pMessage).
    std::string text;
};

/// Options of createVulkanContext.
struct VulkanContextOptions {
    /// Enable VK_LAYER_KHRONOS_validation and a debug messenger that records every warning and
    /// error of the validation layer. Also enabled by env QUINTESS_VALIDATION=1 (or =sync).
    bool validation = false;
    /// With validation: also enable synchronization validation. Also enabled by env
    /// QUINTESS_VALIDATION=sync.
    bool synchronizationValidation = false;
    /// With validation: called with every warning and error of the validation layer as it
    /// happens (after it is recorded for validationReport), on the thread of the Vulkan call
    /// that caused it, so it must be thread-safe; a debugger breakpoint or the engine's log
    /// goes here. Empty: messages are only recorded.
    std::function<void(const ValidationMessage&)> onValidationMessage;
    /// Device index or name substring; empty: env QUINTESS_DEVICE, then automatic choice.
    std::string device;
    /// VkPhysicalDeviceFeatures member names that must be present (error otherwise).
    std::vector<std::string> requiredFeatures = kDefaultRequiredFeatures;
    /// VkPhysicalDeviceFeatures member names enabled when present.
    std::vector<std::string> optionalFeatures = kDefaultOptionalFeatures;
    /// Extra instance extensions (e.g. what glfwGetRequiredInstanceExtensions lists); a missing
    /// one is an error naming it.
    std::vector<std::string> instanceExtensions;
    /// Extra device extensions (e.g. VK_KHR_swapchain); a device lacking one is unsuitable.
    std::vector<std::string> deviceExtensions;
    /// When set, the context's queue family must also pass this test (e.g. presentation support:
    /// glfwGetPhysicalDevicePresentationSupport); devices with no such family are unsuitable.
    std::function<bool(VkInstance, VkPhysicalDevice, uint32_t queueFamily)> queueFamilyFilter;
    /// Simulated device-memory budget in bytes for everything quintess allocates through the
    /// context (buffers, staging buffers, images; all heaps together). An allocation that would
    /// take the total past it fails the way VK_ERROR_OUT_OF_DEVICE_MEMORY does, with an Error
    /// naming what was being allocated, its size and the budget; the context stays usable. For
    /// testing out-of-memory paths on a large device. 0: env QUINTESS_DEVICE_MEMORY_LIMIT (a
    /// byte count, optionally with a K, M or G suffix for KiB, MiB, GiB), else no budget.
    VkDeviceSize deviceMemoryLimit = 0;
};

/// What `quintess info` prints and what the evaluators need to know about the device.
struct VulkanDeviceInfo {
    uint32_t index = 0; ///< in vkEnumeratePhysicalDevices order (what QUINTESS_DEVICE=\<n\> picks)
    /// VkPhysicalDeviceProperties::deviceName.
    std::string name;
    /// Discrete, integrated, virtual, CPU or other.
    VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
    /// VkPhysicalDeviceProperties fields of the same names.
    ///@{
    uint32_t apiVersion = 0, driverVersion = 0, vendorId = 0, deviceId = 0;
    ///@}
    /// VkPhysicalDeviceDriverProperties driverName and driverInfo.
    std::string driverName, driverInfo; ///< VkPhysicalDeviceDriverProperties
    /// VkPhysicalDeviceDriverProperties::driverID (0: not reported, before Vulkan 1.2).
    VkDriverId driverId{};
    VkPhysicalDeviceFeatures supported{}; ///< everything the device offers
    VkPhysicalDeviceFeatures enabled{};   ///< what the context enabled
    /// VkPhysicalDeviceProperties::limits.
    VkPhysicalDeviceLimits limits{};
    /// VkPhysicalDeviceSubgroupProperties::subgroupSize.
    uint32_t subgroupSize = 0;
    /// Stages that support subgroup operations.
    VkShaderStageFlags subgroupStages = 0;
    bool memoryHostCoherentOnly = false; ///< every host-visible memory type is also coherent
    /// VkPhysicalDeviceMaintenance3Properties::maxMemoryAllocationSize (0: not reported).
    VkDeviceSize maxMemoryAllocationSize = 0;
    /// VkPhysicalDeviceMaintenance4Properties::maxBufferSize (0: not reported).
    VkDeviceSize maxBufferSize = 0;
};

/// What a context records beside its Vulkan objects (validation messages, device-memory
/// accounting); internal to the library.
struct VulkanContextState;

/// The Vulkan objects quintess works with: created and owned (createVulkanContext) or the
/// renderer's own (wrapVulkanContext). Not copyable; the destructor destroys what the context
/// owns: everything for createVulkanContext (after waiting for the device), only its command
/// pool for wrapVulkanContext.
struct VulkanContext {
    /// The instance.
    VkInstance instance = VK_NULL_HANDLE;
    /// Debug messenger (validation only).
    VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
    /// The chosen physical device.
    VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
    /// The logical device.
    VkDevice device = VK_NULL_HANDLE;
    uint32_t queueFamily = 0; ///< graphics + compute (+ transfer)
    /// Queue 0 of queueFamily.
    VkQueue queue = VK_NULL_HANDLE;
    VkCommandPool commandPool = VK_NULL_HANDLE; ///< for one-shot submissions (submitOneShot, vk_commands.h)
    /// The physical device's memory types and heaps.
    VkPhysicalDeviceMemoryProperties memoryProperties{};
    /// Properties of the chosen device and the enabled features.
    VulkanDeviceInfo info;
    /// Whether the validation layer is enabled (and this context's messenger records it).
    bool validation = false;
    /// Whether instance, device and messenger are this context's (createVulkanContext) or the
    /// caller's (wrapVulkanContext).
    bool ownsDevice = true;

    /// Simulated device-memory budget in bytes (VulkanContextOptions::deviceMemoryLimit or env
    /// QUINTESS_DEVICE_MEMORY_LIMIT); 0: none.
    VkDeviceSize deviceMemoryLimit = 0;
    /// Where deviceMemoryLimit came from (named in out-of-memory errors).
    std::string deviceMemoryLimitSource;

    /// Internal records (validation messages, live allocations); read through the functions
    /// below (validationReport, deviceMemoryInUse).
    std::unique_ptr<VulkanContextState> state;

    VulkanContext();
    VulkanContext(const VulkanContext&) = delete;
    VulkanContext& operator=(const VulkanContext&) = delete;
    ~VulkanContext();
};

/// Creates instance, messenger, device and queue. Heap-allocated because the messenger keeps
/// a pointer to it.
Result<std::unique_ptr<VulkanContext>> createVulkanContext(const VulkanContextOptions& options = {});

/// A renderer's own Vulkan objects, for wrapVulkanContext.
struct ExternalVulkanObjects {
    VkInstance instance = VK_NULL_HANDLE; ///< the instance physicalDevice was enumerated from
    VkPhysicalDevice physicalDevice = VK_NULL_HANDLE; ///< a Vulkan 1.3 device
    VkDevice device = VK_NULL_HANDLE; ///< created from physicalDevice
    /// A family with graphics and compute.
    uint32_t queueFamily = 0;
    /// A queue of queueFamily. quintess submits its one-shot work (uploads, readbacks) to it and
    /// waits for it; the caller must not use the queue from another thread meanwhile (Vulkan's
    /// external synchronisation rule for queues).
    VkQueue queue = VK_NULL_HANDLE;
    /// The features the device was created with (Vulkan cannot be asked afterwards).
    VkPhysicalDeviceFeatures enabledFeatures{};
    /// Whether VkPhysicalDeviceVulkan13Features::dynamicRendering was enabled: quintess's
    /// pipelines render without render passes.
    bool dynamicRenderingEnabled = false;
    /// VkPhysicalDeviceFeatures member names that enabledFeatures must contain.
    std::vector<std::string> requiredFeatures = kDefaultRequiredFeatures;
};

/// A context over the renderer's own instance, device and queue: properties, limits and memory
/// types are queried, enabledFeatures is checked against requiredFeatures, and nothing of the
/// caller's is ever destroyed (the context creates and destroys only its own command pool).
/// Validation is the caller's: its instance's messenger sees quintess's calls like any other,
/// and validationIssueCount of such a context is 0. Errors name the missing feature, the null
/// handle or the unsuitable queue family.
Result<std::unique_ptr<VulkanContext>> wrapVulkanContext(const ExternalVulkanObjects& objects);

/// Every physical device the loader sees (for `quintess info --all` and error messages).
Result<std::vector<VulkanDeviceInfo>> listVulkanDevices();

/// Bytes of device memory allocated through allocateDeviceMemory on this context and not freed
/// yet (all heaps).
VkDeviceSize deviceMemoryInUse(VulkanContext& ctx);

/// Parses a QUINTESS_DEVICE_MEMORY_LIMIT value: a byte count, optionally followed by K, M or G
/// (KiB, MiB, GiB). Error for anything else, for 0 and for values that overflow.
Result<VkDeviceSize> parseByteCount(const std::string& text);

/// Number of validation warnings + errors recorded so far (0 when validation is off).
size_t validationIssueCount(VulkanContext& ctx);
/// All recorded validation messages, one per line ("" when none).
std::string validationReport(VulkanContext& ctx);
void clearValidationMessages(VulkanContext& ctx);

/// A behaviour of quintess made for one driver's bug or a small device limit (docs/LAVAPIPE.md),
/// as it applies to one device.
struct DriverWorkaround {
    std::string name;   ///< short name, e.g. "batched tessellated draws"
    /// Whether this device needs it: its driver is the one with the bug (by driverId), or its
    /// limits are that small.
    bool needed = false;
    /// Whether quintess applies it on this device (some apply on every device).
    bool active = false;
    /// What it does, and what it costs or changes on a device that does not need it.
    std::string effect;
};

/// Every workaround of quintess, in a fixed order, with whether `device` needs it and whether
/// it is applied there (`quintess info` prints them; tools/gpu-check.sh shows them with the
/// figures of that device).
std::vector<DriverWorkaround> driverWorkarounds(const VulkanDeviceInfo& device);

/// "1.3.230" from a VK_MAKE_API_VERSION value.
std::string apiVersionString(uint32_t version);
const char* deviceTypeName(VkPhysicalDeviceType type);

/// Looks up a VkPhysicalDeviceFeatures member by name; nullptr if there is no such feature.
const VkBool32* findFeature(const VkPhysicalDeviceFeatures& features, const std::string& name);
VkBool32* findFeature(VkPhysicalDeviceFeatures& features, const std::string& name);

} // namespace quintess
