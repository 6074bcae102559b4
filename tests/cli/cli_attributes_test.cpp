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
}

TEST(AttributesCli, EvalOnVulkanAppendsTheSameAttributeColumns) {
    const std::string mesh = std::string(QUINTESS_TEST_DATA_DIR) + "/attributes/octahedron_uv.obj";
    const std::string patches = tempPath("attr-vk", "oct.qtp").string(), coords = tempPath("attr-vk", "coords.txt").string();
    ASSERT_EQ(runQuintess("g1 '" + mesh + "' -o '" + patches + "'").exitCode, 0);
    std::ofstream(coords) << "0 0.25 0.5\n4 0 0\n7 0.1 0.3\n";
    const CliResult cpu = runQuintess("eval '" + patches + "' --coords '" + coords + "' --derivatives 1 --attributes");
    const CliResult gpu =
        runQuintess("eval '" + patches + "' --coords '" + coords + "' --derivatives 1 --attributes --device vulkan");
    ASSERT_EQ(cpu.exitCode, 0) << cpu.err;
    ASSERT_EQ(gpu.exitCode, 0) << gpu.err;
    std::istringstream cpuLines(cpu.out), gpuLines(gpu.out);
    std::string cpuLine, gpuLine;
    int count = 0;
    while (std::getline(cpuLines, cpuLine)) {
        ASSERT_TRUE(std::getline(gpuLines, gpuLine));
        const std::vector<double> c = numbers(cpuLine), g = numbers(gpuLine);
        ASSERT_EQ(c.size(), 15u);
        ASSERT_EQ(g.size(), 15u);
        for (size_t k = 9; k < 15; ++k) EXPECT_NEAR(g[k], c[k], 1e-6) << "line " << count << " column " << k;
        ++count;
    }
    EXPECT_EQ(count, 3);
}

} // namespace quintess::test
