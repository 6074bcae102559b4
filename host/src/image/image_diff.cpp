// Per-pixel image comparison with a bad-pixel budget, never a mean difference (docs/LAVAPIPE.md:
// a visible defect can have a lower mean than noise).
#include <algorithm>
#include <cstdlib>

#include "quintess/image.h"

namespace quintess {

ImageDiffResult diffImages(const Image& a, const Image& b, const ImageDiffOptions& options) {
    ImageDiffResult r;
    if (a.width != b.width || a.height != b.height) {
        r.sizeMismatch = true;
        r.badPixels = size_t(std::max(a.width, b.width)) * std::max(a.height, b.height);
        return r;
    }
    r.diff.width = a.width;
    r.diff.height = a.height;
    r.diff.rgba.resize(a.rgba.size());
    for (size_t p = 0; p < size_t(a.width) * a.height; ++p) {
        const uint8_t* pa = &a.rgba[p * 4];
        const uint8_t* pb = &b.rgba[p * 4];
        int worst = 0;
        for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(int(pa[c]) - int(pb[c])));
        r.maxDifference = std::max(r.maxDifference, worst);
        uint8_t* out = &r.diff.rgba[p * 4];
        if (worst > options.threshold) {
            ++r.badPixels;
            out[0] = 255; out[1] = 0; out[2] = 0;
        } else {
            const uint8_t grey = uint8_t((int(pa[0]) + pa[1] + pa[2]) / 12 + 160);
            out[0] = out[1] = out[2] = grey;
        }
        out[3] = 255;
    }
    r.same = r.badPixels <= options.maxBadPixels;
    return r;
}

} // namespace quintess
