// `quintess eval --attributes`: a mesh's texture coordinates and colours through g1, the patch
// file and the eval columns.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.h"

namespace quintess::test {
namespace {

std::vector<double> numbers(const std::string& line) {
    std::istringstream in(line);
    std::vector<double> v;
    for (double x; in >> x;) v.push_back(x);
    return v;
}

} // namespace

TEST(AttributesCli, EvalAppendsUvAndColourAfterTheDerivatives) {
    const std::string mesh = std::string(QUINTESS_TEST_DATA_DIR) + "/attributes/octahedron_uv.obj";
    const std::string patches = tempPath("attr", "oct.qtp").string(), coords = tempPath("attr", "coords.txt").string();
    ASSERT_EQ(runQuintess("g1 '" + mesh + "' -o '" + patches + "'").exitCode, 0);
    // Patch 0 = face 1/1 2/2 5/5: corners uv (1, 0.5), (0.5, 1), (0.5, 0.5); colours red, green, white.
    // Patch 4 corner 0 is vertex 2 on the lower side of the equator seam: uv (1.5, 1).
    std::ofstream(coords) << "0 0.25 0.5\n4 0 0\n";
    const CliResult plain = runQuintess("eval '" + patches + "' --coords '" + coords + "' --derivatives 1");
    const CliResult r = runQuintess("eval '" + patches + "' --coords '" + coords + "' --derivatives 1 --attributes");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::istringstream lines(r.out), plainLines(plain.out);
    std::string line, plainLine;
    std::getline(lines, line);
    std::getline(plainLines, plainLine);
    const std::vector<double> a = numbers(line), p = numbers(plainLine);
    ASSERT_EQ(p.size(), 9u);
    ASSERT_EQ(a.size(), 9u + 2 + 4);
    EXPECT_EQ(std::vector<double>(a.begin(), a.begin() + 9), p);  // the existing columns unchanged
    const double w = 0.25;  // 1 - 0.25 - 0.5
    EXPECT_DOUBLE_EQ(a[9], w * 1 + 0.25 * 0.5 + 0.5 * 0.5);
    EXPECT_DOUBLE_EQ(a[10], w * 0.5 + 0.25 * 1 + 0.5 * 0.5);
    EXPECT_DOUBLE_EQ(a[11], w * 1 + 0.25 * 0 + 0.5 * 1);  // red
    EXPECT_DOUBLE_EQ(a[12], w * 0 + 0.25 * 1 + 0.5 * 1);  // green
    EXPECT_DOUBLE_EQ(a[14], 1.0);                         // alpha
    std::getline(lines, line);
    const std::vector<double> seam = numbers(line);
    ASSERT_EQ(seam.size(), 15u);
    EXPECT_EQ(seam[9], 1.5);
    EXPECT_EQ(seam[10], 1.0);
    // The GPU evaluator has no attribute outputs yet: a clear error, not wrong columns.
    const CliResult gpu = runQuintess("eval '" + patches + "' --coords '" + coords + "' --attributes --device vulkan");
    EXPECT_EQ(gpu.exitCode, 2);
    EXPECT_NE(gpu.err.find("--attributes with --device vulkan"), std::string::npos) << gpu.err;
}

} // namespace quintess::test
