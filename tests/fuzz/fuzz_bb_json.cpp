// Fuzz target: the BB JSON reader and the builder behind it (validation, denominator proof).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "quintess/bb_spline.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    quintess::Result<quintess::BBSplineInput> input = quintess::parseBBSplineJson(text, "fuzz");
    if (!input.ok()) return 0;
    // Bound the work per input: the fuzzer looks for crashes, not for big grids.
    if (input->points.size() > 4096) return 0;
    (void)quintess::buildBBSpline(*input);
    return 0;
}
