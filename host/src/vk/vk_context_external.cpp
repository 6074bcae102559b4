// A context over the renderer's own Vulkan objects (wrapVulkanContext, vk_context.h): the same
// queries as createVulkanContext, checks instead of choices, and ownership of nothing but the
// context's own command pool.
#include <string>
#include <vector>

#include "quintess/vk_context.h"
#include "vk_internal.h"

namespace quintess {
namespace {

Status checkHandles(const ExternalVulkanObjects& o) {
    if (!o.instance) return Error{"wrapVulkanContext: the instance is VK_NULL_HANDLE"};
    if (!o.physicalDevice) return Error{"wrapVulkanContext: the physical device is VK_NULL_HANDLE"};
    if (!o.device) return Error{"wrapVulkanContext: the device is VK_NULL_HANDLE"};
    if (!o.queue) return Error{"wrapVulkanContext: the queue is VK_NULL_HANDLE"};
    return {};
}

Status checkQueueFamily(const VulkanDeviceInfo& info, VkPhysicalDevice pd, uint32_t family) {
    uint32_t n = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, nullptr);
    std::vector<VkQueueFamilyProperties> families(n);
    vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, families.data());
    if (family >= n)
        return Error{"wrapVulkanContext: queue family " + std::to_string(family) + " does not exist on '" +
                     info.name + "' (it has " + std::to_string(n) + ")"};
    const VkQueueFlags need = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
    if ((families[family].queueFlags & need) != need)
        return Error{"wrapVulkanContext: queue family " + std::to_string(family) + " of '" + info.name +
                     "' lacks graphics or compute, which quintess needs on one queue"};
    return {};
}

Status checkFeatures(const VulkanDeviceInfo& info, const ExternalVulkanObjects& o) {
    if (info.apiVersion < VK_API_VERSION_1_3)
        return Error{"wrapVulkanContext: device '" + info.name + "' supports Vulkan " +
                     apiVersionString(info.apiVersion) + ", quintess needs 1.3"};
    if (!o.dynamicRenderingEnabled)
        return Error{"wrapVulkanContext: quintess needs VkPhysicalDeviceVulkan13Features::dynamicRendering "
                     "enabled on the device"};
    for (const std::string& f : o.requiredFeatures) {
        const VkBool32* enabled = findFeature(o.enabledFeatures, f);
        if (!enabled) return Error{"wrapVulkanContext: unknown Vulkan feature name '" + f + "' in the required features"};
        if (!*enabled)
            return Error{"wrapVulkanContext: the device was created without the required feature " + f +
                         " (VkPhysicalDeviceFeatures::" + f + ")"};
    }
    return {};
}

// The device's index in the instance's enumeration order, as createVulkanContext reports it.
uint32_t enumerationIndex(VkInstance instance, VkPhysicalDevice pd) {
    uint32_t n = 0;
    vkEnumeratePhysicalDevices(instance, &n, nullptr);
    std::vector<VkPhysicalDevice> devices(n);
    vkEnumeratePhysicalDevices(instance, &n, devices.data());
    for (uint32_t i = 0; i < n; ++i)
        if (devices[i] == pd) return i;
    return 0;
}

} // namespace

Result<std::unique_ptr<VulkanContext>> wrapVulkanContext(const ExternalVulkanObjects& objects) {
    QUINTESS_TRY(checkHandles(objects));
    auto ctx = std::make_unique<VulkanContext>();
    ctx->ownsDevice = false;
    ctx->info = vk::queryDevice(objects.physicalDevice, enumerationIndex(objects.instance, objects.physicalDevice));
    QUINTESS_TRY(checkFeatures(ctx->info, objects));
    QUINTESS_TRY(checkQueueFamily(ctx->info, objects.physicalDevice, objects.queueFamily));
    ctx->info.enabled = objects.enabledFeatures;
    ctx->instance = objects.instance;
    ctx->physicalDevice = objects.physicalDevice;
    ctx->device = objects.device;
    ctx->queueFamily = objects.queueFamily;
    ctx->queue = objects.queue;
    vkGetPhysicalDeviceMemoryProperties(ctx->physicalDevice, &ctx->memoryProperties);
    QUINTESS_TRY(vk::setDeviceMemoryLimit(*ctx, 0));
    QUINTESS_TRY(vk::createCommandPool(*ctx));
    return ctx;
}

} // namespace quintess
