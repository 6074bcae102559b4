// Names of vk_context.h: tables generated once from vulkan_core.h (VkPhysicalDeviceFeatures
// members, VkResult).
#include <cstddef>
#include <cstdio>
#include <string>

#include "quintess/vk_context.h"

namespace quintess {
namespace {
struct FeatureName { const char* name; size_t offset; };
constexpr FeatureName kFeatureNames[] = {
    {"robustBufferAccess", offsetof(VkPhysicalDeviceFeatures, robustBufferAccess)},
    {"fullDrawIndexUint32", offsetof(VkPhysicalDeviceFeatures, fullDrawIndexUint32)},
    {"imageCubeArray", offsetof(VkPhysicalDeviceFeatures, imageCubeArray)},
    {"independentBlend", offsetof(VkPhysicalDeviceFeatures, independentBlend)},
    {"geometryShader", offsetof(VkPhysicalDeviceFeatures, geometryShader)},
    {"tessellationShader", offsetof(VkPhysicalDeviceFeatures, tessellationShader)},
    {"sampleRateShading", offsetof(VkPhysicalDeviceFeatures, sampleRateShading)},
    {"dualSrcBlend", offsetof(VkPhysicalDeviceFeatures, dualSrcBlend)},
    {"logicOp", offsetof(VkPhysicalDeviceFeatures, logicOp)},
    {"multiDrawIndirect", offsetof(VkPhysicalDeviceFeatures, multiDrawIndirect)},
    {"drawIndirectFirstInstance", offsetof(VkPhysicalDeviceFeatures, drawIndirectFirstInstance)},
    {"depthClamp", offsetof(VkPhysicalDeviceFeatures, depthClamp)},
    {"depthBiasClamp", offsetof(VkPhysicalDeviceFeatures, depthBiasClamp)},
    {"fillModeNonSolid", offsetof(VkPhysicalDeviceFeatures, fillModeNonSolid)},
    {"depthBounds", offsetof(VkPhysicalDeviceFeatures, depthBounds)},
    {"wideLines", offsetof(VkPhysicalDeviceFeatures, wideLines)},
    {"largePoints", offsetof(VkPhysicalDeviceFeatures, largePoints)},
    {"alphaToOne", offsetof(VkPhysicalDeviceFeatures, alphaToOne)},
    {"multiViewport", offsetof(VkPhysicalDeviceFeatures, multiViewport)},
    {"samplerAnisotropy", offsetof(VkPhysicalDeviceFeatures, samplerAnisotropy)},
    {"textureCompressionETC2", offsetof(VkPhysicalDeviceFeatures, textureCompressionETC2)},
    {"textureCompressionASTC_LDR", offsetof(VkPhysicalDeviceFeatures, textureCompressionASTC_LDR)},
    {"textureCompressionBC", offsetof(VkPhysicalDeviceFeatures, textureCompressionBC)},
    {"occlusionQueryPrecise", offsetof(VkPhysicalDeviceFeatures, occlusionQueryPrecise)},
    {"pipelineStatisticsQuery", offsetof(VkPhysicalDeviceFeatures, pipelineStatisticsQuery)},
    {"vertexPipelineStoresAndAtomics", offsetof(VkPhysicalDeviceFeatures, vertexPipelineStoresAndAtomics)},
    {"fragmentStoresAndAtomics", offsetof(VkPhysicalDeviceFeatures, fragmentStoresAndAtomics)},
    {"shaderTessellationAndGeometryPointSize", offsetof(VkPhysicalDeviceFeatures, shaderTessellationAndGeometryPointSize)},
    {"shaderImageGatherExtended", offsetof(VkPhysicalDeviceFeatures, shaderImageGatherExtended)},
    {"shaderStorageImageExtendedFormats", offsetof(VkPhysicalDeviceFeatures, shaderStorageImageExtendedFormats)},
    {"shaderStorageImageMultisample", offsetof(VkPhysicalDeviceFeatures, shaderStorageImageMultisample)},
    {"shaderStorageImageReadWithoutFormat", offsetof(VkPhysicalDeviceFeatures, shaderStorageImageReadWithoutFormat)},
    {"shaderStorageImageWriteWithoutFormat", offsetof(VkPhysicalDeviceFeatures, shaderStorageImageWriteWithoutFormat)},
    {"shaderUniformBufferArrayDynamicIndexing", offsetof(VkPhysicalDeviceFeatures, shaderUniformBufferArrayDynamicIndexing)},
    {"shaderSampledImageArrayDynamicIndexing", offsetof(VkPhysicalDeviceFeatures, shaderSampledImageArrayDynamicIndexing)},
    {"shaderStorageBufferArrayDynamicIndexing", offsetof(VkPhysicalDeviceFeatures, shaderStorageBufferArrayDynamicIndexing)},
    {"shaderStorageImageArrayDynamicIndexing", offsetof(VkPhysicalDeviceFeatures, shaderStorageImageArrayDynamicIndexing)},
    {"shaderClipDistance", offsetof(VkPhysicalDeviceFeatures, shaderClipDistance)},
    {"shaderCullDistance", offsetof(VkPhysicalDeviceFeatures, shaderCullDistance)},
    {"shaderFloat64", offsetof(VkPhysicalDeviceFeatures, shaderFloat64)},
    {"shaderInt64", offsetof(VkPhysicalDeviceFeatures, shaderInt64)},
    {"shaderInt16", offsetof(VkPhysicalDeviceFeatures, shaderInt16)},
    {"shaderResourceResidency", offsetof(VkPhysicalDeviceFeatures, shaderResourceResidency)},
    {"shaderResourceMinLod", offsetof(VkPhysicalDeviceFeatures, shaderResourceMinLod)},
    {"sparseBinding", offsetof(VkPhysicalDeviceFeatures, sparseBinding)},
    {"sparseResidencyBuffer", offsetof(VkPhysicalDeviceFeatures, sparseResidencyBuffer)},
    {"sparseResidencyImage2D", offsetof(VkPhysicalDeviceFeatures, sparseResidencyImage2D)},
    {"sparseResidencyImage3D", offsetof(VkPhysicalDeviceFeatures, sparseResidencyImage3D)},
    {"sparseResidency2Samples", offsetof(VkPhysicalDeviceFeatures, sparseResidency2Samples)},
    {"sparseResidency4Samples", offsetof(VkPhysicalDeviceFeatures, sparseResidency4Samples)},
    {"sparseResidency8Samples", offsetof(VkPhysicalDeviceFeatures, sparseResidency8Samples)},
    {"sparseResidency16Samples", offsetof(VkPhysicalDeviceFeatures, sparseResidency16Samples)},
    {"sparseResidencyAliased", offsetof(VkPhysicalDeviceFeatures, sparseResidencyAliased)},
    {"variableMultisampleRate", offsetof(VkPhysicalDeviceFeatures, variableMultisampleRate)},
    {"inheritedQueries", offsetof(VkPhysicalDeviceFeatures, inheritedQueries)},
};
} // namespace

const char* vkResultName(VkResult result) {
    switch (result) {
    case VK_SUCCESS: return "VK_SUCCESS";
    case VK_NOT_READY: return "VK_NOT_READY";
    case VK_TIMEOUT: return "VK_TIMEOUT";
    case VK_EVENT_SET: return "VK_EVENT_SET";
    case VK_EVENT_RESET: return "VK_EVENT_RESET";
    case VK_INCOMPLETE: return "VK_INCOMPLETE";
    case VK_ERROR_OUT_OF_HOST_MEMORY: return "VK_ERROR_OUT_OF_HOST_MEMORY";
    case VK_ERROR_OUT_OF_DEVICE_MEMORY: return "VK_ERROR_OUT_OF_DEVICE_MEMORY";
    case VK_ERROR_INITIALIZATION_FAILED: return "VK_ERROR_INITIALIZATION_FAILED";
    case VK_ERROR_DEVICE_LOST: return "VK_ERROR_DEVICE_LOST";
    case VK_ERROR_MEMORY_MAP_FAILED: return "VK_ERROR_MEMORY_MAP_FAILED";
    case VK_ERROR_LAYER_NOT_PRESENT: return "VK_ERROR_LAYER_NOT_PRESENT";
    case VK_ERROR_EXTENSION_NOT_PRESENT: return "VK_ERROR_EXTENSION_NOT_PRESENT";
    case VK_ERROR_FEATURE_NOT_PRESENT: return "VK_ERROR_FEATURE_NOT_PRESENT";
    case VK_ERROR_INCOMPATIBLE_DRIVER: return "VK_ERROR_INCOMPATIBLE_DRIVER";
    case VK_ERROR_TOO_MANY_OBJECTS: return "VK_ERROR_TOO_MANY_OBJECTS";
    case VK_ERROR_FORMAT_NOT_SUPPORTED: return "VK_ERROR_FORMAT_NOT_SUPPORTED";
    case VK_ERROR_FRAGMENTED_POOL: return "VK_ERROR_FRAGMENTED_POOL";
    case VK_ERROR_UNKNOWN: return "VK_ERROR_UNKNOWN";
    case VK_ERROR_OUT_OF_POOL_MEMORY: return "VK_ERROR_OUT_OF_POOL_MEMORY";
    case VK_ERROR_INVALID_EXTERNAL_HANDLE: return "VK_ERROR_INVALID_EXTERNAL_HANDLE";
    case VK_ERROR_FRAGMENTATION: return "VK_ERROR_FRAGMENTATION";
    case VK_ERROR_INVALID_OPAQUE_CAPTURE_ADDRESS: return "VK_ERROR_INVALID_OPAQUE_CAPTURE_ADDRESS";
    case VK_PIPELINE_COMPILE_REQUIRED: return "VK_PIPELINE_COMPILE_REQUIRED";
    case VK_ERROR_SURFACE_LOST_KHR: return "VK_ERROR_SURFACE_LOST_KHR";
    case VK_SUBOPTIMAL_KHR: return "VK_SUBOPTIMAL_KHR";
    case VK_ERROR_OUT_OF_DATE_KHR: return "VK_ERROR_OUT_OF_DATE_KHR";
    case VK_ERROR_VALIDATION_FAILED_EXT: return "VK_ERROR_VALIDATION_FAILED_EXT";
    case VK_ERROR_INVALID_SHADER_NV: return "VK_ERROR_INVALID_SHADER_NV";
    default: break;
    }
    static thread_local char buf[32];
    std::snprintf(buf, sizeof(buf), "VkResult(%d)", int(result));
    return buf;
}

const VkBool32* findFeature(const VkPhysicalDeviceFeatures& features, const std::string& name) {
    for (const FeatureName& f : kFeatureNames)
        if (name == f.name)
            return reinterpret_cast<const VkBool32*>(reinterpret_cast<const char*>(&features) + f.offset);
    return nullptr;
}

VkBool32* findFeature(VkPhysicalDeviceFeatures& features, const std::string& name) {
    return const_cast<VkBool32*>(findFeature(static_cast<const VkPhysicalDeviceFeatures&>(features), name));
}

} // namespace quintess
