// Image comparison: catches a small visible defect, tolerates +-1 noise, PNG round trip.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "quintess/image.h"

namespace quintess::test {

namespace {

Image gradient(uint32_t w, uint32_t h) {
    Image im;
    im.width = w;
    im.height = h;
    im.rgba.resize(size_t(w) * h * 4);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            uint8_t* p = im.pixel(x, y);
            p[0] = uint8_t(x * 255 / w);
            p[1] = uint8_t(y * 255 / h);
            p[2] = uint8_t((x + y) % 256);
            p[3] = 255;
        }
    return im;
}

} // namespace

TEST(ImageDiff, CatchesAnEightByEightDefect) {
    const Image a = gradient(200, 150);
    Image b = a;
    for (uint32_t y = 70; y < 78; ++y)
        for (uint32_t x = 100; x < 108; ++x) b.pixel(x, y)[1] ^= 0x40;
    const ImageDiffResult r = diffImages(a, b, {8, 10});
    EXPECT_EQ(r.badPixels, 64u);
    EXPECT_FALSE(r.same);
    EXPECT_EQ(r.diff.pixel(103, 74)[0], 255);
    EXPECT_EQ(r.diff.pixel(103, 74)[1], 0);
}

TEST(ImageDiff, PassesPlusMinusOneNoise) {
    const Image a = gradient(200, 150);
    Image b = a;
    std::mt19937 rng(7);
    for (uint8_t& c : b.rgba) {
        const int d = int(rng() % 3) - 1;
        c = uint8_t(std::clamp(int(c) + d, 0, 255));
    }
    const ImageDiffResult r = diffImages(a, b, {1, 0});
    EXPECT_EQ(r.badPixels, 0u);
    EXPECT_EQ(r.maxDifference, 1);
    EXPECT_TRUE(r.same);
}

TEST(ImageDiff, SizeMismatchIsDifferent) {
    const ImageDiffResult r = diffImages(gradient(10, 10), gradient(10, 11));
    EXPECT_TRUE(r.sizeMismatch);
    EXPECT_FALSE(r.same);
}

TEST(Png, RoundTripsAndRejectsGarbage) {
    const auto dir = std::filesystem::temp_directory_path();
    const std::string path = (dir / "quintess_png_test.png").string();
    const Image a = gradient(33, 17);
    ASSERT_TRUE(writePng(a, path).ok());
    Result<Image> b = readPng(path);
    ASSERT_TRUE(b.ok()) << b.error().message;
    EXPECT_EQ(b->width, 33u);
    EXPECT_EQ(b->rgba, a.rgba);
    const std::string garbage = (dir / "quintess_png_garbage.png").string();
    FILE* f = std::fopen(garbage.c_str(), "wb");
    std::fputs("not a png at all", f);
    std::fclose(f);
    Result<Image> c = readPng(garbage);
    ASSERT_FALSE(c.ok());
    EXPECT_NE(c.error().message.find(garbage), std::string::npos);
    EXPECT_FALSE(writePng(a, "/nonexistent-dir/x.png").ok());
    EXPECT_FALSE(std::filesystem::exists("/nonexistent-dir/x.png"));
    std::filesystem::remove(path);
    std::filesystem::remove(garbage);
}

} // namespace quintess::test
