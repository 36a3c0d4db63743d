#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <facet/content/Image.hpp>

#include "TempDir.hpp"

using namespace facet;
namespace fs = std::filesystem;

TEST(ImageTest, HdrEnvironmentsLoadAsFiniteLinearFloat) {
    const fs::path dir = fs::path(FACET_TEST_ASSETS_DIR) / "hdri";
    std::size_t loaded = 0;
    for (const auto& e : fs::directory_iterator(dir)) {
        if (e.path().extension() != ".hdr") continue;
        SCOPED_TRACE(e.path().filename().string());
        auto img = content::readImageRgbaF(e.path());
        ASSERT_TRUE(img) << img.error().toString();
        EXPECT_EQ(img->width, 2 * img->height) << "equirectangular";
        float brightest = 0.0f;
        for (std::size_t i = 0; i < img->pixels.size(); i += 4) brightest = std::max(brightest, img->pixels[i]);
        EXPECT_GT(brightest, 1.0f) << "HDR content above 1.0 survives (no clamping to 8 bits)";
        ++loaded;
    }
    EXPECT_EQ(loaded, 4u);
}

TEST(ImageTest, FloatRoundTripThroughExrKeepsValuesAndRefusesNaN) {
    test::TempDir dir;
    content::ImageRgbaF img{2, 1, {0.5f, 1000.0f, 1e-4f, 1.0f, 3.0f, 2.0f, 1.0f, 1.0f}};
    ASSERT_TRUE(content::writeImage(dir / "a.exr", img, true));
    auto back = content::readImageRgbaF(dir / "a.exr");
    ASSERT_TRUE(back);
    EXPECT_EQ(back->pixels, img.pixels);
    img.pixels[5] = NAN;
    ASSERT_TRUE(content::writeImage(dir / "nan.exr", img, true));
    auto bad = content::readImageRgbaF(dir / "nan.exr");
    ASSERT_FALSE(bad);
    EXPECT_EQ(bad.error().field, "texel 1,0");
}

TEST(ImageTest, HalfFloatExrClampsWhatHalvesCannotHoldInsteadOfWritingInf) {
    // A sun's radiance in nits passes fp16's 65504; the half-float file keeps the largest half, not Inf.
    test::TempDir dir;
    content::ImageRgbaF img{2, 1, {1e6f, -2e5f, 65504.0f, 1.0f, 0.25f, 100.0f, 70000.0f, 1.0f}};
    ASSERT_TRUE(content::writeImage(dir / "half.exr", img));
    auto back = content::readImageRgbaF(dir / "half.exr");
    ASSERT_TRUE(back) << back.error().toString();
    const std::vector<float> want{65504.0f, -65504.0f, 65504.0f, 1.0f, 0.25f, 100.0f, 65504.0f, 1.0f};
    EXPECT_EQ(back->pixels, want);
}

TEST(ImageTest, PlaceholderIsAVisibleChecker) {
    const auto p = content::placeholderImage();
    ASSERT_EQ(p.width, 8);
    EXPECT_NE(p.pixels[0], p.pixels[2 * 4]) << "alternates every two texels";
}
