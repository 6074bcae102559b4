// A tiny log-log line plot for quintess-bench: rasterised by hand (Bresenham lines, a 5x7
// bitmap font for the few characters the labels use) so the benchmark needs no plotting
// package; the PNG goes through quintess::writePng.
#include "bench_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "quintess/image.h"

namespace quintess::bench {
namespace {

constexpr int kWidth = 720, kHeight = 480;
constexpr int kLeft = 80, kRight = 20, kTop = 20, kBottom = 60;

// 5x7 glyphs, one string per row, '#' = ink. Only what the axis and legend texts need.
struct Glyph {
    char c;
    const char* rows[7];
};
constexpr Glyph kFont[] = {
    {'0', {" ### ", "#   #", "#  ##", "# # #", "##  #", "#   #", " ### "}},
    {'1', {"  #  ", " ##  ", "  #  ", "  #  ", "  #  ", "  #  ", " ### "}},
    {'2', {" ### ", "#   #", "    #", "   # ", "  #  ", " #   ", "#####"}},
    {'3', {"#####", "   # ", "  #  ", "   # ", "    #", "#   #", " ### "}},
    {'4', {"   # ", "  ## ", " # # ", "#  # ", "#####", "   # ", "   # "}},
    {'5', {"#####", "#    ", "#### ", "    #", "    #", "#   #", " ### "}},
    {'6', {"  ## ", " #   ", "#    ", "#### ", "#   #", "#   #", " ### "}},
    {'7', {"#####", "    #", "   # ", "  #  ", " #   ", " #   ", " #   "}},
    {'8', {" ### ", "#   #", "#   #", " ### ", "#   #", "#   #", " ### "}},
    {'9', {" ### ", "#   #", "#   #", " ####", "    #", "   # ", " ##  "}},
    {'.', {"     ", "     ", "     ", "     ", "     ", " ##  ", " ##  "}},
    {'-', {"     ", "     ", "     ", "#####", "     ", "     ", "     "}},
    {'(', {"   # ", "  #  ", " #   ", " #   ", " #   ", "  #  ", "   # "}},
    {')', {" #   ", "  #  ", "   # ", "   # ", "   # ", "  #  ", " #   "}},
    {'/', {"     ", "    #", "   # ", "  #  ", " #   ", "#    ", "     "}},
    {'a', {"     ", "     ", " ### ", "    #", " ####", "#   #", " ####"}},
    {'b', {"#    ", "#    ", "# ## ", "##  #", "#   #", "#   #", "#### "}},
    {'c', {"     ", "     ", " ### ", "#    ", "#    ", "#   #", " ### "}},
    {'d', {"    #", "    #", " ## #", "#  ##", "#   #", "#   #", " ####"}},
    {'e', {"     ", "     ", " ### ", "#   #", "#####", "#    ", " ### "}},
    {'f', {"  ## ", " #  #", " #   ", "###  ", " #   ", " #   ", " #   "}},
    {'i', {"  #  ", "     ", " ##  ", "  #  ", "  #  ", "  #  ", " ### "}},
    {'l', {" ##  ", "  #  ", "  #  ", "  #  ", "  #  ", "  #  ", " ### "}},
    {'n', {"     ", "     ", "# ## ", "##  #", "#   #", "#   #", "#   #"}},
    {'o', {"     ", "     ", " ### ", "#   #", "#   #", "#   #", " ### "}},
    {'p', {"     ", "     ", "#### ", "#   #", "#### ", "#    ", "#    "}},
    {'r', {"     ", "     ", "# ## ", "##  #", "#    ", "#    ", "#    "}},
    {'s', {"     ", "     ", " ####", "#    ", " ### ", "    #", "#### "}},
    {'t', {" #   ", " #   ", "###  ", " #   ", " #   ", " #  #", "  ## "}},
    {'u', {"     ", "     ", "#   #", "#   #", "#   #", "#  ##", " ## #"}},
    {'v', {"     ", "     ", "#   #", "#   #", "#   #", " # # ", "  #  "}},
    {'G', {" ### ", "#   #", "#    ", "# ###", "#   #", "#   #", " ####"}},
    {'L', {"#    ", "#    ", "#    ", "#    ", "#    ", "#    ", "#####"}},
    {'O', {" ### ", "#   #", "#   #", "#   #", "#   #", "#   #", " ### "}},
    {'S', {" ####", "#    ", "#    ", " ### ", "    #", "    #", "#### "}},
};

struct Canvas {
    quintess::Image img;
    Canvas() {
        img.width = kWidth;
        img.height = kHeight;
        img.rgba.assign(size_t(kWidth) * kHeight * 4, 255);
    }
    void set(int x, int y, std::array<uint8_t, 3> c) {
        if (x < 0 || y < 0 || x >= kWidth || y >= kHeight) return;
        uint8_t* p = img.pixel(uint32_t(x), uint32_t(y));
        p[0] = c[0];
        p[1] = c[1];
        p[2] = c[2];
        p[3] = 255;
    }
    void line(int x0, int y0, int x1, int y1, std::array<uint8_t, 3> c, int thick = 1) {
        const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
        const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
        int err = dx + dy;
        for (;;) {
            for (int a = 0; a < thick; ++a)
                for (int b = 0; b < thick; ++b) set(x0 + a - thick / 2, y0 + b - thick / 2, c);
            if (x0 == x1 && y0 == y1) break;
            const int e2 = 2 * err;
            if (e2 >= dy) {
                err += dy;
                x0 += sx;
            }
            if (e2 <= dx) {
                err += dx;
                y0 += sy;
            }
        }
    }
    void box(int x, int y, int r, std::array<uint8_t, 3> c) {
        for (int a = -r; a <= r; ++a)
            for (int b = -r; b <= r; ++b) set(x + a, y + b, c);
    }
    // Text at 2x scale (10x14 pixels per glyph, 12 advance); `vertical` runs bottom to top.
    void text(int x, int y, const std::string& s, bool vertical = false) {
        for (char ch : s) {
            for (const Glyph& g : kFont)
                if (g.c == ch)
                    for (int r = 0; r < 7; ++r)
                        for (int col = 0; col < 5; ++col)
                            if (g.rows[r][col] == '#')
                                for (int a = 0; a < 2; ++a)
                                    for (int b = 0; b < 2; ++b) {
                                        if (vertical) set(x + 2 * r + a, y - 2 * col - b, {0, 0, 0});
                                        else set(x + 2 * col + a, y + 2 * r + b, {0, 0, 0});
                                    }
            if (vertical) y -= 12;
            else x += 12;
        }
    }
};

std::string decadeLabel(int e) {
    if (e >= 0 && e <= 4) return std::to_string(int(std::lround(std::pow(10.0, e))));
    if (e == -1) return "0.1";
    if (e == -2) return "0.01";
    return "1e" + std::to_string(e);
}

} // namespace

bool writeLogLogPlot(const std::string& path, const std::string& xLabel, const std::string& yLabel,
                     const std::vector<PlotSeries>& series, std::string* error) {
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const PlotSeries& s : series)
        for (const auto& [x, y] : s.points) {
            if (!(x > 0) || !(y > 0)) continue;
            x0 = std::min(x0, std::log10(x));
            x1 = std::max(x1, std::log10(x));
            y0 = std::min(y0, std::log10(y));
            y1 = std::max(y1, std::log10(y));
        }
    if (x0 > x1) {
        if (error) *error = "no positive points to plot";
        return false;
    }
    // Whole decades around the data.
    x0 = std::floor(x0);
    x1 = std::max(std::ceil(x1), x0 + 1);
    y0 = std::floor(y0);
    y1 = std::max(std::ceil(y1), y0 + 1);
    const int pw = kWidth - kLeft - kRight, ph = kHeight - kTop - kBottom;
    auto px = [&](double x) { return kLeft + int(std::lround((std::log10(x) - x0) / (x1 - x0) * pw)); };
    auto py = [&](double y) { return kTop + ph - int(std::lround((std::log10(y) - y0) / (y1 - y0) * ph)); };
    Canvas c;
    const std::array<uint8_t, 3> grid{220, 220, 220}, axis{0, 0, 0};
    for (int e = int(x0); e <= int(x1); ++e) {
        const int x = px(std::pow(10.0, e));
        c.line(x, kTop, x, kTop + ph, grid);
        const std::string l = decadeLabel(e);
        c.text(x - int(l.size()) * 6, kTop + ph + 8, l);
    }
    for (int e = int(y0); e <= int(y1); ++e) {
        const int y = py(std::pow(10.0, e));
        c.line(kLeft, y, kLeft + pw, y, grid);
        const std::string l = decadeLabel(e);
        c.text(kLeft - 8 - int(l.size()) * 12, y - 7, l);
    }
    c.line(kLeft, kTop, kLeft, kTop + ph, axis);
    c.line(kLeft, kTop + ph, kLeft + pw, kTop + ph, axis);
    c.text(kLeft + pw / 2 - int(xLabel.size()) * 6, kHeight - 24, xLabel);
    c.text(6, kTop + ph / 2 + int(yLabel.size()) * 6, yLabel, true);
    // Legend in the lower right corner, where time-per-face curves rarely go.
    int legendY = kTop + ph - 10 - 20 * int(series.size());
    const int legendX = kLeft + pw - 260;
    for (const PlotSeries& s : series) {
        std::vector<std::pair<double, double>> pts = s.points;
        std::sort(pts.begin(), pts.end());
        for (size_t i = 0; i + 1 < pts.size(); ++i)
            c.line(px(pts[i].first), py(pts[i].second), px(pts[i + 1].first), py(pts[i + 1].second), s.rgb, 2);
        for (const auto& [x, y] : pts) c.box(px(x), py(y), 3, s.rgb);
        c.line(legendX, legendY + 7, legendX + 30, legendY + 7, s.rgb, 3);
        c.text(legendX + 38, legendY, s.label);
        legendY += 20;
    }
    const quintess::Status st = quintess::writePng(c.img, path);
    if (!st) {
        if (error) *error = st.error().message;
        return false;
    }
    return true;
}

} // namespace quintess::bench
