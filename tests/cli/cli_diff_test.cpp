// `quintess diff`: exit 0 same, 1 different, 2 error; writes the diff image on request.
#include <gtest/gtest.h>

#include "cli/cli_runner.h"
#include "quintess/image.h"

namespace quintess::test {
namespace fs = std::filesystem;

namespace {

Image flat(uint32_t w, uint32_t h, uint8_t v) {
    Image im;
    im.width = w;
    im.height = h;
    im.rgba.assign(size_t(w) * h * 4, v);
    return im;
}

struct DiffFiles {
    std::string a, b, diff;
    DiffFiles() {
        const fs::path dir = fs::temp_directory_path();
        a = (dir / "qt_diff_a.png").string();
        b = (dir / "qt_diff_b.png").string();
        diff = (dir / "qt_diff_out.png").string();
    }
    ~DiffFiles() { fs::remove(a); fs::remove(b); fs::remove(diff); }
};

} // namespace

TEST(CliDiff, SameDifferentAndError) {
    DiffFiles f;
    Image a = flat(64, 48, 100), b = a;
    b.pixel(3, 3)[0] = 101; // +1 noise
    ASSERT_TRUE(writePng(a, f.a).ok());
    ASSERT_TRUE(writePng(b, f.b).ok());
    CliResult same = runQuintess("diff " + f.a + " " + f.b + " --threshold 1");
    EXPECT_EQ(same.exitCode, 0) << same.out << same.err;

    for (uint32_t y = 10; y < 18; ++y)
        for (uint32_t x = 20; x < 28; ++x) b.pixel(x, y)[2] = 200;
    ASSERT_TRUE(writePng(b, f.b).ok());
    CliResult diff = runQuintess("diff " + f.a + " " + f.b + " -o " + f.diff + " --max-bad 63");
    EXPECT_EQ(diff.exitCode, 1) << diff.out << diff.err;
    EXPECT_NE(diff.out.find("64 of 3072"), std::string::npos) << diff.out;
    Result<Image> d = readPng(f.diff);
    ASSERT_TRUE(d.ok());
    EXPECT_EQ(d->pixel(24, 14)[0], 255);

    CliResult allowed = runQuintess("diff " + f.a + " " + f.b + " --max-bad 64");
    EXPECT_EQ(allowed.exitCode, 0);

    CliResult missing = runQuintess("diff /nonexistent.png " + f.b);
    EXPECT_EQ(missing.exitCode, 2);
    EXPECT_NE(missing.err.find("/nonexistent.png"), std::string::npos) << missing.err;

    CliResult badArg = runQuintess("diff " + f.a + " " + f.b + " --threshold 300");
    EXPECT_EQ(badArg.exitCode, 2);
}

} // namespace quintess::test
