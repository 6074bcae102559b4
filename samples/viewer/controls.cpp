// See controls.h.
#include "controls.h"

#include <algorithm>
#include <cstdio>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace quintess::viewer {
namespace {

constexpr uint32_t kShadingCount = 8; // RenderShading::Lit .. PatchId

void setShading(ViewState& s, RenderShading mode) {
    if (mode == RenderShading::PatchId && s.shading != RenderShading::PatchId) s.beforePatchId = s.shading;
    s.shading = mode;
}

} // namespace

KeyAction applyKey(ViewState& s, int key, int mods) {
    const bool shift = (mods & GLFW_MOD_SHIFT) != 0;
    switch (key) {
    case GLFW_KEY_EQUAL: // '+' without shift on US layouts
    case GLFW_KEY_KP_ADD:
        s.level = s.level > 0.0f ? std::min(s.level + 1.0f, 64.0f) : s.lastUniform;
        s.lastUniform = s.level;
        return KeyAction::Changed;
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT:
        s.level = s.level > 0.0f ? std::max(s.level - 1.0f, 1.0f) : s.lastUniform;
        s.lastUniform = s.level;
        return KeyAction::Changed;
    case GLFW_KEY_A:
        s.level = s.level > 0.0f ? 0.0f : s.lastUniform;
        return KeyAction::Changed;
    case GLFW_KEY_W: s.wireframe = !s.wireframe; return KeyAction::Changed;
    case GLFW_KEY_C: s.controlNet = !s.controlNet; return KeyAction::Changed;
    case GLFW_KEY_E: s.meshEdges = !s.meshEdges; return KeyAction::Changed;
    case GLFW_KEY_S: {
        const uint32_t i = uint32_t(s.shading);
        setShading(s, RenderShading((i + (shift ? kShadingCount - 1 : 1)) % kShadingCount));
        return KeyAction::Changed;
    }
    case GLFW_KEY_P:
        setShading(s, s.shading == RenderShading::PatchId ? s.beforePatchId : RenderShading::PatchId);
        return KeyAction::Changed;
    case GLFW_KEY_R: return KeyAction::ResetView;
    case GLFW_KEY_H:
    case GLFW_KEY_F1: return KeyAction::Help;
    case GLFW_KEY_ESCAPE:
    case GLFW_KEY_Q: return KeyAction::Quit;
    default:
        if (key >= GLFW_KEY_1 && key < GLFW_KEY_1 + int(kShadingCount)) {
            setShading(s, RenderShading(uint32_t(key - GLFW_KEY_1)));
            return KeyAction::Changed;
        }
        return KeyAction::None;
    }
}

const char* helpText() {
    return "quintess-viewer keys:\n"
           "  + / -        tessellation level up / down (uniform)\n"
           "  A            adaptive tessellation on / off\n"
           "  W            wireframe          C  control net       E  mesh edges\n"
           "  1 .. 8       shading: lit, normals, zebra, isophotes, mean curvature,\n"
           "               Gaussian curvature, G1 error, patch id   (S / shift+S: next / previous)\n"
           "  P            patch-id colouring on / off\n"
           "  R            reset view         H, F1  this help      Esc, Q  quit\n"
           "  mouse        left drag: orbit; right / middle / shift+left drag: pan; wheel: zoom\n"
           "  drop a file  load a mesh (.obj/.off/.ply -> G1 patches), BB JSON (.json) or patch file\n";
}

std::string windowTitle(const std::string& file, uint32_t patches, const char* patchType, const ViewState& s,
                        double frameMs, const std::string& mapRange) {
    std::string name = file;
    if (const size_t slash = name.find_last_of('/'); slash != std::string::npos) name = name.substr(slash + 1);
    char level[64];
    if (s.level > 0.0f) std::snprintf(level, sizeof level, "level %g", double(s.level));
    else std::snprintf(level, sizeof level, "adaptive %g px", double(s.adaptivePixels));
    char ms[32];
    std::snprintf(ms, sizeof ms, "%.1f ms", frameMs);
    std::string title = "quintess-viewer - ";
    if (file.empty()) return title + "drop a mesh, BB JSON or patch file - H: help";
    title += name + " - " + std::to_string(patches) + " " + patchType + " patches - " + level + " - " +
             renderShadingName(s.shading);
    if (!mapRange.empty()) title += " (" + mapRange + ")";
    if (s.wireframe) title += " + wireframe";
    if (s.controlNet) title += " + control net";
    if (s.meshEdges) title += " + edges";
    return title + " - " + ms + " - H: help";
}

} // namespace quintess::viewer
