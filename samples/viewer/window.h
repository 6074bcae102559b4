// The window: GLFW (X11 under xvfb-run on this machine), its Vulkan surface, and the input the
// callbacks collect for the frame loop (keys, mouse drags, wheel, dropped files, resizes).
//
// GLFW 3.3 has no null platform: without a display glfwInit fails, and createWindow returns an
// Error saying so (never a crash).
#pragma once

#include <string>
#include <vector>

#include <vulkan/vulkan.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "quintess/status.h"

namespace quintess::viewer {

/// What the callbacks saw since the frame loop last drained it.
struct WindowInput {
    std::vector<int> keys;              ///< GLFW_KEY_* pressed (and repeated)
    std::vector<int> keyMods;           ///< GLFW_MOD_* of each entry of `keys`
    std::vector<std::string> dropped;   ///< paths dropped on the window
    double dragX = 0, dragY = 0;        ///< cursor motion (pixels) with the left button held
    double panX = 0, panY = 0;          ///< ... with the right or middle button, or shift + left
    double scroll = 0;                  ///< wheel steps (+: away from the user)
    bool framebufferResized = false;
    // Cursor tracking (callbacks' state).
    double lastX = 0, lastY = 0;
    bool haveLast = false;
};

struct Window {
    GLFWwindow* handle = nullptr;
    WindowInput input;
};

/// glfwInit + a non-OpenGL, resizable window of the given size. Errors: no display, no Vulkan
/// loader support in GLFW, window creation failed (each with GLFW's own description).
Status createWindow(Window& window, int width, int height, const std::string& title);
/// Destroys the window and terminates GLFW (after the surface is gone).
void destroyWindow(Window& window);

/// Instance extensions GLFW needs for a surface on this platform (VK_KHR_surface + xcb/xlib).
std::vector<std::string> requiredInstanceExtensions();
/// Whether `family` of `device` can present to this platform's windows (no surface needed).
bool presentationSupport(VkInstance instance, VkPhysicalDevice device, uint32_t family);

Result<VkSurfaceKHR> createSurface(Window& window, VkInstance instance);

/// Framebuffer size in pixels (0 x 0 while minimized).
VkExtent2D framebufferExtent(const Window& window);

} // namespace quintess::viewer
