// Validation (vk_context.h): the debug messenger records what the validation layer reports, so
// that tests can assert there is nothing.
//
// Created with vkCreateDebugUtilsMessengerEXT: a messenger chained only into
// VkInstanceCreateInfo::pNext covers instance creation and destruction, nothing else
// (docs/LAVAPIPE.md). Only the validation layer's warnings and errors count: the loader reports
// through the same callback (pMessageIdName "Loader Message"), e.g. its WARNING when layers are
// enabled by VK_INSTANCE_LAYERS, and that is no defect of ours.
#include <cstdio>
#include <cstring>

#include "quintess/vk_context.h"
#include "vk_internal.h"

namespace quintess::vk {
namespace {

VKAPI_ATTR VkBool32 VKAPI_CALL onDebugMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                              VkDebugUtilsMessageTypeFlagsEXT types,
                                              const VkDebugUtilsMessengerCallbackDataEXT* data,
                                              void* user) {
    if (severity < VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) return VK_FALSE;
    const char* id = data && data->pMessageIdName ? data->pMessageIdName : "";
    const char* text = data && data->pMessage ? data->pMessage : "";
    const bool fromLoader = std::strncmp(id, "Loader", 6) == 0 || std::strncmp(text, "loader", 6) == 0;
    const bool fromValidation =
        (types & (VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                  VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT)) != 0;
    if (fromLoader || !fromValidation) return VK_FALSE;
    auto* state = static_cast<VulkanContextState*>(user);
    const ValidationMessage message{severity, id, text};
    {
        std::lock_guard<std::mutex> lock(state->validationMutex);
        state->validationMessages.push_back(message);
    }
    if (state->onValidationMessage) state->onValidationMessage(message);
    return VK_FALSE; // never abort the call: the test decides
}

} // namespace

VkDebugUtilsMessengerCreateInfoEXT debugMessengerCreateInfo(VulkanContext* ctx) {
    VkDebugUtilsMessengerCreateInfoEXT info = vkStruct<VkDebugUtilsMessengerCreateInfoEXT>(VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT);
    info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                           VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    info.pfnUserCallback = onDebugMessage;
    info.pUserData = ctx->state.get();
    return info;
}

Status createDebugMessenger(VulkanContext& ctx) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(ctx.instance, "vkCreateDebugUtilsMessengerEXT"));
    if (!create) return Error{"validation: vkCreateDebugUtilsMessengerEXT is not available"};
    const VkDebugUtilsMessengerCreateInfoEXT info = debugMessengerCreateInfo(&ctx);
    QUINTESS_VK_CHECK(create(ctx.instance, &info, nullptr, &ctx.messenger));
    return {};
}

void destroyDebugMessenger(VulkanContext& ctx) {
    if (!ctx.messenger) return;
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(ctx.instance, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy) destroy(ctx.instance, ctx.messenger, nullptr);
    ctx.messenger = VK_NULL_HANDLE;
}

} // namespace quintess::vk

namespace quintess {

size_t validationIssueCount(VulkanContext& ctx) {
    std::lock_guard<std::mutex> lock(ctx.state->validationMutex);
    return ctx.state->validationMessages.size();
}

std::string validationReport(VulkanContext& ctx) {
    std::lock_guard<std::mutex> lock(ctx.state->validationMutex);
    std::string out;
    for (const ValidationMessage& m : ctx.state->validationMessages) {
        out += m.severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT ? "error " : "warning ";
        out += m.id + ": " + m.text + "\n";
    }
    return out;
}

void clearValidationMessages(VulkanContext& ctx) {
    std::lock_guard<std::mutex> lock(ctx.state->validationMutex);
    ctx.state->validationMessages.clear();
}

} // namespace quintess
