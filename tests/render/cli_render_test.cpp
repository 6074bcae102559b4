// `quintess render`: output files, and clear errors with no partial files for bad input.
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "cli/cli_runner.h"
#include "quintess/image.h"
#include "quintess/render.h"

namespace quintess::test {

namespace {

namespace fs = std::filesystem;

std::string mesh(const std::string& name) { return std::string(QUINTESS_TEST_DATA_DIR) + "/meshes/" + name; }

// The fraction of the image's pixels that differ from its corner pixel (the background) by more
// than 8 in a channel: how much of the view the object covers.
double coverage(const std::string& png) {
    Result<Image> image = readPng(png);
    EXPECT_TRUE(image.ok()) << png << ": " << (image.ok() ? "" : image.error().message);
    if (!image.ok() || image->width == 0 || image->height == 0) return 0.0;
    const uint8_t* background = image->rgba.data();
    size_t covered = 0;
    for (size_t i = 0; i < image->rgba.size(); i += 4)
        for (int c = 0; c < 4; ++c)
            if (std::abs(int(image->rgba[i + c]) - int(background[c])) > 8) {
                ++covered;
                break;
            }
    return double(covered) / (double(image->width) * image->height);
}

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
    // the default framing shows the whole object, filling a good part of the view
    const double covered = coverage(out);
    EXPECT_GT(covered, 0.1);
    EXPECT_LT(covered, 0.9);
}

TEST_F(CliRender, SameInputGivesTheSameFile) {
    const std::string a = (dir / "a.png").string(), b = (dir / "b.png").string();
    const std::string args = " --size 96x72 --shading zebra --msaa 4";
    ASSERT_EQ(runQuintess("render " + mesh("loop_toroidal_tet.obj") + " -o " + a + args).exitCode, 0);
    ASSERT_EQ(runQuintess("render " + mesh("loop_toroidal_tet.obj") + " -o " + b + args).exitCode, 0);
    EXPECT_EQ(readTextFile(a), readTextFile(b));
}

TEST_F(CliRender, RendersBBJsonAndPatchFiles) {
    const std::string json = std::string(QUINTESS_TEST_DATA_DIR) + "/bb/torus.json";
    const std::string patches = (dir / "torus.qtp").string();
    CliResult r = runQuintess("render " + json + " -o " + (dir / "j.png").string() + " --size 96x72 --validation");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    ASSERT_EQ(runQuintess("bb " + json + " -o " + patches).exitCode, 0);
    r = runQuintess("render " + patches + " -o " + (dir / "p.png").string() + " --size 96x72 --shading mean-curvature");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("curvature map range"), std::string::npos);
    // the JSON and the patch file built from it show the same surface (the shading differs)
    for (const char* png : {"j.png", "p.png"}) {
        const double covered = coverage((dir / png).string());
        EXPECT_GT(covered, 0.1) << png;
        EXPECT_LT(covered, 0.9) << png;
    }
}

TEST_F(CliRender, PatchKindsOfAMesh) {
    for (const char* kind : {"g1", "pn", "flat"}) {
        CliResult r = runQuintess("render " + mesh("loop_toroidal_tet.obj") + " -o " + (dir / (std::string(kind) + ".png")).string() +
                                  " --size 64x48 --patches " + kind);
        EXPECT_EQ(r.exitCode, 0) << kind << ": " << r.err;
    }
    EXPECT_NE(readTextFile((dir / "g1.png").string()), readTextFile((dir / "flat.png").string()));
}

// A Gregory patch file (`quintess g1 --construction local`) in every shading mode and with both
// overlays, validation on; its image differs from the global construction's.
TEST_F(CliRender, RendersAGregoryPatchFileInEveryMode) {
    const std::string local = (dir / "local.qtp").string(), global = (dir / "global.qtp").string();
    ASSERT_EQ(runQuintess("g1 " + mesh("loop_toroidal_tet.obj") + " --construction local -o " + local).exitCode, 0);
    ASSERT_EQ(runQuintess("g1 " + mesh("loop_toroidal_tet.obj") + " -o " + global).exitCode, 0);
    for (uint32_t m = 0; m <= uint32_t(RenderShading::PatchId); ++m) {
        const std::string name = renderShadingName(RenderShading(m));
        const std::string out = (dir / (name + ".png")).string();
        CliResult r = runQuintess("render " + local + " -o " + out + " --size 96x72 --validation --shading " + name);
        EXPECT_EQ(r.exitCode, 0) << name << ": " << r.err;
        EXPECT_GT(coverage(out), 0.1) << name;
    }
    const std::string args = " --size 96x72 --validation --wireframe --control-net --level 3";
    const std::string a = (dir / "local_net.png").string(), b = (dir / "global_net.png").string();
    CliResult r = runQuintess("render " + local + " -o " + a + args);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    ASSERT_EQ(runQuintess("render " + global + " -o " + b + args).exitCode, 0);
    EXPECT_NE(readTextFile(a), readTextFile(b));
}

struct BadCase {
    std::string args, expected;
};

TEST_F(CliRender, BadArgumentsFailWithAClearErrorAndNoFile) {
    const std::string out = (dir / "bad.png").string();
    const std::string in = mesh("loop_toroidal_tet.obj");
    const BadCase cases[] = {
        {in + " -o " + out + " --shading glossy", "--shading 'glossy'"},
        {in + " -o " + out + " --size 0x10", "--size '0x10'"},
        {in + " -o " + out + " --size big", "--size 'big'"},
        {in + " -o " + out + " --background 1,2", "--background"},
        {in + " -o " + out + " --background 300,0,0", "--background"},
        {in + " -o " + out + " --level 4 --adaptive 8", "excludes"},
        {in + " -o " + out + " --level 2000", "--level"},
        {in + " -o " + out + " --adaptive 4 --max-level 5000", "--max-level"},
        {in + " -o " + out + " --msaa 3", "MSAA 3"},
        {in + " -o " + out + " --fov 0", "field of view"},
        {in + " -o " + out + " --patches smooth", "--patches"},
        {in + " -o " + out + " --curvature-range 2,1", "--curvature-range"},
        {in + " -o " + (dir / "bad.jpg").string(), ".png"},
        {std::string(QUINTESS_TEST_DATA_DIR) + "/bb/torus.json -o " + out + " --patches pn", "--patches"},
        {(dir / "missing.obj").string() + " -o " + out, "missing.obj"},
        {(dir / "missing.qtp").string() + " -o " + out, "missing.qtp"},
        {in + " -o " + (dir / "no_such_dir" / "x.png").string(), "no_such_dir"},
    };
    for (const BadCase& c : cases) {
        CliResult r = runQuintess("render " + c.args);
        EXPECT_EQ(r.exitCode, 2) << c.args << "\n" << r.err;
        EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.args << ": stderr was: " << r.err;
        EXPECT_FALSE(fs::exists(out)) << c.args;
    }
    EXPECT_FALSE(fs::exists(dir / "bad.jpg"));
    EXPECT_FALSE(fs::exists(dir / "no_such_dir"));
}

// The attribute modes' errors name what is wrong: a texture that is not a readable PNG (the
// file), one larger than the device allows (the file, its size and the limit), and uv, color or
// texture shading of a table without that attribute (the attribute and the input).
TEST_F(CliRender, AttributeShadingErrorsNameTheFileOrTheMissingAttribute) {
    const std::string out = (dir / "bad.png").string();
    const std::string plain = mesh("loop_toroidal_tet.obj");
    const std::string uv = std::string(QUINTESS_TEST_DATA_DIR) + "/attributes/octahedron_uv.obj";
    const fs::path notPng = dir / "not_a_png.png", wide = dir / "too_wide.png";
    {
        std::ofstream f(notPng);
        f << "not a PNG\n";
    }
    Image big;
    big.width = 17000; // lavapipe's maxImageDimension2D is 16384
    big.height = 1;
    big.rgba.assign(size_t(big.width) * 4, 200);
    ASSERT_TRUE(writePng(big, wide.string()).ok());
    const BadCase cases[] = {
        {uv + " -o " + out + " --texture " + notPng.string(), "not_a_png.png"},
        {uv + " -o " + out + " --texture " + (dir / "missing.png").string(), "missing.png"},
        {uv + " -o " + out + " --texture " + wide.string(), "too_wide.png': the texture is 17000x1 pixels, larger than"},
        {uv + " -o " + out + " --texture " + notPng.string() + " --shading zebra", "does not combine with --shading zebra"},
        {uv + " -o " + out + " --shading texture", "needs a texture image"},
        {plain + " -o " + out + " --shading uv", "loop_toroidal_tet.obj: shading 'uv' needs the attribute 'uv'"},
        {plain + " -o " + out + " --shading color", "shading 'color' needs the attribute 'color'"},
        {plain + " -o " + out + " --texture " + wide.string(), "shading 'texture' needs the attribute 'uv'"},
    };
    for (const BadCase& c : cases) {
        CliResult r = runQuintess("render " + c.args);
        EXPECT_EQ(r.exitCode, 2) << c.args << "\n" << r.err;
        EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.args << ": stderr was: " << r.err;
        EXPECT_FALSE(fs::exists(out)) << c.args;
    }
}

TEST_F(CliRender, UnreadableMeshIsAnError) {
    const fs::path bad = dir / "bad.obj";
    {
        std::ofstream f(bad);
        f << "v 0 0 0\nv 1 0 0\nf 1 2 7\n";
    }
    CliResult r = runQuintess("render " + bad.string() + " -o " + (dir / "o.png").string());
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("bad.obj"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "o.png"));
}

} // namespace

} // namespace quintess::test
