// Internal: functions shared between the files of host/src/vk (one concern per file).
#pragma once

#include <string>
#include <string_view>

#include "quintess/vulkan_context.h"

namespace quintess::detail {

// debug_messenger.cpp
/// Create-info whose callback records validation-layer warnings and errors into `ctx`.
VkDebugUtilsMessengerCreateInfoEXT debugMessengerCreateInfo(VulkanContext* ctx);
Status createDebugMessenger(VulkanContext& ctx);
void destroyDebugMessenger(VulkanContext& ctx);

// buffers.cpp
/// "6720000 bytes (6.41 MiB)"; plain "N bytes" below 1 KiB.
std::string byteCount(VkDeviceSize bytes);
/// Error unless `bytes` fit in one storage-buffer binding (maxStorageBufferRange): quintess binds
/// its storage buffers whole, and a larger range is invalid usage. The error names `what`.
Status checkStorageBufferRange(const VulkanContext& ctx, VkDeviceSize bytes, std::string_view what);

// targets.cpp
/// A 2D image (one mip level, one layer, optimal tiling) in device-local memory, and a view of
/// `aspect`. The allocation error names `what`. On failure the caller destroys what was made.
Status createImage(VulkanContext& ctx, VkFormat format, VkExtent2D extent, VkSampleCountFlagBits samples,
                   VkImageUsageFlags usage, VkImageAspectFlags aspect, VkImage& image,
                   VkDeviceMemory& memory, VkImageView& view, const std::string& what);
/// One image layout transition (mip 0, layer 0).
void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from,
                  VkImageLayout to, VkPipelineStageFlags srcStage, VkAccessFlags srcAccess,
                  VkPipelineStageFlags dstStage, VkAccessFlags dstAccess);

} // namespace quintess::detail
