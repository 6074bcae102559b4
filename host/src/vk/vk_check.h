// Internal: VK_CHECK for quintess. Stays on in release builds; a failing call returns an Error
// naming the VkResult, the expression, file and line from the enclosing function (which must
// return Status or Result<T>). Never asserts, never exits.
#pragma once

#include <string>

#include "quintess/status.h"
#include "quintess/vulkan_context.h"

namespace quintess::detail {

inline Error vkError(VkResult result, const char* expr, const char* file, int line) {
    std::string f = file;
    const size_t slash = f.find_last_of('/');
    if (slash != std::string::npos) f = f.substr(slash + 1);
    return Error{std::string(vkResultName(result)) + " from " + expr + " (" + f + ":" +
                 std::to_string(line) + ")"};
}

/// A zeroed Vulkan struct with its sType set (`T x{sType}` trips -Wmissing-field-initializers).
template <class T>
T vkStruct(VkStructureType type) {
    T value{};
    value.sType = type;
    return value;
}

} // namespace quintess::detail

#define QT_VK_CHECK(expr)                                                                          \
    do {                                                                                           \
        const VkResult qt_vk_result_ = (expr);                                                     \
        if (qt_vk_result_ != VK_SUCCESS)                                                           \
            return ::quintess::detail::vkError(qt_vk_result_, #expr, __FILE__, __LINE__);         \
    } while (0)

/// Propagates a failed Status / Result from the enclosing function.
#define QT_TRY(expr)                                                                               \
    do {                                                                                           \
        auto&& qt_try_ = (expr);                                                                   \
        if (!qt_try_.ok()) return qt_try_.error();                                                 \
    } while (0)
