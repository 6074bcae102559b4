// quintess-bench's shared pieces: the clock, number formatting and the printed tables.
#pragma once

#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace quintess::bench {

using Clock = std::chrono::steady_clock;
inline double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

inline std::string fmt(const char* f, double v) {
    char b[64];
    std::snprintf(b, sizeof b, f, v);
    return b;
}

inline double perFaceUs(double sec, size_t faces) { return faces ? sec / double(faces) * 1e6 : 0.0; }

/// A column of a printed table: its header, width (the first column is left-aligned, the others
/// right-aligned after one space) and the cell of a row.
template <class Row>
struct Column {
    const char* header;
    int width;
    std::function<std::string(const Row&)> cell;
};

template <class Row>
void printTable(const std::vector<Column<Row>>& columns, const std::vector<Row>& rows) {
    auto line = [&](const std::function<std::string(const Column<Row>&)>& text) {
        for (size_t c = 0; c < columns.size(); ++c)
            std::printf(c == 0 ? "%-*s" : " %*s", columns[c].width, text(columns[c]).c_str());
        std::printf("\n");
    };
    line([](const Column<Row>& c) { return std::string(c.header); });
    for (const Row& r : rows) line([&](const Column<Row>& c) { return c.cell(r); });
}

} // namespace quintess::bench
