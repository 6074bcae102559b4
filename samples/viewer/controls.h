// Keyboard controls: the drawing state the keys change (tessellation level, adaptive,
// overlays, shading mode), the help text and the window title.
//
//   + / -        tessellation level up / down (uniform; from adaptive: starts at the last level)
//   A            adaptive tessellation on / off
//   W            wireframe (tessellation lines)
//   C            control net
//   E            mesh edges (patch boundaries)
//   1 .. 8       shading: lit, normals, zebra, isophotes, mean curvature, Gaussian curvature,
//                G1 error, patch id;  S / shift+S: next / previous mode
//   P            patch-id colouring on / off (back to the previous mode)
//   R            reset the view (camera of the command line)
//   H or F1      print this help;  Esc or Q: quit
//   mouse        left drag: orbit;  right / middle / shift+left drag: pan;  wheel: zoom
//   drop a file  load it (mesh .obj/.off/.ply -> G1 patches, BB .json, patch file)
#pragma once

#include <string>

#include "quintess/render.h"

namespace quintess::viewer {

struct ViewState {
    float level = 0.0f;          ///< > 0: uniform level; 0: adaptive
    float lastUniform = 4.0f;    ///< what + / - / A return to from adaptive
    float adaptivePixels = 8.0f;
    RenderShading shading = RenderShading::Lit;
    RenderShading beforePatchId = RenderShading::Lit;
    bool wireframe = false, controlNet = false, meshEdges = false;
};

/// What a key asks of the frame loop besides changing `state`.
enum class KeyAction { None, Changed, ResetView, Help, Quit };

KeyAction applyKey(ViewState& state, int glfwKey, int glfwMods);

const char* helpText();

/// "quintess-viewer - torus.json - 64 BB surface patches - level 8 - lit - 12.3 ms - H: help";
/// `mapRange` (e.g. "H -0.2 .. 1.5", the curvature colour map's ends) follows the shading mode,
/// standing in for the headless render's legend.
std::string windowTitle(const std::string& file, uint32_t patches, const char* patchType, const ViewState& state,
                        double frameMs, const std::string& mapRange = "");

} // namespace quintess::viewer
