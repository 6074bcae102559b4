// quintess-viewer [INPUT] [--size WxH] [--yaw DEG --pitch DEG --distance D --fov DEG]
//   [--shading MODE] [--level N | --adaptive PIXELS] [--patches g1|pn|flat]
//   [--wireframe] [--control-net] [--mesh-edges] [--no-vsync] [--validation]
//   [--frames N] [--screenshot OUT.png] [--resize-to WxH] [--keys KEYS]
//   [--animate twist|wave [--pose-device vulkan|cpu]]
//
// An interactive window (GLFW + a Vulkan swapchain) showing a mesh (.obj/.off/.ply, as G1
// patches), a BB JSON grid or a patch file, given here or dropped on the window; keys and mouse
// in controls.h. The view options are `quintess render`'s, so `--frames N --screenshot OUT.png`
// (render N frames, write the last presented image, exit) reproduces a headless render.
// --animate moves a mesh every frame and rebuilds its patches (the local construction) on the
// GPU inside the frame's command buffer (animation.h); the title shows the construction time.
//
// Exit status: 0 ok; 2 bad arguments or input, no display, no presentable surface, a Vulkan
// failure; 3 the validation layer reported a warning or error (--validation or
// QUINTESS_VALIDATION=1). Teardown: device idle, then everything destroyed in reverse order.
#include <algorithm>
#include <chrono>
#include <functional>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "animation.h"
#include "camera.h"
#include "controls.h"
#include "frame_loop.h"
#include "quintess/image.h"
#include "quintess/load_patches.h"
#include "quintess/render.h"
#include "quintess/vk_check.h"
#include "quintess/vk_context.h"
#include "scene.h"
#include "swapchain.h"
#include "window.h"

namespace quintess::viewer {
namespace {

using Clock = std::chrono::steady_clock;

struct Args {
    std::string input, size = "800x600", shading = "lit", patches = "g1", screenshot, resizeTo, keys;
    std::string animate, poseDevice = "vulkan", texture, displace;
    double displaceScale = 0.0, displaceMid = 0.5;
    bool patchesGiven = false;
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

bool parseSize(const std::string& text, unsigned& w, unsigned& h) {
    char tail = 0;
    return std::sscanf(text.c_str(), "%ux%u%c", &w, &h, &tail) == 2 && w > 0 && h > 0 && w <= 16384 && h <= 16384;
}

// ---- arguments -----------------------------------------------------------------------------

/// The arguments, checked.
struct Settings {
    unsigned width = 0, height = 0;
    unsigned resizeWidth = 0, resizeHeight = 0; ///< --resize-to; 0: none
    unsigned frameLimit = 0;                    ///< 0: until the window is closed
    ViewState view;
    OrbitCamera initialCamera;
    std::optional<AnimateRequest> animate;
};

Result<Settings> checkArgs(const Args& a) {
    Settings s;
    if (!parseSize(a.size, s.width, s.height))
        return Error{"--size '" + a.size + "': expected WxH with 1 <= W, H <= 16384, e.g. 800x600"};
    if (!a.resizeTo.empty() && !parseSize(a.resizeTo, s.resizeWidth, s.resizeHeight))
        return Error{"--resize-to '" + a.resizeTo + "': expected WxH with 1 <= W, H <= 16384"};
    const Result<RenderShading> shading = parseRenderShading(a.shading);
    if (!shading) return Error{"--shading '" + a.shading + "': " + shading.error().message};
    if (!(a.fov > 0.0 && a.fov < 180.0)) return Error{"--fov must be in (0, 180) degrees"};
    if (!a.screenshot.empty() && fileExtension(a.screenshot) != ".png")
        return Error{"--screenshot '" + a.screenshot + "': the output must be a .png file"};
    if (!a.animate.empty()) {
        const Result<Motion> motion = parseMotion(a.animate);
        if (!motion) return Error{"--animate: " + motion.error().message};
        const Result<PoseDevice> device = parsePoseDevice(a.poseDevice);
        if (!device) return Error{"--pose-device: " + device.error().message};
        if (a.patchesGiven && a.patches != "local")
            return Error{"--animate rebuilds the local construction's patches: --patches '" + a.patches +
                         "' cannot be animated (leave it out or give local)"};
        s.animate = AnimateRequest{*motion, *device};
    }
    s.frameLimit = a.frames > 0 ? a.frames : (a.screenshot.empty() ? 0u : 1u);
    s.view.shading = *shading;
    if (!a.texture.empty()) {
        if (*shading != RenderShading::Lit && *shading != RenderShading::Texture)
            return Error{"--texture shades lit with the texture's colour; it does not combine with --shading " + a.shading};
        s.view.shading = RenderShading::Texture;
    }
    s.view.level = a.level;
    if (a.level > 0.0f) s.view.lastUniform = a.level;
    s.view.adaptivePixels = a.adaptive;
    s.view.wireframe = a.wireframe;
    s.view.controlNet = a.controlNet;
    s.view.meshEdges = a.meshEdges;
    s.initialCamera.yawDegrees = a.yaw;
    s.initialCamera.pitchDegrees = a.pitch;
    s.initialCamera.distance = a.distance;
    s.initialCamera.fovDegrees = a.fov;
    return s;
}

/// --keys: scripted key presses before the first frame (letters, digits, '+', '-').
Status queueKeys(const std::string& keys, WindowInput& in) {
    for (char c : keys) {
        int key = GLFW_KEY_UNKNOWN;
        if (c >= 'a' && c <= 'z') key = GLFW_KEY_A + (c - 'a');
        else if (c >= 'A' && c <= 'Z') key = GLFW_KEY_A + (c - 'A');
        else if (c >= '0' && c <= '9') key = GLFW_KEY_0 + (c - '0');
        else if (c == '+') key = GLFW_KEY_KP_ADD;
        else if (c == '-') key = GLFW_KEY_MINUS;
        else return Error{std::string("--keys: no key for '") + c + "' (letters, digits, + and - only)"};
        in.keys.push_back(key);
        in.keyMods.push_back(0);
    }
    return {};
}

// ---- window, device, swapchain -------------------------------------------------------------

/// Everything with a Vulkan handle, destroyed in reverse order of creation by shutdown().
struct App {
    Window window;
    std::unique_ptr<VulkanContext> ctx;
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    SwapchainOptions swapchainOptions;
    Swapchain swapchain;
    FrameLoop frames;
    Scene scene;
    std::optional<AnimateRequest> animate; ///< --animate: every mesh loaded is animated
    std::optional<Image> texture;          ///< --texture: the texture mode's image
    std::optional<Image> height;           ///< --displace: the height texture
    Displacement displacement;             ///< --displace, --displace-scale, --displace-mid
};

/// Returns the number of validation messages seen before the context went away.
size_t shutdown(App& app) {
    size_t issues = 0;
    if (app.ctx) {
        vkDeviceWaitIdle(app.ctx->device);
        app.scene.renderer.reset();
        app.scene.animation.reset();
        destroyFrameLoop(*app.ctx, app.frames);
        destroySwapchain(*app.ctx, app.swapchain);
        if (app.surface) vkDestroySurfaceKHR(app.ctx->instance, app.surface, nullptr);
        app.surface = VK_NULL_HANDLE;
        issues = validationIssueCount(*app.ctx);
        if (issues) std::fprintf(stderr, "%s", validationReport(*app.ctx).c_str());
        app.ctx.reset(); // device idle, command pool, device, messenger, instance
    }
    destroyWindow(app.window);
    return issues;
}

/// A context whose device can present to GLFW's windows, with the swapchain extension.
Status createPresentingContext(App& app, bool validation) {
    VulkanContextOptions co;
    co.validation = validation;
    co.instanceExtensions = requiredInstanceExtensions();
    if (co.instanceExtensions.empty())
        return Error{"no presentable surface: GLFW lists no Vulkan instance extensions for this platform"};
    co.deviceExtensions = {VK_KHR_SWAPCHAIN_EXTENSION_NAME};
    co.queueFamilyFilter = presentationSupport;
    Result<std::unique_ptr<VulkanContext>> ctx = createVulkanContext(co);
    if (!ctx) return ctx.error();
    app.ctx = std::move(*ctx);
    return {};
}

/// Surface, swapchain and the per-frame resources of the window.
Status createSwapchainAndFrames(App& app, const Args& a) {
    VulkanContext& vk = *app.ctx;
    Result<VkSurfaceKHR> surface = createSurface(app.window, vk.instance);
    if (!surface) return surface.error();
    app.surface = std::move(*surface);
    app.swapchainOptions.extent = framebufferExtent(app.window);
    app.swapchainOptions.vsync = !a.noVsync;
    app.swapchainOptions.needCopy = !a.screenshot.empty();
    QUINTESS_TRY(createSwapchain(vk, app.surface, app.swapchainOptions, app.swapchain));
    QUINTESS_TRY(createFrameLoop(vk, app.frames));
    std::printf("quintess-viewer: %s, swapchain %ux%u, %zu images, %s, format %d\n", vk.info.name.c_str(),
                app.swapchain.extent.width, app.swapchain.extent.height, app.swapchain.images.size(),
                presentModeName(app.swapchain.presentMode), int(app.swapchain.format));
    return {};
}

/// Loads `path` into the scene, for the swapchain's formats.
Status load(App& app, const std::string& path, const std::string& meshPatches) {
    vkDeviceWaitIdle(app.ctx->device); // the old renderer's buffers may be in flight
    QUINTESS_TRY(loadScene(*app.ctx, path, meshPatches, app.swapchain.format, app.swapchain.depthFormat, app.scene,
                     app.animate, app.texture ? &*app.texture : nullptr,
                     app.height ? &app.displacement : nullptr));
    std::printf("loaded %s: %u %s patches (%.3f s build, %.3f s renderer)\n", path.c_str(),
                app.scene.table.patchCount(), patchTypeName(app.scene.table.type), app.scene.loadSeconds,
                app.scene.rendererSeconds);
    return {};
}

/// After a resize or a stale swapchain: waits while the window is minimized, then recreates the
/// swapchain, and the renderer too if the swapchain's format changed.
Status recreateSwapchain(App& app, const std::string& meshPatches) {
    VkExtent2D extent = framebufferExtent(app.window);
    while ((extent.width == 0 || extent.height == 0) && !glfwWindowShouldClose(app.window.handle)) {
        glfwWaitEvents(); // minimized
        extent = framebufferExtent(app.window);
    }
    vkDeviceWaitIdle(app.ctx->device);
    const VkFormat rendererFormat = app.swapchain.format;
    app.swapchainOptions.extent = extent;
    if (Status s = createSwapchain(*app.ctx, app.surface, app.swapchainOptions, app.swapchain); !s)
        return Error{"swapchain recreation: " + s.error().message};
    if (app.swapchain.format != rendererFormat && app.scene.renderer) QUINTESS_TRY(load(app, app.scene.path, meshPatches));
    return {};
}

// ---- the frame loop ------------------------------------------------------------------------

/// What the loop keeps between frames.
struct LoopState {
    ViewState view;
    OrbitCamera camera;
    bool stale = false;
    unsigned frameCount = 0, recreations = 0;
    std::vector<double> frameMs;
    Clock::time_point lastTitle = Clock::now() - std::chrono::seconds(1);
    Clock::time_point lastFrame = Clock::now();
    std::string title;
    Image shot;
};

/// Keys, mouse and dropped files since the last frame.
void applyInput(App& app, const Settings& settings, const std::string& meshPatches, LoopState& loop) {
    WindowInput& in = app.window.input;
    for (size_t i = 0; i < in.keys.size(); ++i) {
        switch (applyKey(loop.view, in.keys[i], in.keyMods[i])) {
        case KeyAction::ResetView: loop.camera = settings.initialCamera; break;
        case KeyAction::Help: std::printf("%s", helpText()); break;
        case KeyAction::Quit: glfwSetWindowShouldClose(app.window.handle, GLFW_TRUE); break;
        default: break;
        }
    }
    in.keys.clear();
    in.keyMods.clear();
    if (in.dragX != 0.0 || in.dragY != 0.0) orbit(loop.camera, in.dragX, in.dragY);
    if ((in.panX != 0.0 || in.panY != 0.0) && app.scene.renderer)
        pan(loop.camera, app.scene.box, app.swapchain.extent, in.panX, in.panY);
    if (in.scroll != 0.0) zoom(loop.camera, in.scroll);
    in.dragX = in.dragY = in.panX = in.panY = in.scroll = 0.0;
    for (const std::string& path : in.dropped) {
        if (Status s = load(app, path, meshPatches); !s) std::fprintf(stderr, "quintess-viewer: %s\n", s.error().message.c_str());
        else loop.camera = settings.initialCamera;
    }
    in.dropped.clear();
}

PatchDrawParams drawParams(const App& app, const LoopState& loop) {
    PatchDrawParams draw;
    draw.viewport = app.swapchain.extent;
    draw.level = loop.view.level;
    draw.adaptivePixels = loop.view.adaptivePixels;
    draw.shading = loop.view.shading;
    draw.wireframe = loop.view.wireframe;
    draw.controlNet = loop.view.controlNet;
    draw.meshEdges = loop.view.meshEdges;
    if (app.scene.renderer) {
        draw.camera = cameraFor(loop.camera, app.scene.box, app.swapchain.extent);
        // Close up, adaptive edges go past level 64 (split patches) instead of coarsening.
        if (draw.level <= 0.0f) draw.maxLevel = patchDrawLevelNeeded(*app.scene.renderer, app.scene.table, draw);
    }
    return draw;
}

/// "H -0.2 .. 1.5" for the curvature modes, the heat map's range for g1-error, "" otherwise.
std::string mapRange(const Scene& scene, RenderShading shading) {
    char text[96];
    if (scene.renderer &&
        (shading == RenderShading::MeanCurvature || shading == RenderShading::GaussianCurvature)) {
        double lo = 0.0, hi = 0.0;
        autoCurvatureRange(*scene.renderer, shading, &lo, &hi);
        std::snprintf(text, sizeof text, "%s %.3g .. %.3g", shading == RenderShading::MeanCurvature ? "H" : "K", lo, hi);
        return text;
    }
    if (shading == RenderShading::G1Error) {
        std::snprintf(text, sizeof text, "normal jump 1e%g .. 1e%g rad", kG1ErrorLog10Min, kG1ErrorLog10Max);
        return text;
    }
    return "";
}

/// Records the frame time; every 250 ms the window title shows the mean of the last 30.
void updateTitle(App& app, LoopState& loop) {
    const auto now = Clock::now();
    loop.frameMs.push_back(std::chrono::duration<double, std::milli>(now - loop.lastFrame).count());
    loop.lastFrame = now;
    if (now - loop.lastTitle <= std::chrono::milliseconds(250)) return;
    const size_t recent = std::min<size_t>(loop.frameMs.size(), 30);
    double sum = 0.0;
    for (size_t i = loop.frameMs.size() - recent; i < loop.frameMs.size(); ++i) sum += loop.frameMs[i];
    loop.title = windowTitle(app.scene.path, app.scene.table.patchCount(), patchTypeName(app.scene.table.type),
                             loop.view, sum / double(recent), mapRange(app.scene, loop.view.shading));
    if (app.scene.animation) {
        const std::string construction = constructionText(*app.scene.animation);
        if (!construction.empty()) loop.title += " | " + construction;
    }
    glfwSetWindowTitle(app.window.handle, loop.title.c_str());
    loop.lastTitle = now;
}

/// Runs frames until the window closes or the frame limit is reached.
Status runFrames(App& app, const Args& a, const Settings& settings, LoopState& loop) {
    while (!glfwWindowShouldClose(app.window.handle)) {
        glfwPollEvents();
        applyInput(app, settings, a.patches, loop);
        if (loop.stale || app.window.input.framebufferResized) {
            QUINTESS_TRY(recreateSwapchain(app, a.patches));
            app.window.input.framebufferResized = false;
            loop.stale = false;
            ++loop.recreations;
            continue;
        }
        const PatchDrawParams draw = drawParams(app, loop);
        const bool capture = !a.screenshot.empty() && loop.frameCount + 1 == settings.frameLimit;
        // The slot drawFrame records into; its previous frame is done when the callback runs.
        const uint32_t slot = app.frames.current;
        std::function<Status(VkCommandBuffer)> construct;
        if (app.scene.animation && app.scene.renderer)
            construct = [&](VkCommandBuffer cmd) {
                return recordAnimationFrame(*app.scene.animation, slot, cmd, patchRendererTable(*app.scene.renderer));
            };
        Result<FrameOutcome> outcome = drawFrame(
            *app.ctx, app.swapchain, app.frames, glm::vec3(1.0f),
            [&](VkCommandBuffer cmd) {
                if (app.scene.renderer) recordPatchDraw(*app.scene.renderer, cmd, draw);
            },
            capture ? &loop.shot : nullptr, construct);
        if (!outcome) return outcome.error();
        loop.stale = *outcome == FrameOutcome::SwapchainStale;
        ++loop.frameCount;
        // --resize-to: after the first frame, as a user dragging the window border would.
        if (loop.frameCount == 1 && settings.resizeWidth)
            glfwSetWindowSize(app.window.handle, int(settings.resizeWidth), int(settings.resizeHeight));
        updateTitle(app, loop);
        if (settings.frameLimit && loop.frameCount >= settings.frameLimit) break;
    }
    return {};
}

void printFrameTimes(const App& app, const LoopState& loop) {
    if (!loop.frameMs.empty()) {
        // The first frame includes the first draw's shader work; report it apart.
        std::vector<double> rest(loop.frameMs.begin() + 1, loop.frameMs.end());
        std::printf("%u frames: first %.2f ms, then median %.2f ms (%s); swapchain %ux%u, recreated %u times\n",
                    loop.frameCount, loop.frameMs.front(), median(rest), presentModeName(app.swapchain.presentMode),
                    app.swapchain.extent.width, app.swapchain.extent.height, loop.recreations);
    }
    if (const Animation* anim = app.scene.animation.get()) {
        std::printf("animation: %u frames posed, last %s", anim->frame, constructionText(*anim).c_str());
        if (anim->device == PoseDevice::Cpu) std::printf(", %u folded corners", anim->foldedCorners);
        std::printf("\n");
    }
    std::printf("title: %s\n", loop.title.c_str());
}

// ---- top to bottom -------------------------------------------------------------------------

int run(const Args& a) {
    Result<Settings> settings = checkArgs(a);
    if (!settings) return fail(settings.error().message);

    App app;
    auto failAndShutdown = [&](const Error& e) {
        shutdown(app);
        return fail(e.message);
    };
    app.animate = settings->animate;
    if (!a.texture.empty()) {
        Result<Image> texture = readPng(a.texture);
        if (!texture) return fail("--texture: " + texture.error().message);
        app.texture = std::move(*texture);
    }
    if (!a.displace.empty()) {
        Result<Image> height = readPng(a.displace);
        if (!height) return fail("--displace: " + height.error().message);
        app.height = std::move(*height);
        app.displacement = {&*app.height, a.displaceScale, a.displaceMid};
    }
    if (settings->animate && a.input.empty()) return fail("--animate needs a mesh INPUT");
    if (Status s = createWindow(app.window, int(settings->width), int(settings->height), "quintess-viewer"); !s)
        return failAndShutdown(s.error());
    if (Status s = createPresentingContext(app, a.validation); !s) return failAndShutdown(s.error());
    if (Status s = createSwapchainAndFrames(app, a); !s) return failAndShutdown(s.error());
    if (!a.input.empty()) {
        if (Status s = load(app, a.input, a.patches); !s) return failAndShutdown(s.error());
        const RenderShading shading = settings->view.shading;
        if (Status s = checkShadingAttributes(app.scene.table, shading, app.texture.has_value()); !s)
            return failAndShutdown(Error{a.input + ": " + s.error().message});
    }
    if (settings->frameLimit == 0) std::printf("%s", helpText());
    if (Status s = queueKeys(a.keys, app.window.input); !s) return failAndShutdown(s.error());

    LoopState loop;
    loop.view = settings->view;
    loop.camera = settings->initialCamera;
    if (Status s = runFrames(app, a, *settings, loop); !s) return failAndShutdown(s.error());
    printFrameTimes(app, loop);

    if (const size_t issues = shutdown(app)) {
        std::fprintf(stderr, "quintess-viewer: the Vulkan validation layer reported %zu problem(s)%s\n", issues,
                     a.screenshot.empty() ? "" : " (no screenshot written)");
        return 3;
    }
    if (!a.screenshot.empty()) {
        if (loop.shot.rgba.empty())
            return fail("--screenshot: the window closed before frame " + std::to_string(settings->frameLimit));
        if (Status s = writePng(loop.shot, a.screenshot); !s) return fail(s.error().message);
        std::printf("screenshot %s: %ux%u\n", a.screenshot.c_str(), loop.shot.width, loop.shot.height);
    }
    std::printf("quintess-viewer: clean shutdown\n");
    return 0;
}

} // namespace
} // namespace quintess::viewer

int main(int argc, char** argv) {
    quintess::viewer::Args a;
    CLI::App app{"quintess-viewer: G1 quintic / PN / BB spline patches in a window (Vulkan tessellation)"};
    app.add_option("INPUT", a.input, "Mesh (.obj/.off/.ply, as G1 patches), BB JSON grid (.json) or patch file");
    app.add_option("--size", a.size, "Window size WxH")->capture_default_str();
    app.add_option("--yaw", a.yaw, "Camera yaw about +y in degrees")->capture_default_str();
    app.add_option("--pitch", a.pitch, "Camera pitch in degrees")->capture_default_str();
    app.add_option("--distance", a.distance, "Eye distance from the bounding-box centre (default: auto-framed)");
    app.add_option("--fov", a.fov, "Vertical field of view in degrees")->capture_default_str();
    app.add_option("--shading", a.shading,
                   "lit|normals|zebra|isophotes|mean-curvature|gaussian-curvature|g1-error|patch-id|uv|color|texture")
        ->capture_default_str();
    app.add_option("--texture", a.texture, "PNG shaded through the texture coordinates (attribute uv), lit");
    app.add_option("--displace", a.displace,
                   "Height PNG: the surface moves by (h(uv) - MID) * SCALE along its normal (attribute uv)");
    app.add_option("--displace-scale", a.displaceScale, "SCALE of --displace (world units)");
    app.add_option("--displace-mid", a.displaceMid, "MID of --displace: the height that does not move (default 0.5)");
    CLI::Option* level = app.add_option("--level", a.level, "Uniform tessellation level (1-1008; above 64 split patches)")->check(CLI::Range(1.0f, 1008.0f));
    CLI::Option* adaptive = app.add_option("--adaptive", a.adaptive, "Adaptive tessellation: segment length in pixels (default 8)")
                                ->check(CLI::PositiveNumber);
    level->excludes(adaptive);
    CLI::Option* patches = app.add_option("--patches", a.patches, "Mesh input: g1 (global construction), local (local construction), pn or flat")
        ->check(CLI::IsMember({"g1", "local", "pn", "flat"}))->capture_default_str();
    app.add_option("--animate", a.animate,
                   "Move the mesh every frame (twist|wave) and rebuild its patches (local construction) on the GPU")
        ->check(CLI::IsMember({"twist", "wave"}));
    app.add_option("--pose-device", a.poseDevice, "With --animate: build each pose on vulkan (compute pass) or cpu")
        ->check(CLI::IsMember({"vulkan", "cpu"}))->capture_default_str();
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
        a.patchesGiven = patches->count() > 0;
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 2;
    }
    return quintess::viewer::run(a);
}
