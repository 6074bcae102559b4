// quintess-viewer [INPUT] [--size WxH] [--yaw DEG --pitch DEG --distance D --fov DEG]
//   [--shading MODE] [--level N | --adaptive PIXELS] [--patches g1|pn|flat]
//   [--wireframe] [--control-net] [--mesh-edges] [--no-vsync] [--validation]
//   [--frames N] [--screenshot OUT.png] [--resize-to WxH] [--keys KEYS]
//
// An interactive window (GLFW + a Vulkan swapchain) showing a mesh (.obj/.off/.ply, as G1
// patches), a BB JSON grid or a patch file, given here or dropped on the window; keys and mouse
// in controls.h. The view options are `quintess render`'s, so `--frames N --screenshot OUT.png`
// (render N frames, write the last presented image, exit) reproduces a headless render.
//
// Exit status: 0 ok; 2 bad arguments or input, no display, no presentable surface, a Vulkan
// failure; 3 the validation layer reported a warning or error (--validation or
// QUINTESS_VALIDATION=1). Teardown: device idle, then everything destroyed in reverse order.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "camera.h"
#include "controls.h"
#include "frame_loop.h"
#include "load_patches.h"
#include "quintess/image.h"
#include "quintess/render.h"
#include "quintess/vulkan_context.h"
#include "scene.h"
#include "swapchain.h"
#include "window.h"

namespace {

using Clock = std::chrono::steady_clock;

struct Args {
    std::string input, size = "800x600", shading = "lit", patches = "g1", screenshot, resizeTo, keys;
    double yaw = 30.0, pitch = 20.0, distance = 0.0, fov = 35.0;
    float level = 0.0f, adaptive = 8.0f;
    bool wireframe = false, controlNet = false, meshEdges = false, noVsync = false, validation = false;
    unsigned frames = 0;
};

int fail(const std::string& message) {
    std::fprintf(stderr, "quintess-viewer: %s\n", message.c_str());
    return 2;
}

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
}

/// Everything with a Vulkan handle, destroyed in reverse order of creation by shutdown().
struct App {
    viewer::Window window;
    std::unique_ptr<quintess::VulkanContext> ctx;
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    viewer::Swapchain swapchain;
    viewer::FrameLoop frames;
    viewer::Scene scene;
};

/// Returns the number of validation messages seen before the context went away.
size_t shutdown(App& app) {
    size_t issues = 0;
    if (app.ctx) {
        vkDeviceWaitIdle(app.ctx->device);
        app.scene.renderer.reset();
        viewer::destroyFrameLoop(*app.ctx, app.frames);
        viewer::destroySwapchain(*app.ctx, app.swapchain);
        if (app.surface) vkDestroySurfaceKHR(app.ctx->instance, app.surface, nullptr);
        app.surface = VK_NULL_HANDLE;
        issues = quintess::validationIssueCount(*app.ctx);
        if (issues) std::fprintf(stderr, "%s", quintess::validationReport(*app.ctx).c_str());
        app.ctx.reset(); // device idle, command pool, device, messenger, instance
    }
    viewer::destroyWindow(app.window);
    return issues;
}

bool parseSize(const std::string& text, unsigned& w, unsigned& h) {
    char tail = 0;
    return std::sscanf(text.c_str(), "%ux%u%c", &w, &h, &tail) == 2 && w > 0 && h > 0 && w <= 16384 && h <= 16384;
}

int run(const Args& a) {
    unsigned w = 0, h = 0, resizeW = 0, resizeH = 0;
    if (!parseSize(a.size, w, h))
        return fail("--size '" + a.size + "': expected WxH with 1 <= W, H <= 16384, e.g. 800x600");
    if (!a.resizeTo.empty() && !parseSize(a.resizeTo, resizeW, resizeH))
        return fail("--resize-to '" + a.resizeTo + "': expected WxH with 1 <= W, H <= 16384");
    const quintess::Result<quintess::RenderShading> shading = quintess::parseRenderShading(a.shading);
    if (!shading) return fail("--shading '" + a.shading + "': " + shading.error().message);
    if (!(a.fov > 0.0 && a.fov < 180.0)) return fail("--fov must be in (0, 180) degrees");
    if (!a.screenshot.empty() && quintess::tools::fileExtension(a.screenshot) != ".png")
        return fail("--screenshot '" + a.screenshot + "': the output must be a .png file");
    const unsigned frameLimit = a.frames > 0 ? a.frames : (a.screenshot.empty() ? 0u : 1u);

    viewer::ViewState view;
    view.shading = *shading;
    view.level = a.level;
    if (a.level > 0.0f) view.lastUniform = a.level;
    view.adaptivePixels = a.adaptive;
    view.wireframe = a.wireframe;
    view.controlNet = a.controlNet;
    view.meshEdges = a.meshEdges;
    viewer::OrbitCamera initialCamera;
    initialCamera.yawDegrees = a.yaw;
    initialCamera.pitchDegrees = a.pitch;
    initialCamera.distance = a.distance;
    initialCamera.fovDegrees = a.fov;
    viewer::OrbitCamera camera = initialCamera;

    App app;
    if (quintess::Status s = viewer::createWindow(app.window, int(w), int(h), "quintess-viewer"); !s)
        return fail(s.error().message);
    auto failAndShutdown = [&](const std::string& message) {
        shutdown(app);
        return fail(message);
    };

    quintess::VulkanContextOptions co;
    co.validation = a.validation;
    co.instanceExtensions = viewer::requiredInstanceExtensions();
    if (co.instanceExtensions.empty())
        return failAndShutdown("no presentable surface: GLFW lists no Vulkan instance extensions for this platform");
    co.deviceExtensions = {VK_KHR_SWAPCHAIN_EXTENSION_NAME};
    co.queueFamilyFilter = viewer::presentationSupport;
    quintess::Result<std::unique_ptr<quintess::VulkanContext>> ctx = quintess::createVulkanContext(co);
    if (!ctx) return failAndShutdown(ctx.error().message);
    app.ctx = std::move(*ctx);
    quintess::VulkanContext& vk = *app.ctx;
    quintess::Result<VkSurfaceKHR> surface = viewer::createSurface(app.window, vk.instance);
    if (!surface) return failAndShutdown(surface.error().message);
    app.surface = *surface;

    viewer::SwapchainOptions so;
    so.extent = viewer::framebufferExtent(app.window);
    so.vsync = !a.noVsync;
    so.needCopy = !a.screenshot.empty();
    if (quintess::Status s = viewer::createSwapchain(vk, app.surface, so, app.swapchain); !s)
        return failAndShutdown(s.error().message);
    if (quintess::Status s = viewer::createFrameLoop(vk, app.frames); !s) return failAndShutdown(s.error().message);
    std::printf("quintess-viewer: %s, swapchain %ux%u, %zu images, %s, format %d\n", vk.info.name.c_str(),
                app.swapchain.extent.width, app.swapchain.extent.height, app.swapchain.images.size(),
                viewer::presentModeName(app.swapchain.presentMode), int(app.swapchain.format));

    auto load = [&](const std::string& path) -> quintess::Status {
        vkDeviceWaitIdle(vk.device); // the old renderer's buffers may be in flight
        quintess::Status s = viewer::loadScene(vk, path, a.patches, app.swapchain.format, app.swapchain.depthFormat,
                                               app.scene);
        if (s)
            std::printf("loaded %s: %u %s patches (%.3f s build, %.3f s renderer)\n", path.c_str(),
                        app.scene.table.patchCount(), viewer::patchTypeName(app.scene.table.type),
                        app.scene.loadSeconds, app.scene.rendererSeconds);
        return s;
    };
    if (!a.input.empty())
        if (quintess::Status s = load(a.input); !s) return failAndShutdown(s.error().message);
    if (frameLimit == 0) std::printf("%s", viewer::helpText());
    // --keys: scripted key presses before the first frame (letters, digits, '+', '-').
    for (char c : a.keys) {
        int key = GLFW_KEY_UNKNOWN;
        if (c >= 'a' && c <= 'z') key = GLFW_KEY_A + (c - 'a');
        else if (c >= 'A' && c <= 'Z') key = GLFW_KEY_A + (c - 'A');
        else if (c >= '0' && c <= '9') key = GLFW_KEY_0 + (c - '0');
        else if (c == '+') key = GLFW_KEY_KP_ADD;
        else if (c == '-') key = GLFW_KEY_MINUS;
        else return failAndShutdown(std::string("--keys: no key for '") + c + "' (letters, digits, + and - only)");
        app.window.input.keys.push_back(key);
        app.window.input.keyMods.push_back(0);
    }

    VkFormat rendererFormat = app.swapchain.format;
    bool stale = false;
    unsigned frameCount = 0, recreations = 0;
    std::vector<double> frameMs;
    auto lastTitle = Clock::now() - std::chrono::seconds(1);
    auto lastFrame = Clock::now();
    quintess::Image shot;
    std::string title;
    while (!glfwWindowShouldClose(app.window.handle)) {
        glfwPollEvents();
        viewer::WindowInput& in = app.window.input;
        for (size_t i = 0; i < in.keys.size(); ++i) {
            switch (viewer::applyKey(view, in.keys[i], in.keyMods[i])) {
            case viewer::KeyAction::ResetView: camera = initialCamera; break;
            case viewer::KeyAction::Help: std::printf("%s", viewer::helpText()); break;
            case viewer::KeyAction::Quit: glfwSetWindowShouldClose(app.window.handle, GLFW_TRUE); break;
            default: break;
            }
        }
        in.keys.clear();
        in.keyMods.clear();
        if (in.dragX != 0.0 || in.dragY != 0.0) viewer::orbit(camera, in.dragX, in.dragY);
        if ((in.panX != 0.0 || in.panY != 0.0) && app.scene.renderer)
            viewer::pan(camera, app.scene.box, app.swapchain.extent, in.panX, in.panY);
        if (in.scroll != 0.0) viewer::zoom(camera, in.scroll);
        in.dragX = in.dragY = in.panX = in.panY = in.scroll = 0.0;
        for (const std::string& path : in.dropped) {
            if (quintess::Status s = load(path); !s) std::fprintf(stderr, "quintess-viewer: %s\n", s.error().message.c_str());
            else camera = initialCamera;
        }
        in.dropped.clear();

        if (stale || in.framebufferResized) {
            VkExtent2D extent = viewer::framebufferExtent(app.window);
            while ((extent.width == 0 || extent.height == 0) && !glfwWindowShouldClose(app.window.handle)) {
                glfwWaitEvents(); // minimized
                extent = viewer::framebufferExtent(app.window);
            }
            vkDeviceWaitIdle(vk.device);
            so.extent = extent;
            if (quintess::Status s = viewer::createSwapchain(vk, app.surface, so, app.swapchain); !s)
                return failAndShutdown("swapchain recreation: " + s.error().message);
            if (app.swapchain.format != rendererFormat && app.scene.renderer) {
                if (quintess::Status s = load(app.scene.path); !s) return failAndShutdown(s.error().message);
            }
            rendererFormat = app.swapchain.format;
            in.framebufferResized = false;
            stale = false;
            ++recreations;
            continue;
        }

        quintess::PatchDrawParams draw;
        draw.viewport = app.swapchain.extent;
        draw.level = view.level;
        draw.adaptivePixels = view.adaptivePixels;
        draw.shading = view.shading;
        draw.wireframe = view.wireframe;
        draw.controlNet = view.controlNet;
        draw.meshEdges = view.meshEdges;
        if (app.scene.renderer) draw.camera = viewer::cameraFor(camera, app.scene.box, app.swapchain.extent);
        const bool captureThis = !a.screenshot.empty() && frameCount + 1 == frameLimit;
        quintess::Result<viewer::FrameOutcome> outcome = viewer::drawFrame(
            vk, app.swapchain, app.frames, glm::vec3(1.0f),
            [&](VkCommandBuffer cmd) {
                if (app.scene.renderer) quintess::recordPatchDraw(*app.scene.renderer, cmd, draw);
            },
            captureThis ? &shot : nullptr);
        if (!outcome) return failAndShutdown(outcome.error().message);
        stale = *outcome == viewer::FrameOutcome::SwapchainStale;
        ++frameCount;
        // --resize-to: after the first frame, as a user dragging the window border would.
        if (frameCount == 1 && resizeW) glfwSetWindowSize(app.window.handle, int(resizeW), int(resizeH));

        const auto now = Clock::now();
        frameMs.push_back(std::chrono::duration<double, std::milli>(now - lastFrame).count());
        lastFrame = now;
        if (now - lastTitle > std::chrono::milliseconds(250)) {
            const size_t recent = std::min<size_t>(frameMs.size(), 30);
            double sum = 0.0;
            for (size_t i = frameMs.size() - recent; i < frameMs.size(); ++i) sum += frameMs[i];
            std::string mapRange;
            if (app.scene.renderer && (view.shading == quintess::RenderShading::MeanCurvature ||
                                       view.shading == quintess::RenderShading::GaussianCurvature)) {
                double lo = 0.0, hi = 0.0;
                quintess::autoCurvatureRange(*app.scene.renderer, view.shading, &lo, &hi);
                char text[96];
                std::snprintf(text, sizeof text, "%s %.3g .. %.3g",
                              view.shading == quintess::RenderShading::MeanCurvature ? "H" : "K", lo, hi);
                mapRange = text;
            } else if (view.shading == quintess::RenderShading::G1Error) {
                char text[96];
                std::snprintf(text, sizeof text, "normal jump 1e%g .. 1e%g rad", quintess::kG1ErrorLog10Min,
                              quintess::kG1ErrorLog10Max);
                mapRange = text;
            }
            title = viewer::windowTitle(app.scene.path, app.scene.table.patchCount(),
                                        viewer::patchTypeName(app.scene.table.type), view, sum / double(recent),
                                        mapRange);
            glfwSetWindowTitle(app.window.handle, title.c_str());
            lastTitle = now;
        }
        if (frameLimit && frameCount >= frameLimit) break;
    }

    if (!frameMs.empty()) {
        // The first frame includes the first draw's shader work; report it apart.
        std::vector<double> rest(frameMs.begin() + 1, frameMs.end());
        std::printf("%u frames: first %.2f ms, then median %.2f ms (%s); swapchain %ux%u, recreated %u times\n",
                    frameCount, frameMs.front(), median(rest), viewer::presentModeName(app.swapchain.presentMode),
                    app.swapchain.extent.width, app.swapchain.extent.height, recreations);
    }
    std::printf("title: %s\n", title.c_str());
    const size_t issues = shutdown(app);
    if (issues) {
        std::fprintf(stderr, "quintess-viewer: the Vulkan validation layer reported %zu problem(s)%s\n", issues,
                     a.screenshot.empty() ? "" : " (no screenshot written)");
        return 3;
    }
    if (!a.screenshot.empty()) {
        if (shot.rgba.empty()) return fail("--screenshot: the window closed before frame " + std::to_string(frameLimit));
        if (quintess::Status s = quintess::writePng(shot, a.screenshot); !s) return fail(s.error().message);
        std::printf("screenshot %s: %ux%u\n", a.screenshot.c_str(), shot.width, shot.height);
    }
    std::printf("quintess-viewer: clean shutdown\n");
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    Args a;
    CLI::App app{"quintess-viewer: G1 quintic / PN / BB spline patches in a window (Vulkan tessellation)"};
    app.add_option("INPUT", a.input, "Mesh (.obj/.off/.ply, as G1 patches), BB JSON grid (.json) or patch file");
    app.add_option("--size", a.size, "Window size WxH")->capture_default_str();
    app.add_option("--yaw", a.yaw, "Camera yaw about +y in degrees")->capture_default_str();
    app.add_option("--pitch", a.pitch, "Camera pitch in degrees")->capture_default_str();
    app.add_option("--distance", a.distance, "Eye distance from the bounding-box centre (default: auto-framed)");
    app.add_option("--fov", a.fov, "Vertical field of view in degrees")->capture_default_str();
    app.add_option("--shading", a.shading,
                   "lit|normals|zebra|isophotes|mean-curvature|gaussian-curvature|g1-error|patch-id")
        ->capture_default_str();
    CLI::Option* level = app.add_option("--level", a.level, "Uniform tessellation level (1-64)")->check(CLI::Range(1.0f, 64.0f));
    CLI::Option* adaptive = app.add_option("--adaptive", a.adaptive, "Adaptive tessellation: segment length in pixels (default 8)")
                                ->check(CLI::PositiveNumber);
    level->excludes(adaptive);
    app.add_option("--patches", a.patches, "Mesh input: g1, pn or flat")
        ->check(CLI::IsMember({"g1", "pn", "flat"}))->capture_default_str();
    app.add_flag("--wireframe", a.wireframe, "Overlay the tessellation");
    app.add_flag("--control-net", a.controlNet, "Overlay the control nets");
    app.add_flag("--mesh-edges", a.meshEdges, "Overlay the patch boundaries");
    app.add_flag("--no-vsync", a.noVsync, "MAILBOX or IMMEDIATE presentation when offered (default FIFO)");
    app.add_flag("--validation", a.validation, "Vulkan validation; any message fails with exit 3 (also QUINTESS_VALIDATION=1)");
    app.add_option("--frames", a.frames, "Render N frames, then exit (0: until the window is closed)");
    app.add_option("--screenshot", a.screenshot, "Write the last presented frame as PNG (with --frames N; default 1)");
    app.add_option("--keys", a.keys, "Key presses applied before the first frame, e.g. \"w3+\" (see the help)");
    app.add_option("--resize-to", a.resizeTo, "Resize the window to WxH after the first frame (swapchain recreation)");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 2;
    }
    return run(a);
}
