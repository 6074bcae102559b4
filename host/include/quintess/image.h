// quintess — RGBA8 images: PNG input/output and the image comparison used by regression tests.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "quintess/status.h"

namespace quintess {

/// 8-bit RGBA, rows top to bottom, 4 bytes per pixel.
struct Image {
    /// Size in pixels.
    ///@{
    uint32_t width = 0, height = 0;
    ///@}
    /// width * height * 4 bytes.
    std::vector<uint8_t> rgba;

    /// The 4 bytes of pixel (x, y). Precondition: x < width, y < height.
    uint8_t* pixel(uint32_t x, uint32_t y) { return rgba.data() + (size_t(y) * width + x) * 4; }
    /// The 4 bytes of pixel (x, y). Precondition: x < width, y < height.
    const uint8_t* pixel(uint32_t x, uint32_t y) const { return rgba.data() + (size_t(y) * width + x) * 4; }
};

/// Reads a PNG (any bit depth / channel count, converted to RGBA8). The error names the file.
Result<Image> readPng(const std::string& path);

/// Writes a PNG atomically (temporary file + rename): no partial file on failure.
Status writePng(const Image& image, const std::string& path);

/// Thresholds of diffImages.
struct ImageDiffOptions {
    /// A pixel is bad when any channel (R, G, B, A) differs by more than this.
    int threshold = 8;
    /// The images count as the same when at most this many pixels are bad.
    size_t maxBadPixels = 0;
};

/// What diffImages found.
struct ImageDiffResult {
    /// The images differ in width or height (nothing else is compared).
    bool sizeMismatch = false;
    /// Pixels with a channel difference over ImageDiffOptions::threshold.
    size_t badPixels = 0;
    int maxDifference = 0;   ///< largest per-channel difference over all pixels
    bool same = false;       ///< !sizeMismatch && badPixels <= maxBadPixels
    /// Where the images differ: bad pixels red, others a faded grey copy of `a`.
    Image diff;
};

/// Compares per pixel and counts pixels over the threshold. Deliberately never gates on the mean
/// difference: a visible 8x8 defect has a lower mean than +-1 noise over a whole image.
ImageDiffResult diffImages(const Image& a, const Image& b, const ImageDiffOptions& options = {});

} // namespace quintess
