// Instance, physical-device selection, logical device and queue (vk_context.h).
//
// Works headless: no surface extensions are requested unless the caller asks for them
// (VulkanContextOptions::instanceExtensions / deviceExtensions / queueFamilyFilter, what a
// windowed application such as samples/viewer needs), and CPU devices (lavapipe) are
// candidates like any other. Requires Vulkan 1.3 on the device (dynamic rendering for the
// offscreen targets).
#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstring>

#include "quintess/vk_context.h"
#include "vk_internal.h"

namespace quintess::vk {

VulkanDeviceInfo queryDevice(VkPhysicalDevice pd, uint32_t index) {
    VulkanDeviceInfo info;
    info.index = index;
    VkPhysicalDeviceDriverProperties driver = vkStruct<VkPhysicalDeviceDriverProperties>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES);
    VkPhysicalDeviceSubgroupProperties subgroup = vkStruct<VkPhysicalDeviceSubgroupProperties>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES);
    VkPhysicalDeviceProperties2 props = vkStruct<VkPhysicalDeviceProperties2>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2);
    VkPhysicalDeviceMaintenance3Properties maintenance3 = vkStruct<VkPhysicalDeviceMaintenance3Properties>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_3_PROPERTIES);
    VkPhysicalDeviceMaintenance4Properties maintenance4 = vkStruct<VkPhysicalDeviceMaintenance4Properties>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_4_PROPERTIES);
    VkPhysicalDeviceProperties basic{};
    vkGetPhysicalDeviceProperties(pd, &basic);
    // The *2 query with these structs needs a 1.2 device; older ones report the basics only.
    // Maintenance4 (maxBufferSize) is core in 1.3.
    if (basic.apiVersion >= VK_API_VERSION_1_2) {
        props.pNext = &driver;
        driver.pNext = &subgroup;
        subgroup.pNext = &maintenance3;
        if (basic.apiVersion >= VK_API_VERSION_1_3) maintenance3.pNext = &maintenance4;
        vkGetPhysicalDeviceProperties2(pd, &props);
        info.driverName = driver.driverName;
        info.driverInfo = driver.driverInfo;
        info.driverId = driver.driverID;
        info.subgroupSize = subgroup.subgroupSize;
        info.subgroupStages = subgroup.supportedStages;
        info.maxMemoryAllocationSize = maintenance3.maxMemoryAllocationSize;
        if (basic.apiVersion >= VK_API_VERSION_1_3) info.maxBufferSize = maintenance4.maxBufferSize;
    }
    info.name = basic.deviceName;
    info.type = basic.deviceType;
    info.apiVersion = basic.apiVersion;
    info.driverVersion = basic.driverVersion;
    info.vendorId = basic.vendorID;
    info.deviceId = basic.deviceID;
    info.limits = basic.limits;
    vkGetPhysicalDeviceFeatures(pd, &info.supported);
    VkPhysicalDeviceMemoryProperties mem{};
    vkGetPhysicalDeviceMemoryProperties(pd, &mem);
    info.memoryHostCoherentOnly = true;
    for (uint32_t i = 0; i < mem.memoryTypeCount; ++i) {
        const VkMemoryPropertyFlags f = mem.memoryTypes[i].propertyFlags;
        if ((f & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) && !(f & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT))
            info.memoryHostCoherentOnly = false;
    }
    return info;
}

Status createCommandPool(VulkanContext& ctx) {
    VkCommandPoolCreateInfo pool = vkStruct<VkCommandPoolCreateInfo>(VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO);
    pool.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT | VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
    pool.queueFamilyIndex = ctx.queueFamily;
    QUINTESS_VK_CHECK(vkCreateCommandPool(ctx.device, &pool, nullptr, &ctx.commandPool));
    return {};
}

Status setDeviceMemoryLimit(VulkanContext& ctx, VkDeviceSize optionLimit) {
    if (optionLimit) {
        ctx.deviceMemoryLimit = optionLimit;
        ctx.deviceMemoryLimitSource = "VulkanContextOptions::deviceMemoryLimit";
    } else if (const char* env = std::getenv("QUINTESS_DEVICE_MEMORY_LIMIT"); env && *env) {
        Result<VkDeviceSize> limit = parseByteCount(env);
        if (!limit) return Error{"QUINTESS_DEVICE_MEMORY_LIMIT: " + limit.error().message};
        ctx.deviceMemoryLimit = *limit;
        ctx.deviceMemoryLimitSource = "QUINTESS_DEVICE_MEMORY_LIMIT=" + std::string(env);
    }
    return {};
}

} // namespace quintess::vk

namespace quintess {
namespace {

using vk::queryDevice;

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";
constexpr uint32_t kRequiredApi = VK_API_VERSION_1_3;

bool envFlag(const char* name) {
    const char* v = std::getenv(name);
    return v && *v && std::strcmp(v, "0") != 0;
}

// QUINTESS_VALIDATION=sync: validation with synchronization validation, for programs that do
// not set the option themselves (the CLI under test).
bool syncValidationFromEnv() {
    const char* v = std::getenv("QUINTESS_VALIDATION");
    return v && std::strcmp(v, "sync") == 0;
}

std::string lower(std::string s) {
    for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

/// A queue family with graphics and compute (graphics families also do transfers) that passes
/// the caller's filter (presentation support), if any.
bool findQueueFamily(VkInstance instance, VkPhysicalDevice pd, const VulkanContextOptions& o, uint32_t& family) {
    uint32_t n = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, nullptr);
    std::vector<VkQueueFamilyProperties> families(n);
    vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, families.data());
    for (uint32_t i = 0; i < n; ++i) {
        const VkQueueFlags need = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
        if ((families[i].queueFlags & need) == need && families[i].queueCount > 0 &&
            (!o.queueFamilyFilter || o.queueFamilyFilter(instance, pd, i))) {
            family = i;
            return true;
        }
    }
    return false;
}

/// Why `info` cannot be used ("" if it can).
std::string unsuitable(const VulkanDeviceInfo& info, VkInstance instance, VkPhysicalDevice pd,
                       const VulkanContextOptions& o) {
    const std::vector<std::string>& required = o.requiredFeatures;
    uint32_t family;
    if (info.apiVersion < kRequiredApi)
        return "device '" + info.name + "' supports Vulkan " + apiVersionString(info.apiVersion) +
               ", quintess needs 1.3";
    if (!findQueueFamily(instance, pd, o, family))
        return "device '" + info.name + "' has no queue family with graphics and compute" +
               (o.queueFamilyFilter ? " that can present to the window" : "");
    if (!o.deviceExtensions.empty()) {
        uint32_t n = 0;
        vkEnumerateDeviceExtensionProperties(pd, nullptr, &n, nullptr);
        std::vector<VkExtensionProperties> available(n);
        vkEnumerateDeviceExtensionProperties(pd, nullptr, &n, available.data());
        for (const std::string& e : o.deviceExtensions)
            if (std::none_of(available.begin(), available.end(),
                             [&](const VkExtensionProperties& p) { return e == p.extensionName; }))
                return "device '" + info.name + "' lacks the device extension " + e;
    }
    for (const std::string& f : required) {
        const VkBool32* v = findFeature(info.supported, f);
        if (!v) return "unknown Vulkan feature name '" + f + "' in the required features";
        if (!*v)
            return "device '" + info.name + "' lacks the required feature " + f +
                   " (VkPhysicalDeviceFeatures::" + f + ")";
    }
    return "";
}

int typeRank(VkPhysicalDeviceType t) {
    switch (t) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 0;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 1;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 3;
    default: return 4;
    }
}

std::string deviceList(const std::vector<VulkanDeviceInfo>& infos) {
    std::string s;
    for (const VulkanDeviceInfo& i : infos)
        s += (s.empty() ? "" : ", ") + std::to_string(i.index) + ": '" + i.name + "'";
    return s;
}

Status createInstance(VulkanContext& ctx, const VulkanContextOptions& o) {
    uint32_t loaderVersion = VK_API_VERSION_1_0;
    auto enumerateVersion = reinterpret_cast<PFN_vkEnumerateInstanceVersion>(
        vkGetInstanceProcAddr(VK_NULL_HANDLE, "vkEnumerateInstanceVersion"));
    if (enumerateVersion) enumerateVersion(&loaderVersion);
    if (loaderVersion < kRequiredApi)
        return Error{"the Vulkan loader supports only Vulkan " + apiVersionString(loaderVersion) +
                     ", quintess needs 1.3"};

    std::vector<const char*> layers, extensions;
    if (ctx.validation) {
        uint32_t n = 0;
        vkEnumerateInstanceLayerProperties(&n, nullptr);
        std::vector<VkLayerProperties> available(n);
        vkEnumerateInstanceLayerProperties(&n, available.data());
        const bool found = std::any_of(available.begin(), available.end(), [](const VkLayerProperties& l) {
            return std::strcmp(l.layerName, kValidationLayer) == 0;
        });
        if (!found)
            return Error{std::string("validation was requested but the layer ") + kValidationLayer +
                         " is not installed (Debian: vulkan-validationlayers)"};
        layers.push_back(kValidationLayer);
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    }
    if (!o.instanceExtensions.empty()) {
        uint32_t n = 0;
        vkEnumerateInstanceExtensionProperties(nullptr, &n, nullptr);
        std::vector<VkExtensionProperties> available(n);
        vkEnumerateInstanceExtensionProperties(nullptr, &n, available.data());
        for (const std::string& e : o.instanceExtensions) {
            if (std::none_of(available.begin(), available.end(),
                             [&](const VkExtensionProperties& p) { return e == p.extensionName; }))
                return Error{"the Vulkan instance extension " + e + " is not available"};
            extensions.push_back(e.c_str());
        }
    }

    VkApplicationInfo app = vkStruct<VkApplicationInfo>(VK_STRUCTURE_TYPE_APPLICATION_INFO);
    app.pApplicationName = "quintess";
    app.pEngineName = "quintess";
    app.apiVersion = kRequiredApi;
    VkInstanceCreateInfo info = vkStruct<VkInstanceCreateInfo>(VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO);
    info.pApplicationInfo = &app;
    info.enabledLayerCount = uint32_t(layers.size());
    info.ppEnabledLayerNames = layers.data();
    info.enabledExtensionCount = uint32_t(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    // Chained messenger: covers vkCreateInstance / vkDestroyInstance themselves.
    VkDebugUtilsMessengerCreateInfoEXT messengerInfo = vk::debugMessengerCreateInfo(&ctx);
    const VkValidationFeatureEnableEXT syncValidation =
        VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT;
    VkValidationFeaturesEXT features = vkStruct<VkValidationFeaturesEXT>(VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT);
    if (ctx.validation) {
        info.pNext = &messengerInfo;
        if (o.synchronizationValidation || syncValidationFromEnv()) {
            features.enabledValidationFeatureCount = 1;
            features.pEnabledValidationFeatures = &syncValidation;
            messengerInfo.pNext = &features;
        }
    }
    const VkResult r = vkCreateInstance(&info, nullptr, &ctx.instance);
    if (r == VK_ERROR_INCOMPATIBLE_DRIVER)
        return Error{"no Vulkan driver: vkCreateInstance returned VK_ERROR_INCOMPATIBLE_DRIVER "
                     "(is an ICD installed? e.g. mesa-vulkan-drivers; check VK_DRIVER_FILES)"};
    QUINTESS_VK_CHECK(r);
    if (ctx.validation) QUINTESS_TRY(vk::createDebugMessenger(ctx));
    return {};
}

Result<std::vector<VkPhysicalDevice>> physicalDevices(VkInstance instance) {
    uint32_t n = 0;
    QUINTESS_VK_CHECK(vkEnumeratePhysicalDevices(instance, &n, nullptr));
    std::vector<VkPhysicalDevice> devices(n);
    if (n) QUINTESS_VK_CHECK(vkEnumeratePhysicalDevices(instance, &n, devices.data()));
    devices.resize(n);
    if (devices.empty())
        return Error{"no Vulkan device found: the loader enumerated 0 physical devices (is an ICD "
                     "installed? e.g. mesa-vulkan-drivers for lavapipe; check VK_DRIVER_FILES)"};
    return devices;
}

Status selectDevice(VulkanContext& ctx, const VulkanContextOptions& o) {
    Result<std::vector<VkPhysicalDevice>> devices = physicalDevices(ctx.instance);
    if (!devices) return devices.error();
    std::vector<VulkanDeviceInfo> infos;
    for (uint32_t i = 0; i < devices->size(); ++i) infos.push_back(queryDevice((*devices)[i], i));

    std::string selector = o.device;
    std::string source = "device selector";
    if (selector.empty()) {
        if (const char* env = std::getenv("QUINTESS_DEVICE")) selector = env;
        source = "QUINTESS_DEVICE";
    }
    int chosen = -1;
    if (!selector.empty()) {
        const bool numeric = std::all_of(selector.begin(), selector.end(),
                                         [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
        if (numeric) {
            const unsigned long idx = std::strtoul(selector.c_str(), nullptr, 10);
            if (idx >= infos.size())
                return Error{source + "='" + selector + "': no device with that index (devices: " +
                             deviceList(infos) + ")"};
            chosen = int(idx);
        } else {
            for (const VulkanDeviceInfo& i : infos)
                if (lower(i.name).find(lower(selector)) != std::string::npos) {
                    chosen = int(i.index);
                    break;
                }
            if (chosen < 0)
                return Error{source + "='" + selector + "' names no Vulkan device (devices: " +
                             deviceList(infos) + ")"};
        }
        const std::string why = unsuitable(infos[chosen], ctx.instance, (*devices)[chosen], o);
        if (!why.empty()) return Error{why};
    } else {
        std::string firstWhy;
        for (const VulkanDeviceInfo& i : infos) {
            const std::string why = unsuitable(i, ctx.instance, (*devices)[i.index], o);
            if (!why.empty()) {
                if (firstWhy.empty()) firstWhy = why;
                continue;
            }
            if (chosen < 0 || typeRank(i.type) < typeRank(infos[chosen].type)) chosen = int(i.index);
        }
        if (chosen < 0) return Error{"no suitable Vulkan device: " + firstWhy};
    }
    ctx.physicalDevice = (*devices)[chosen];
    ctx.info = infos[chosen];
    findQueueFamily(ctx.instance, ctx.physicalDevice, o, ctx.queueFamily);
    vkGetPhysicalDeviceMemoryProperties(ctx.physicalDevice, &ctx.memoryProperties);
    return {};
}

Status createDevice(VulkanContext& ctx, const VulkanContextOptions& o) {
    VkPhysicalDeviceFeatures enabled{};
    for (const std::string& f : o.requiredFeatures) *findFeature(enabled, f) = VK_TRUE;
    for (const std::string& f : o.optionalFeatures) {
        const VkBool32* have = findFeature(ctx.info.supported, f);
        if (!have) return Error{"unknown Vulkan feature name '" + f + "' in the optional features"};
        if (*have) *findFeature(enabled, f) = VK_TRUE;
    }
    ctx.info.enabled = enabled;

    VkPhysicalDeviceVulkan13Features features13 = vkStruct<VkPhysicalDeviceVulkan13Features>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES);
    VkPhysicalDeviceVulkan12Features features12 = vkStruct<VkPhysicalDeviceVulkan12Features>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES);
    features13.pNext = &features12;
    VkPhysicalDeviceFeatures2 query = vkStruct<VkPhysicalDeviceFeatures2>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2);
    query.pNext = &features13;
    vkGetPhysicalDeviceFeatures2(ctx.physicalDevice, &query);
    if (!features13.dynamicRendering)
        return Error{"device '" + ctx.info.name + "' lacks the required feature dynamicRendering "
                     "(VkPhysicalDeviceVulkan13Features::dynamicRendering)"};
    VkPhysicalDeviceVulkan13Features enable13 = vkStruct<VkPhysicalDeviceVulkan13Features>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES);
    enable13.dynamicRendering = VK_TRUE;
    enable13.synchronization2 = features13.synchronization2;
    // Optional: lets renderers use DEPTH_ATTACHMENT_OPTIMAL layouts (core 1.2, must be enabled).
    VkPhysicalDeviceVulkan12Features enable12 = vkStruct<VkPhysicalDeviceVulkan12Features>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES);
    enable12.separateDepthStencilLayouts = features12.separateDepthStencilLayouts;
    enable13.pNext = &enable12;

    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queue = vkStruct<VkDeviceQueueCreateInfo>(VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO);
    queue.queueFamilyIndex = ctx.queueFamily;
    queue.queueCount = 1;
    queue.pQueuePriorities = &priority;
    VkDeviceCreateInfo info = vkStruct<VkDeviceCreateInfo>(VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO);
    info.pNext = &enable13;
    info.queueCreateInfoCount = 1;
    info.pQueueCreateInfos = &queue;
    info.pEnabledFeatures = &enabled;
    std::vector<const char*> extensions;
    for (const std::string& e : o.deviceExtensions) extensions.push_back(e.c_str());
    info.enabledExtensionCount = uint32_t(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    QUINTESS_VK_CHECK(vkCreateDevice(ctx.physicalDevice, &info, nullptr, &ctx.device));
    vkGetDeviceQueue(ctx.device, ctx.queueFamily, 0, &ctx.queue);
    return vk::createCommandPool(ctx);
}

} // namespace

std::string apiVersionString(uint32_t v) {
    return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) +
           "." + std::to_string(VK_API_VERSION_PATCH(v));
}

const char* deviceTypeName(VkPhysicalDeviceType type) {
    switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete GPU";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated GPU";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual GPU";
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "CPU";
    default: return "other";
    }
}

VulkanContext::VulkanContext() : state(std::make_unique<VulkanContextState>()) {}

VulkanContext::~VulkanContext() {
    if (!ownsDevice) {
        // The renderer's objects: only the pool is ours, and no work of it is pending (one-shot
        // submissions wait for their fence).
        if (device && commandPool) vkDestroyCommandPool(device, commandPool, nullptr);
        return;
    }
    if (device) {
        vkDeviceWaitIdle(device);
        if (commandPool) vkDestroyCommandPool(device, commandPool, nullptr);
        vkDestroyDevice(device, nullptr);
    }
    if (instance) {
        vk::destroyDebugMessenger(*this);
        vkDestroyInstance(instance, nullptr);
    }
}

VkDeviceSize deviceMemoryInUse(VulkanContext& ctx) {
    std::lock_guard<std::mutex> lock(ctx.state->memoryMutex);
    VkDeviceSize total = 0;
    for (VkDeviceSize h : ctx.state->heapBytesInUse) total += h;
    return total;
}

Result<VkDeviceSize> parseByteCount(const std::string& text) {
    const Error bad{"'" + text + "' is not a byte count (expected e.g. 1048576, 64K, 256M or 2G)"};
    size_t digits = 0;
    while (digits < text.size() && std::isdigit(static_cast<unsigned char>(text[digits]))) ++digits;
    if (digits == 0 || digits > 19) return bad;
    VkDeviceSize value = std::stoull(text.substr(0, digits));
    const std::string suffix = lower(text.substr(digits));
    int shift = 0;
    if (suffix == "k" || suffix == "kib") shift = 10;
    else if (suffix == "m" || suffix == "mib") shift = 20;
    else if (suffix == "g" || suffix == "gib") shift = 30;
    else if (!suffix.empty()) return bad;
    if (value == 0) return Error{"'" + text + "': the byte count must be positive"};
    if (value > (~VkDeviceSize(0) >> shift)) return Error{"'" + text + "' is too large"};
    return value << shift;
}

Result<std::unique_ptr<VulkanContext>> createVulkanContext(const VulkanContextOptions& options) {
    auto ctx = std::make_unique<VulkanContext>();
    ctx->validation = options.validation || envFlag("QUINTESS_VALIDATION");
    ctx->state->onValidationMessage = options.onValidationMessage;
    QUINTESS_TRY(vk::setDeviceMemoryLimit(*ctx, options.deviceMemoryLimit));
    QUINTESS_TRY(createInstance(*ctx, options));
    QUINTESS_TRY(selectDevice(*ctx, options));
    QUINTESS_TRY(createDevice(*ctx, options));
    return ctx;
}

Result<std::vector<VulkanDeviceInfo>> listVulkanDevices() {
    VulkanContext ctx; // instance only
    QUINTESS_TRY(createInstance(ctx, {}));
    Result<std::vector<VkPhysicalDevice>> devices = physicalDevices(ctx.instance);
    if (!devices) return devices.error();
    std::vector<VulkanDeviceInfo> infos;
    for (uint32_t i = 0; i < devices->size(); ++i) infos.push_back(queryDevice((*devices)[i], i));
    return infos;
}

} // namespace quintess
