// The viewer's VK_CHECK (stays on in release; returns an Error naming the VkResult, the call,
// file and line from a function returning quintess::Status or Result<T>) and small helpers.
#pragma once

#include <string>

#include <vulkan/vulkan.h>

#include "quintess/status.h"
#include "quintess/vulkan_context.h"

namespace viewer {

inline quintess::Error vkError(VkResult result, const char* expr, const char* file, int line) {
    std::string f = file;
    if (const size_t slash = f.find_last_of('/'); slash != std::string::npos) f = f.substr(slash + 1);
    return quintess::Error{std::string(quintess::vkResultName(result)) + " from " + expr + " (" + f + ":" +
                           std::to_string(line) + ")"};
}

/// A zeroed Vulkan struct with its sType set.
template <class T>
T vkStruct(VkStructureType type) {
    T value{};
    value.sType = type;
    return value;
}

/// One image layout transition of a single-mip, single-layer image.
void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from,
                  VkImageLayout to, VkPipelineStageFlags srcStage, VkAccessFlags srcAccess,
                  VkPipelineStageFlags dstStage, VkAccessFlags dstAccess);

} // namespace viewer

#define VIEWER_VK_CHECK(expr)                                                                      \
    do {                                                                                           \
        const VkResult viewer_result_ = (expr);                                                    \
        if (viewer_result_ != VK_SUCCESS)                                                          \
            return ::viewer::vkError(viewer_result_, #expr, __FILE__, __LINE__);                   \
    } while (0)
