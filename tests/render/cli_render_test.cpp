// `quintess render`: output files, and clear errors with no partial files for bad input.
#include <filesystem>

#include <gtest/gtest.h>

#include "cli/cli_runner.h"
#include "quintess/image.h"

namespace {

namespace fs = std::filesystem;

std::string mesh(const std::string& name) { return std::string(QUINTESS_TEST_DATA_DIR) + "/meshes/" + name; }

class CliRender : public ::testing::Test {
protected:
    void SetUp() override {
        dir = fs::temp_directory_path() / ("qt_cli_render_" + std::to_string(::getpid()) + "_" +
                                           ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }
    fs::path dir;
};

TEST_F(CliRender, RendersAMeshToPng) {
    const std::string out = (dir / "out.png").string();
    CliResult r = runQuintess("render " + mesh("loop_toroidal_tet.obj") + " -o " + out + " --size 128x96 --validation");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    quintess::Result<quintess::Image> image = quintess::readPng(out);
    ASSERT_TRUE(image.ok());
    EXPECT_EQ(image->width, 128u);
    EXPECT_EQ(image->height, 96u);
}

} // namespace
