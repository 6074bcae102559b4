// Colour legends drawn into rendered images (curvature and g1-error modes): a Turbo colour bar
// at the right edge with its end values, in a 5x7 bitmap font.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "render_internal.h"

namespace quintess {
namespace render {

glm::vec3 turbo(double t) {
    const double x = std::clamp(t, 0.0, 1.0);
    const double x2 = x * x, x3 = x2 * x, x4 = x2 * x2, x5 = x4 * x;
    auto poly = [&](double c0, double c1, double c2, double c3, double c4, double c5) {
        return float(std::clamp(c0 + c1 * x + c2 * x2 + c3 * x3 + c4 * x4 + c5 * x5, 0.0, 1.0));
    };
    return {poly(0.13572138, 4.61539260, -42.66032258, 132.13108234, -152.94239396, 59.28637943),
            poly(0.09140261, 2.19418839, 4.84296658, -14.18503333, 4.27729857, 2.82956604),
            poly(0.10667330, 12.64194608, -60.58204836, 110.36276771, -89.90310912, 27.34824973)};
}

} // namespace render

namespace {

struct Glyph {
    char c;
    uint8_t rows[7]; // 5 bits per row, bit 4 = leftmost
};

constexpr Glyph kFont[] = {
    {'0', {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E}}, {'1', {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E}},
    {'2', {0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F}}, {'3', {0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E}},
    {'4', {0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02}}, {'5', {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E}},
    {'6', {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E}}, {'7', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08}},
    {'8', {0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E}}, {'9', {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C}},
    {'.', {0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C}}, {'-', {0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00}},
    {'+', {0x00, 0x04, 0x04, 0x1F, 0x04, 0x04, 0x00}}, {'e', {0x00, 0x00, 0x0E, 0x11, 0x1F, 0x10, 0x0E}},
    {'H', {0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11}}, {'K', {0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11}},
    {'j', {0x02, 0x00, 0x06, 0x02, 0x02, 0x12, 0x0C}}, {'u', {0x00, 0x00, 0x11, 0x11, 0x11, 0x13, 0x0D}},
    {'m', {0x00, 0x00, 0x1A, 0x15, 0x15, 0x11, 0x11}}, {'p', {0x00, 0x00, 0x1E, 0x11, 0x1E, 0x10, 0x10}},
    {'r', {0x00, 0x00, 0x16, 0x19, 0x10, 0x10, 0x10}}, {'a', {0x00, 0x00, 0x0E, 0x01, 0x0F, 0x11, 0x0F}},
    {'d', {0x01, 0x01, 0x0D, 0x13, 0x11, 0x11, 0x0F}},
};

void putPixel(Image& img, int x, int y, glm::vec3 c) {
    if (x < 0 || y < 0 || x >= int(img.width) || y >= int(img.height)) return;
    uint8_t* p = img.pixel(uint32_t(x), uint32_t(y));
    for (int k = 0; k < 3; ++k) p[k] = uint8_t(std::lround(std::clamp(c[k], 0.0f, 1.0f) * 255.0f));
    p[3] = 255;
}

int textWidth(const std::string& s, int scale) { return int(s.size()) * 6 * scale - scale; }

void drawText(Image& img, int x, int y, const std::string& s, int scale, glm::vec3 color) {
    for (char ch : s) {
        for (const Glyph& g : kFont)
            if (g.c == ch)
                for (int r = 0; r < 7; ++r)
                    for (int c = 0; c < 5; ++c)
                        if (g.rows[r] & (0x10 >> c))
                            for (int dy = 0; dy < scale; ++dy)
                                for (int dx = 0; dx < scale; ++dx)
                                    putPixel(img, x + c * scale + dx, y + r * scale + dy, color);
        x += 6 * scale;
    }
}

} // namespace

void drawLegend(Image& img, RenderShading shading, double lo, double hi, glm::vec3 background) {
    const bool curvature = shading == RenderShading::MeanCurvature || shading == RenderShading::GaussianCurvature;
    if (!curvature && shading != RenderShading::G1Error) return;
    if (img.width < 64 || img.height < 64) return;
    const int scale = img.height >= 400 ? 2 : 1;
    const glm::vec3 ink = glm::dot(background, glm::vec3(0.299f, 0.587f, 0.114f)) > 0.5f ? glm::vec3(0.0f) : glm::vec3(1.0f);
    const int barW = 7 * scale, barH = std::min(int(img.height) * 3 / 5, 160 * scale);
    const int x0 = int(img.width) - barW - 6 * scale, y0 = (int(img.height) - barH) / 2;
    for (int y = -1; y <= barH; ++y)
        for (int x = -1; x <= barW; ++x) {
            const bool border = y < 0 || y == barH || x < 0 || x == barW;
            putPixel(img, x0 + x, y0 + y, border ? ink : render::turbo(1.0 - double(y) / double(barH - 1)));
        }
    // Labels left of the bar: top = high end, bottom = low end (and the middle for the log map).
    // (snprintf rather than string concatenation: GCC 12 reports a false -Wrestrict there.)
    char top[32], bottom[32], middle[32] = "", title[16];
    if (curvature) {
        std::snprintf(top, sizeof top, "%.3g", hi);
        std::snprintf(bottom, sizeof bottom, "%.3g", lo);
        std::snprintf(title, sizeof title, "%s", shading == RenderShading::MeanCurvature ? "H" : "K");
    } else {
        std::snprintf(top, sizeof top, "1e%d", int(kG1ErrorLog10Max));
        std::snprintf(bottom, sizeof bottom, "1e%d", int(kG1ErrorLog10Min));
        std::snprintf(middle, sizeof middle, "1e%d", int(std::lround(0.5 * (kG1ErrorLog10Min + kG1ErrorLog10Max))));
        std::snprintf(title, sizeof title, "jump rad");
    }
    const int gap = 3 * scale;
    drawText(img, x0 - gap - textWidth(top, scale), y0, top, scale, ink);
    drawText(img, x0 - gap - textWidth(bottom, scale), y0 + barH - 7 * scale, bottom, scale, ink);
    if (middle[0])
        drawText(img, x0 - gap - textWidth(middle, scale), y0 + barH / 2 - 3 * scale, middle, scale, ink);
    drawText(img, std::min(x0, int(img.width) - textWidth(title, scale) - 2 * scale), y0 - 11 * scale, title, scale, ink);
}

} // namespace quintess
