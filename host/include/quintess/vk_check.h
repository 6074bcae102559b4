// quintess — error helpers for code that calls Vulkan: QUINTESS_VK_CHECK turns a failed call into an
// Error value, QUINTESS_TRY passes a failed Status or Result on, vkStruct makes a zeroed create-info.
// They stay on in release builds; nothing asserts or exits.
#pragma once

#include <string>

#include <vulkan/vulkan.h>

#include "quintess/status.h"
#include "quintess/vk_context.h"

namespace quintess {

/// "VK_ERROR_DEVICE_LOST from vkQueueSubmit(...) (file.cpp:42)": what QUINTESS_VK_CHECK returns;
/// `file` is shortened to its last path component.
inline Error vkError(VkResult result, const char* expr, const char* file, int line) {
    std::string f = file;
    if (const size_t slash = f.find_last_of('/'); slash != std::string::npos) f = f.substr(slash + 1);
    return Error{std::string(vkResultName(result)) + " from " + expr + " (" + f + ":" + std::to_string(line) + ")"};
}

/// A zeroed Vulkan struct with its sType set (`T x{sType}` trips -Wmissing-field-initializers).
template <class T>
T vkStruct(VkStructureType type) {
    T value{};
    value.sType = type;
    return value;
}

} // namespace quintess

/// Returns vkError(...) from the enclosing function (which returns Status or Result<T>) when
/// `expr` is not VK_SUCCESS.
#define QUINTESS_VK_CHECK(expr)                                                                          \
    do {                                                                                           \
        const VkResult qt_vk_result_ = (expr);                                                     \
        if (qt_vk_result_ != VK_SUCCESS)                                                           \
            return ::quintess::vkError(qt_vk_result_, #expr, __FILE__, __LINE__);                 \
    } while (0)

/// Returns the error of a failed Status or Result from the enclosing function.
#define QUINTESS_TRY(expr)                                                                               \
    do {                                                                                           \
        auto&& qt_try_ = (expr);                                                                   \
        if (!qt_try_.ok()) return qt_try_.error();                                                 \
    } while (0)
