// Internal: functions shared between the files of host/src/vk (one concern per file).
#pragma once

#include "quintess/vulkan_context.h"

namespace quintess::detail {

// debug_messenger.cpp
/// Create-info whose callback records validation-layer warnings and errors into `ctx`.
VkDebugUtilsMessengerCreateInfoEXT debugMessengerCreateInfo(VulkanContext* ctx);
Status createDebugMessenger(VulkanContext& ctx);
void destroyDebugMessenger(VulkanContext& ctx);

} // namespace quintess::detail
