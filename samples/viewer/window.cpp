// See window.h.
#include "window.h"

#include <cstdio>
#include <cstdlib>
#include <string>

#include "quintess/vk_context.h"

namespace quintess::viewer {
namespace {

std::string g_lastGlfwError; // GLFW reports through a global callback

void onGlfwError(int code, const char* description) {
    char codeText[32];
    std::snprintf(codeText, sizeof codeText, " (GLFW error 0x%x)", unsigned(code));
    g_lastGlfwError = std::string(description ? description : "") + codeText;
}

WindowInput& inputOf(GLFWwindow* w) { return static_cast<Window*>(glfwGetWindowUserPointer(w))->input; }

void onKey(GLFWwindow* w, int key, int, int action, int mods) {
    if (action == GLFW_PRESS || action == GLFW_REPEAT) {
        inputOf(w).keys.push_back(key);
        inputOf(w).keyMods.push_back(mods);
    }
}

void onCursor(GLFWwindow* w, double x, double y) {
    WindowInput& in = inputOf(w);
    if (in.haveLast) {
        const double dx = x - in.lastX, dy = y - in.lastY;
        const bool left = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
        const bool shift = glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
                           glfwGetKey(w, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
        const bool pan = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS ||
                         glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS || (left && shift);
        if (pan) {
            in.panX += dx;
            in.panY += dy;
        } else if (left) {
            in.dragX += dx;
            in.dragY += dy;
        }
    }
    in.lastX = x;
    in.lastY = y;
    in.haveLast = true;
}

void onScroll(GLFWwindow* w, double, double dy) { inputOf(w).scroll += dy; }

void onDrop(GLFWwindow* w, int count, const char** paths) {
    for (int i = 0; i < count; ++i) inputOf(w).dropped.emplace_back(paths[i]);
}

void onResize(GLFWwindow* w, int, int) { inputOf(w).framebufferResized = true; }

} // namespace

Status createWindow(Window& window, int width, int height, const std::string& title) {
    glfwSetErrorCallback(onGlfwError);
    if (!glfwInit()) {
        const char* display = std::getenv("DISPLAY");
        std::string why = "cannot open a window: glfwInit failed: " + g_lastGlfwError;
        if (!display || !*display)
            why += ". There is no display (DISPLAY is unset): run on a desktop or under `xvfb-run -a`; "
                   "for images without a window use `quintess render`";
        return Error{why};
    }
    if (!glfwVulkanSupported()) {
        glfwTerminate();
        return Error{"cannot open a window: GLFW found no Vulkan loader: " + g_lastGlfwError};
    }
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    window.handle = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (!window.handle) {
        glfwTerminate();
        return Error{"cannot open a window: glfwCreateWindow failed: " + g_lastGlfwError};
    }
    glfwSetWindowUserPointer(window.handle, &window);
    glfwSetKeyCallback(window.handle, onKey);
    glfwSetCursorPosCallback(window.handle, onCursor);
    glfwSetScrollCallback(window.handle, onScroll);
    glfwSetDropCallback(window.handle, onDrop);
    glfwSetFramebufferSizeCallback(window.handle, onResize);
    return {};
}

void destroyWindow(Window& window) {
    if (window.handle) {
        glfwDestroyWindow(window.handle);
        window.handle = nullptr;
        glfwTerminate();
    }
}

std::vector<std::string> requiredInstanceExtensions() {
    uint32_t n = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&n);
    std::vector<std::string> out;
    for (uint32_t i = 0; names && i < n; ++i) out.emplace_back(names[i]);
    return out;
}

bool presentationSupport(VkInstance instance, VkPhysicalDevice device, uint32_t family) {
    return glfwGetPhysicalDevicePresentationSupport(instance, device, family) == GLFW_TRUE;
}

Result<VkSurfaceKHR> createSurface(Window& window, VkInstance instance) {
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    const VkResult r = glfwCreateWindowSurface(instance, window.handle, nullptr, &surface);
    if (r != VK_SUCCESS)
        return Error{std::string("no presentable surface: glfwCreateWindowSurface returned ") +
                               vkResultName(r) + ": " + g_lastGlfwError};
    return surface;
}

VkExtent2D framebufferExtent(const Window& window) {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window.handle, &w, &h);
    return {uint32_t(w > 0 ? w : 0), uint32_t(h > 0 ? h : 0)};
}

} // namespace quintess::viewer
