// The error metrics of `facet compare` against values worked out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include <facet/content/ImageMetrics.hpp>

using namespace facet;

namespace {

content::ImageRgbaF uniform(int w, int h, float r, float g, float b) {
    content::ImageRgbaF image{w, h, {}};
    for (int i = 0; i < w * h; ++i) image.pixels.insert(image.pixels.end(), {r, g, b, 1.0f});
    return image;
}

}  // namespace

TEST(ImageMetricsTest, AnImageAgainstItselfHasNoError) {
    const content::ImageRgbaF a = uniform(8, 4, 2.0f, 3.0f, 0.5f);
    const auto e = content::compareImages(a, a);
    ASSERT_TRUE(e) << e.error().toString();
    EXPECT_EQ(e->relativeMse, 0.0);
    EXPECT_EQ(e->meanRelativeLuminance, 0.0);
    EXPECT_EQ(e->p99RelativeLuminance, 0.0);
    EXPECT_EQ(e->rmse, 0.0);
    EXPECT_EQ(e->pixels, 32u);
}

TEST(ImageMetricsTest, TenPercentBrighterReadsAsTenPercentInEveryMetric) {
    const content::ImageRgbaF r = uniform(10, 10, 2.0f, 4.0f, 1.0f), t = uniform(10, 10, 2.2f, 4.4f, 1.1f);
    const auto e = content::compareImages(t, r);
    ASSERT_TRUE(e);
    EXPECT_NEAR(e->meanRelativeLuminance, 0.1, 1e-6);
    EXPECT_NEAR(e->p99RelativeLuminance, 0.1, 1e-6);
    const double expected = (0.04 / (4.0 + 0.01) + 0.16 / (16.0 + 0.01) + 0.01 / (1.0 + 0.01)) / 3.0;
    EXPECT_NEAR(e->relativeMse, expected, 1e-7);
    EXPECT_NEAR(e->rmse, std::sqrt((0.04 + 0.16 + 0.01) / 3.0), 1e-6);
}

TEST(ImageMetricsTest, ThePercentileIsTheNearestRankOfTheWorstPixels) {
    const content::ImageRgbaF r = uniform(10, 10, 1.0f, 1.0f, 1.0f);
    content::ImageRgbaF t = r;
    for (int c = 0; c < 3; ++c) t.pixels[std::size_t(c)] = 2.0f;  // one pixel of 100 is 100% off: below the 99th
    auto e = content::compareImages(t, r);
    ASSERT_TRUE(e);
    EXPECT_NEAR(e->meanRelativeLuminance, 0.01, 1e-9);
    EXPECT_EQ(e->p99RelativeLuminance, 0.0);
    for (int c = 0; c < 3; ++c) t.pixels[4 + std::size_t(c)] = 2.0f;  // two are: the 99th percentile is one of them
    e = content::compareImages(t, r);
    ASSERT_TRUE(e);
    EXPECT_NEAR(e->p99RelativeLuminance, 1.0, 1e-6);
}

TEST(ImageMetricsTest, BlackReferencePixelsStayFinite) {
    const content::ImageRgbaF r = uniform(4, 4, 0.0f, 0.0f, 0.0f), t = uniform(4, 4, 1e-3f, 1e-3f, 1e-3f);
    const auto e = content::compareImages(t, r);
    ASSERT_TRUE(e);
    EXPECT_TRUE(std::isfinite(e->meanRelativeLuminance));
    EXPECT_TRUE(std::isfinite(e->relativeMse));
}

TEST(ImageMetricsTest, MismatchedSizesAndNonFinitePixelsNameTheFile) {
    const auto size = content::compareImages(uniform(4, 4, 1, 1, 1), uniform(4, 5, 1, 1, 1), "a.exr", "b.exr");
    ASSERT_FALSE(size);
    EXPECT_EQ(size.error().file, "a.exr");
    EXPECT_EQ(size.error().field, "size");
    content::ImageRgbaF nan = uniform(4, 4, 1, 1, 1);
    nan.pixels[4 * 6 + 1] = std::nanf("");
    const auto bad = content::compareImages(uniform(4, 4, 1, 1, 1), nan, "a.exr", "b.exr");
    ASSERT_FALSE(bad);
    EXPECT_EQ(bad.error().file, "b.exr");
    EXPECT_EQ(bad.error().field, "pixel 2,1");
}

TEST(ImageMetricsTest, TheFalseColourRampRunsFromBlackThroughGreenToRed) {
    const content::ImageRgbaF r = uniform(3, 1, 1.0f, 1.0f, 1.0f);
    content::ImageRgbaF t = r;
    for (int c = 0; c < 3; ++c) {
        t.pixels[4 + std::size_t(c)] = 1.05f;  // half the full scale: green
        t.pixels[8 + std::size_t(c)] = 3.0f;   // above it: red
    }
    const content::ImageRgba8 d = content::falseColourDifference(t, r, 0.1);
    const std::vector<std::uint8_t> expected{0, 0, 0, 255, 0, 255, 0, 255, 255, 0, 0, 255};
    EXPECT_EQ(d.pixels, expected);
}

TEST(ImageMetricsTest, AMaskLeavesOutThePixelsItDoesNotCover) {
    const content::ImageRgbaF r = uniform(2, 1, 1.0f, 1.0f, 1.0f);
    content::ImageRgbaF t = r;
    for (int c = 0; c < 3; ++c) t.pixels[4 + std::size_t(c)] = 5.0f;  // the second pixel is far off
    const std::vector<std::uint8_t> first{1, 0}, none{0, 0}, wrong{1};
    const auto e = content::compareImages(t, r, "t", "r", &first);
    ASSERT_TRUE(e);
    EXPECT_EQ(e->pixels, 1u);
    EXPECT_EQ(e->meanRelativeLuminance, 0.0);
    EXPECT_FALSE(content::compareImages(t, r, "t", "r", &none));
    const auto bad = content::compareImages(t, r, "t", "r", &wrong);
    ASSERT_FALSE(bad);
    EXPECT_EQ(bad.error().field, "mask");
}
