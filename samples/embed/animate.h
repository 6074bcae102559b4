// quintess-embed-sample --animate: an animated mesh in a renderer's own frames (animate.cpp).
#pragma once

#include <cstdint>
#include <string>

namespace quintess::embed {

/// What the animated walkthrough needs from the command line.
struct AnimateArgs {
    std::string meshPath, pngPath;
    uint32_t size = 256;
    uint32_t frames = 8;   ///< frames drawn; the last one is written
    bool validation = false;
    const float* clear = nullptr; ///< the clear colour (RGBA)
};

/// Runs the walkthrough; returns the exit code (0 ok, 1 runtime error, 3 validation messages,
/// 5 the GPU's control points of the last frame differ from the CPU construction of the same
/// pose by more than 1e-5 of the bounding-box diagonal, or did not move).
int runAnimated(const AnimateArgs& args);

} // namespace quintess::embed
