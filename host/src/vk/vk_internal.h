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

} // namespace quintess::detail
