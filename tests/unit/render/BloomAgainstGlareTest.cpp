// Bloom against the eye's glare (BloomSettings::spread, render/GlareSpread.hpp): the mip chain's weighted sum
// of blurs is compared with a direct convolution of the bloom-less frame with the CIE 146:2002 glare spread
// (glareReference: a different algorithm on the CPU, the spread integrated pixel by pixel), on emitters over
// black so that the frame's border plays no part. The flat weighting is measured beside it.
#include <gtest/gtest.h>

#include <cmath>

#include <facet/bench/BenchScenes.hpp>
#include <facet/ecs/Components.hpp>
#include <facet/render/GlareSpread.hpp>
#include <facet/runtime/SceneRenderer.hpp>

#include "GlTestContext.hpp"
#include "RenderScene.hpp"

using namespace facet;

namespace {

class BloomAgainstGlareTest : public test::GlTest {};

constexpr int kWidth = 160, kHeight = 90;
constexpr float kFov = bench::kGlareFov, kStrength = 0.2f;

// The HDR frame of bench::buildGlareSources with `sources`, `bloom` and `spread` at 160x90.
content::ImageRgbaF renderGlare(float bloom, render::BloomSpread spread, std::span<const bench::GlareSource> sources = bench::kGlareSources) {
    runtime::Engine engine;
    bench::buildGlareSources(engine, bloom, sources);
    render::RendererSettings settings = test::sized(kWidth, kHeight);
    settings.bloom.spread = spread;
    runtime::SceneRenderOptions options;
    options.readHdr = true;
    return test::renderScene(engine, settings, options).hdr;
}

content::ImageRgbaF reference(const content::ImageRgbaF& without) {
    const render::BloomSettings defaults;
    return render::glareReference(without, render::radiansPerPixel(kFov, without.height), kStrength,
                                  render::bloomLevelInnerRadius(defaults.levels));
}

// The red radiance of `im` in the ring [r0, r1) px around pixel centre (cx, cy), summed.
double ring(const content::ImageRgbaF& im, double cx, double cy, double r0, double r1) {
    double sum = 0.0;
    for (int y = 0; y < im.height; ++y)
        for (int x = 0; x < im.width; ++x) {
            const double d = std::hypot(x + 0.5 - cx, y + 0.5 - cy);
            if (d >= r0 && d < r1) sum += im.pixels[4 * (std::size_t(y) * std::size_t(im.width) + std::size_t(x))];
        }
    return sum;
}

}  // namespace

TEST(GlareSpreadTest, TheCieEquationAndItsIntegral) {
    // At 1 degree: 10 + (5 + 0.05) (1 + (25 / 62.5)^4) + 0.00125 = 15.181; at 10 degrees 0.01 + 0.0555 ... .
    EXPECT_NEAR(render::cieGlareSpread(1.0), 15.1806, 1e-3);
    EXPECT_NEAR(render::cieGlareSpread(10.0), 0.01 + (0.05 + 0.005) * 1.0256 + 0.00125, 1e-6);
    EXPECT_EQ(render::cieGlareSpread(0.09), 0.0) << "below the equation's domain: the source's image, not glare";
    EXPECT_EQ(render::cieGlareSpread(120.0), 0.0);
    // The scatter over the whole domain, 0.1 .. 100 degrees: 0.2741 by a 4000-step integration in Python;
    // the 10 / t^3 term alone has the closed form 20 pi (pi / 180)^2 (1 / 0.1 - 1 / 100) = 0.1911 (small angles).
    EXPECT_NEAR(render::glareShare(0.1, 100.0), 0.2741, 5e-4);
    EXPECT_NEAR(render::glareShare(0.1, 1.0) + render::glareShare(1.0, 100.0), render::glareShare(0.1, 100.0), 1e-4);
    EXPECT_GT(render::glareShare(0.1, 1.0), 0.7 * render::glareShare(0.1, 100.0)) << "the core holds most of the glare";
    // The weights sum to 1 and fall outwards at 1280x720 (the spread's share per octave of pixels falls with the
    // angle); their share is the spread over the pixels they cover.
    const double rpp = render::radiansPerPixel(kFov, 720);
    const render::EyeGlareWeights w = render::eyeGlareWeights(rpp, 6);
    double sum = 4.0 * (w.edge + w.corner);
    // At 160x90 (0.54 degrees a pixel) the edge neighbours get more than the corners; at 1280x720 (0.064) an
    // edge neighbour lies almost wholly within 0.1 degrees, the source's own image, and gets little.
    const render::EyeGlareWeights coarse = render::eyeGlareWeights(render::radiansPerPixel(kFov, kHeight), 6);
    EXPECT_GT(coarse.edge, coarse.corner);
    EXPECT_LT(w.edge, 0.25f * w.corner);
    for (std::size_t k = 0; k < w.levels.size(); ++k) {
        sum += w.levels[k];
        if (k > 0) {
            EXPECT_LE(w.levels[k], w.levels[k - 1]) << k;
        }
    }
    EXPECT_NEAR(sum, 1.0, 1e-6);
    const double near = 4.0 * (render::glarePixelShare(1, 0, rpp) + render::glarePixelShare(1, 1, rpp));
    EXPECT_NEAR(w.share, near + render::glareShare(2.0 * rpp * 57.29578, 128.0 * rpp * 57.29578), 1e-5);
    // The eye's own bloom strength (docs/architecture.md, "Bloom"): 0.205 over a 1280x720 frame 50 degrees
    // high, 0.121 over 160x90 at 46 degrees (the same sums in Python: 0.205, 0.121).
    EXPECT_NEAR(render::eyeGlareWeights(render::radiansPerPixel(0.872665, 720), 6).share, 0.205, 0.002);
    EXPECT_NEAR(coarse.share, 0.121, 0.002);
    EXPECT_NEAR(double(coarse.edge) / double(coarse.corner),
                render::glarePixelShare(1, 0, render::radiansPerPixel(kFov, kHeight)) / render::glarePixelShare(1, 1, render::radiansPerPixel(kFov, kHeight)), 1e-4)
        << "the near field keeps the spread's edge-to-corner ratio";
}

TEST_F(BloomAgainstGlareTest, ThePointSpreadFollowsTheEyesBandByBand) {
    // A 1e5-nit square of 1.6 cm at 2 m, centred on pixel (80, 45) (a pixel there is 1.88 cm): one pixel, a point
    // to the glare. The glare per band of pixels around it (the band each chain level stands for), Facet over the
    // reference.
    const float pixel = 2.0f * 2.0f * std::tan(0.5f * kFov) / float(kHeight);
    const bench::GlareSource point[] = {{vec2(0.5f * pixel, -0.5f * pixel), 0.016f, 1e5f}};
    const auto without = renderGlare(0.0f, render::BloomSpread::Eye, point);
    const auto ref = reference(without);
    const auto eye = renderGlare(kStrength, render::BloomSpread::Eye, point);
    const auto flat = renderGlare(kStrength, render::BloomSpread::Flat, point);
    const double cx = kWidth / 2.0 + 0.5, cy = kHeight / 2.0 + 0.5;
    double worstEye = 0.0, worstFlat = 0.0;
    for (int k = -1; k < 6; ++k) {
        const double r0 = k < 0 ? 0.5 : render::bloomLevelInnerRadius(k), r1 = render::bloomLevelInnerRadius(k + 1);
        const double want = ring(ref, cx, cy, r0, r1);
        const double e = ring(eye, cx, cy, r0, r1) / want, f = ring(flat, cx, cy, r0, r1) / want;
        std::printf("band %2.0f..%2.0f px: eye %.3f flat %.3f of the reference\n", r0, r1, e, f);
        worstEye = std::max(worstEye, std::abs(std::log(e)));
        worstFlat = std::max(worstFlat, std::abs(std::log(f)));
    }
    // Measured: eye 1.06 0.80 0.94 1.13 1.17 1.42 1.49 of the reference in the bands 0.5-2 (the near field and
    // level 0's inner spill), 2-4, ... 64-128 px (worst 1.49x; with each level weighted by its own band's share
    // 1.19 0.63 0.77 1.06 1.17 1.32 1.45, worst 1.58x); flat 0.17 .. 2.56 (worst 5.74x). The glare's absolute
    // error over the reference's glare: eye 0.073 (0.110 weighted by own band), flat 0.387.
    EXPECT_LT(std::exp(worstEye), 1.55);
    EXPECT_GT(std::exp(worstFlat), 5.0);
    const double eyeError = bench::glareError(eye, ref, without), flatError = bench::glareError(flat, ref, without);
    std::printf("glare error: eye %.4f flat %.4f\n", eyeError, flatError);
    EXPECT_LT(eyeError, 0.08);
    EXPECT_GT(flatError, 0.35);
}

TEST_F(BloomAgainstGlareTest, AFrameOfSourcesAgainstTheDirectConvolution) {
    // bench::buildGlareSources: a point, a 1000-nit 10-cm square and a dim 40-cm panel, over black (the scene
    // `facet bench bloom` measures the same error on).
    const auto without = renderGlare(0.0f, render::BloomSpread::Eye);
    const auto ref = reference(without);
    const auto eye = renderGlare(kStrength, render::BloomSpread::Eye);
    const auto flat = renderGlare(kStrength, render::BloomSpread::Flat);
    const double eyeError = bench::glareError(eye, ref, without), flatError = bench::glareError(flat, ref, without);
    std::printf("glare error: eye %.4f flat %.4f\n", eyeError, flatError);
    // Measured: eye 0.074 (0.110 with each level weighted by its own band's share), flat 0.415.
    EXPECT_LT(eyeError, 0.08);
    EXPECT_GT(flatError, 0.38);
}
