// quintess-bench's log-log line plot (bench_plot.cpp), written through quintess::writePng.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace quintess::bench {

struct PlotSeries {
    std::string label;
    std::array<uint8_t, 3> rgb{0, 0, 0};
    std::vector<std::pair<double, double>> points; ///< (x, y), both > 0
};

/// Writes a 720x480 PNG: log10 axes with a grid at every decade, one polyline with square
/// markers per series, a legend. Returns false (and sets *error) if nothing can be plotted or
/// the file cannot be written.
bool writeLogLogPlot(const std::string& path, const std::string& xLabel, const std::string& yLabel,
                     const std::vector<PlotSeries>& series, std::string* error);

} // namespace quintess::bench
