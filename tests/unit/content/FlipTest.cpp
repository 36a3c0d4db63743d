// FLIP and HDR-FLIP (content/Flip.hpp) against what can be known without the papers' example images (which are
// not in this repository): the ends of the scale, a colour pair whose error follows in closed form from the
// published CIELAB coordinates of the sRGB primaries, the HDR exposure range against a root found numerically,
// and the invariances and monotonicity the metric is built to have.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <facet/content/Flip.hpp>

using namespace facet;

namespace {

content::ImageRgbaF uniform(int w, int h, float r, float g, float b) {
    content::ImageRgbaF im{w, h, std::vector<float>(std::size_t(w) * std::size_t(h) * 4, 1.0f)};
    for (std::size_t i = 0; i < std::size_t(w) * std::size_t(h); ++i) {
        im.pixels[4 * i] = r;
        im.pixels[4 * i + 1] = g;
        im.pixels[4 * i + 2] = b;
    }
    return im;
}

// `base` plus independent Gaussian noise of deviation sigma per channel (fixed seed).
content::ImageRgbaF noisy(const content::ImageRgbaF& base, float sigma, unsigned seed = 7) {
    std::mt19937 rng(seed);
    std::normal_distribution<float> n(0.0f, sigma);
    content::ImageRgbaF im = base;
    for (std::size_t i = 0; i < im.pixels.size(); ++i)
        if (i % 4 != 3) im.pixels[i] = std::max(0.0f, im.pixels[i] + n(rng));
    return im;
}

}  // namespace

TEST(FlipTest, IdenticalImagesReadZeroAndGreenAgainstBlueReadsOne) {
    const content::ImageRgbaF image = noisy(uniform(48, 32, 0.4f, 0.5f, 0.6f), 0.2f);
    for (float e : content::ldrFlip(image, image).error) ASSERT_EQ(e, 0.0f);
    for (float e : content::hdrFlip(image, image).error) ASSERT_EQ(e, 0.0f);
    // The largest colour distance between displayable colours is FLIP's 1 by construction (uniform images: the
    // filters keep them uniform and there are no features).
    for (float e : content::ldrFlip(uniform(40, 30, 0, 1, 0), uniform(40, 30, 0, 0, 1)).error) ASSERT_NEAR(e, 1.0f, 1e-5f);
}

TEST(FlipTest, BlackAgainstWhiteFollowsFromThePublishedLabOfThePrimaries) {
    // CIELAB (D65) of the sRGB primaries as published (e.g. Lindbloom's tables): green (87.735, -86.183, 83.179),
    // blue (32.297, 79.188, -107.860). Hunt-adjusted (chroma x 0.01 L), their HyAB distance to the power 0.7 is
    // c_max; white against black is HyAB 100. Redistributed with p_c 0.4, p_t 0.95 (FLIP eq. 4).
    const double lg = 87.735, ag = -86.183 * 0.01 * lg, bg = 83.179 * 0.01 * lg;
    const double lb = 32.297, ab = 79.188 * 0.01 * lb, bb = -107.860 * 0.01 * lb;
    const double cmax = std::pow(std::abs(lg - lb) + std::hypot(ag - ab, bg - bb), 0.7);
    const double d = std::pow(100.0, 0.7);
    const double expected = d < 0.4 * cmax ? 0.95 / (0.4 * cmax) * d : 0.95 + (d - 0.4 * cmax) / (0.6 * cmax) * 0.05;
    const content::FlipMap f = content::ldrFlip(uniform(40, 30, 0, 0, 0), uniform(40, 30, 1, 1, 1));
    for (float e : f.error) ASSERT_NEAR(e, expected, 2e-4) << "expected " << expected;
    // A mid grey against a slightly lighter one: HyAB = dL* only, below p_c c_max (the linear part).
    const double l1 = 116.0 * std::cbrt(0.2) - 16.0, l2 = 116.0 * std::cbrt(0.22) - 16.0;
    const double small = 0.95 / (0.4 * cmax) * std::pow(l2 - l1, 0.7);
    auto encode = [](double c) { return float(1.055 * std::pow(c, 1.0 / 2.4) - 0.055); };
    const float g1 = encode(0.2), g2 = encode(0.22);
    for (float e : content::ldrFlip(uniform(40, 30, g1, g1, g1), uniform(40, 30, g2, g2, g2)).error) ASSERT_NEAR(e, small, 2e-4);
}

TEST(FlipTest, NoiseReadsWorseWhenStrongerAndBetterFromFurtherAway) {
    const content::ImageRgbaF base = uniform(64, 64, 0.5f, 0.5f, 0.5f);
    double previous = 0.0;
    for (float sigma : {0.01f, 0.03f, 0.1f}) {
        const double m = content::ldrFlip(noisy(base, sigma), base).mean();
        EXPECT_GT(m, previous * 1.2) << "sigma " << sigma;
        previous = m;
    }
    const content::ImageRgbaF n = noisy(base, 0.05f);
    const double near = content::ldrFlip(n, base, 20.0).mean(), standard = content::ldrFlip(n, base).mean(),
                 far = content::ldrFlip(n, base, 200.0).mean();
    EXPECT_GT(near, standard);
    EXPECT_GT(standard, far) << "the eye's filters blur pixel noise more at more pixels per degree";
}

TEST(FlipTest, AThinLineCountsMoreThanItsBlurredColourAlone) {
    // A one-pixel line of +0.1 on grey: the colour pipeline blurs it over the contrast filter's ~20 pixels, the
    // feature pipeline sees an edge pair. The error at the line must exceed the error of the same energy spread
    // flat (the line's mean over the filter width), which is what the colour term alone would report.
    const int w = 64, h = 32;
    content::ImageRgbaF grey = uniform(w, h, 0.5f, 0.5f, 0.5f), line = grey, spread = grey;
    for (int y = 0; y < h; ++y)
        for (int c = 0; c < 3; ++c) line.pixels[4 * (std::size_t(y) * w + 32) + std::size_t(c)] = 0.6f;
    for (auto& v : spread.pixels) v = v == 1.0f ? v : 0.5f + 0.1f / 21.0f;
    const double atLine = content::ldrFlip(line, grey).error[16 * w + 32];
    const double flat = content::ldrFlip(spread, grey).error[16 * w + 32];
    EXPECT_GT(atLine, 2.0 * flat) << atLine << " against " << flat;
}

TEST(FlipTest, HdrExposuresSpanTheBrightestPixelToTheMedian) {
    // Reference luminance: a quarter of the pixels 8, the rest 0.5 (grey, so luminance = value): start where 8
    // maps to 0.85 through the tone curve, stop where 0.5 does; ceil(log2(16)) = 4 exposures.
    content::ImageRgbaF ref = uniform(8, 8, 0.5f, 0.5f, 0.5f);
    for (std::size_t i = 0; i < 16; ++i)
        for (int c = 0; c < 3; ++c) ref.pixels[4 * i + std::size_t(c)] = 8.0f;
    double lo = 0.0, hi = 100.0;  // the radiance the curve maps to 0.85, by bisection
    for (int i = 0; i < 200; ++i) (content::flipToneCurve(0.5 * (lo + hi)) < 0.85 ? lo : hi) = 0.5 * (lo + hi);
    const content::FlipExposures e = content::hdrFlipExposures(ref);
    EXPECT_NEAR(e.start, std::log2(lo / 8.0), 1e-9);
    EXPECT_NEAR(e.stop, std::log2(lo / 0.5), 1e-9);
    EXPECT_EQ(e.count, 4);
    EXPECT_EQ(content::hdrFlipExposures(uniform(4, 4, 0, 0, 0)).count, 0) << "a black reference has no range";
}

TEST(FlipTest, HdrFlipIgnoresTheAbsoluteScaleAndGrowsWithTheRatio) {
    const content::ImageRgbaF ref = noisy(uniform(48, 32, 2.0f, 1.5f, 1.0f), 0.8f, 3);
    auto scaled = [](content::ImageRgbaF im, float k) {
        for (std::size_t i = 0; i < im.pixels.size(); ++i)
            if (i % 4 != 3) im.pixels[i] *= k;
        return im;
    };
    const content::ImageRgbaF test = noisy(ref, 0.2f, 5);
    const content::FlipMap a = content::hdrFlip(test, ref), b = content::hdrFlip(scaled(test, 1024.0f), scaled(ref, 1024.0f));
    ASSERT_EQ(a.error.size(), b.error.size());
    for (std::size_t i = 0; i < a.error.size(); ++i) ASSERT_NEAR(a.error[i], b.error[i], 1e-5f) << "nits or kilonits: the same error";
    const double small = content::hdrFlip(scaled(ref, 1.05f), ref).mean(), large = content::hdrFlip(scaled(ref, 1.5f), ref).mean();
    EXPECT_GT(small, 0.0);
    EXPECT_GT(large, 2.0 * small);
    EXPECT_LT(large, 1.0);
}
