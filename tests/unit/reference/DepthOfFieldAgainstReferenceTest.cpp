// The real-time depth of field (DepthOfFieldPass's gather) against the reference tracer's thin lens, which is
// exact for the model: an out-of-focus emissive edge, whose profile is the circle of confusion's disk
// convolved with the edge; and the frame of a pinhole camera, which the pass must leave alone.
#include <gtest/gtest.h>

#include <cmath>

#include <facet/bench/BenchScenes.hpp>
#include <facet/ecs/Components.hpp>
#include <facet/reference/PathTracer.hpp>
#include <facet/render/LensAccumulation.hpp>
#include <facet/render/extract/ExtractRenderWorld.hpp>
#include <facet/runtime/SceneRenderer.hpp>

#include "GlTestContext.hpp"
#include "ReferenceOfEngine.hpp"
#include "RenderScene.hpp"

using namespace facet;

namespace {

using test::hasPass;

class DepthOfFieldAgainstReferenceTest : public test::GlTest {};

constexpr int kWidth = 160, kHeight = 90;

// The edge scenes of facet bench dof (facet/bench/BenchScenes.hpp).
using bench::buildDepthOfFieldEdge;

// Column profile of a channel over rows 20..69 (the edge is vertical, so every row is the same but for noise).
std::vector<double> profile(const content::ImageRgbaF& im, int channel = 0) {
    std::vector<double> p(std::size_t(im.width), 0.0);
    for (int y = 20; y < 70; ++y)
        for (int x = 0; x < im.width; ++x)
            p[std::size_t(x)] += im.pixels[4 * (std::size_t(y) * std::size_t(im.width) + std::size_t(x)) + std::size_t(channel)] / 50.0;
    return p;
}

// The reference render of the engine's scene at 256 samples per pixel.
content::ImageRgbaF referenceOf(runtime::Engine& engine) {
    auto ref = test::referenceOf(engine, kWidth, kHeight, 256);
    EXPECT_TRUE(ref) << ref.error().toString();
    return ref ? std::move(ref->radiance) : content::ImageRgbaF{};
}

// Mean absolute difference of two profiles over the columns 80 +- 12 (the edge and its blur).
double edgeError(const std::vector<double>& a, const std::vector<double>& b) {
    double e = 0.0;
    for (std::size_t x = 68; x < 92; ++x) e += std::abs(a[x] - b[x]) / 24.0;
    return e;
}

content::ImageRgbaF realTime(runtime::Engine& engine, render::RendererSettings settings, render::FrameStats* stats = nullptr) {
    runtime::SceneRenderOptions options;
    options.readHdr = true;
    runtime::SceneRenderResult r = test::renderScene(engine, settings, options);
    if (stats && !r.frames.empty()) *stats = r.frames.back();
    return std::move(r.hdr);
}

}  // namespace

TEST_F(DepthOfFieldAgainstReferenceTest, AnOutOfFocusEdgeBlursAsTheThinLensBlursIt) {
    // At 1 m with focus at 2 m the circle of confusion's radius is 0.098 * 0.5 / tan(0.25) * 45 = 8.6 pixels.
    runtime::Engine engine;
    buildDepthOfFieldEdge(engine, 1.0f, true);
    const content::ImageRgbaF ref = referenceOf(engine);
    ASSERT_EQ(ref.width, kWidth);
    render::RendererSettings settings = test::sized(kWidth, kHeight);
    settings.dofMaxRadius = 0.12f;  // 10.8 pixels: the edge's 8.6 unclamped
    render::FrameStats stats;
    const std::vector<double> want = profile(ref), dof = profile(realTime(engine, settings, &stats));
    EXPECT_TRUE(hasPass(stats, "dof gather"));
    render::RendererSettings fastSettings = settings;
    fastSettings.dofMode = render::RendererSettings::DepthOfFieldMode::Pyramid;
    render::FrameStats fastStats;
    const std::vector<double> fast = profile(realTime(engine, fastSettings, &fastStats));
    EXPECT_TRUE(hasPass(fastStats, "dof pyramid") && hasPass(fastStats, "dof blend") && !hasPass(fastStats, "dof gather"));
    render::RendererSettings halfSettings = settings;
    halfSettings.dofHalfResolution = true;
    render::FrameStats halfStats;
    const std::vector<double> half = profile(realTime(engine, halfSettings, &halfStats));
    EXPECT_TRUE(hasPass(halfStats, "dof downsample") && hasPass(halfStats, "dof upsample") && !hasPass(halfStats, "dof copy"));
    settings.depthOfField = false;
    const std::vector<double> pinhole = profile(realTime(engine, settings));
    double dofError = 0.0, pinholeError = 0.0, fastError = 0.0, halfError = 0.0, worst = 0.0;
    for (int x = 80 - 12; x < 80 + 12; ++x) {
        dofError += std::abs(dof[std::size_t(x)] - want[std::size_t(x)]) / 24.0;
        halfError += std::abs(half[std::size_t(x)] - want[std::size_t(x)]) / 24.0;
        pinholeError += std::abs(pinhole[std::size_t(x)] - want[std::size_t(x)]) / 24.0;
        fastError += std::abs(fast[std::size_t(x)] - want[std::size_t(x)]) / 24.0;
        worst = std::max(worst, std::abs(dof[std::size_t(x)] - want[std::size_t(x)]));
    }
    // Measured: mean 0.0080, worst column 0.028 (64 gather samples over a 10.8-pixel disk); the pinhole frame's
    // error is 0.153; the fast mode's 0.0358 (a Gaussian's profile where the disk's is a straight ramp).
    EXPECT_LT(dofError, 0.011);
    EXPECT_LT(worst, 0.04);
    EXPECT_GT(pinholeError, 0.1);
    EXPECT_LT(fastError, 0.04);
    // Half resolution (the gather on 2x2 means, blended over the sharp frame): measured 0.0124.
    EXPECT_LT(halfError, 0.014);
}

TEST_F(DepthOfFieldAgainstReferenceTest, APinholeCameraDeclaresNoPassAndRendersTheSameFrame) {
    runtime::Engine lensOff, lensOn;
    buildDepthOfFieldEdge(lensOff, 1.0f, false);
    buildDepthOfFieldEdge(lensOn, 1.0f, true);
    render::RendererSettings settings = test::sized(kWidth, kHeight);
    render::FrameStats off, forcedOff;
    const content::ImageRgbaF pinhole = realTime(lensOff, settings, &off);
    settings.depthOfField = false;
    const content::ImageRgbaF disabled = realTime(lensOn, settings, &forcedOff);
    EXPECT_FALSE(hasPass(off, "dof gather"));
    EXPECT_FALSE(hasPass(off, "dof copy"));
    EXPECT_FALSE(hasPass(forcedOff, "dof gather"));
    EXPECT_EQ(pinhole.pixels, disabled.pixels) << "the camera's switch and the renderer's give the same pinhole frame";
}

TEST_F(DepthOfFieldAgainstReferenceTest, ForegroundAndBackgroundKeepTheirOrder) {
    // A red half-plane at 2 m over a green wall at 6 m. Focused on the red edge, the blurred wall must not bleed
    // over it; focused on the wall, the blurred red edge spreads over the sharp wall (the near field). Both
    // against the thin lens, red and green profiles; the pinhole frame's error beside them.
    for (const float focus : {2.0f, 6.0f}) {
        SCOPED_TRACE(focus);
        runtime::Engine engine;
        buildDepthOfFieldEdge(engine, 2.0f, true, focus, 6.0f);
        const content::ImageRgbaF ref = referenceOf(engine);
        render::RendererSettings settings = test::sized(kWidth, kHeight);
        settings.dofMaxRadius = 0.12f;
        const content::ImageRgbaF gl = realTime(engine, settings);
        render::RendererSettings halfSettings = settings;
        halfSettings.dofHalfResolution = true;
        const content::ImageRgbaF half = realTime(engine, halfSettings);
        settings.depthOfField = false;
        const content::ImageRgbaF pinhole = realTime(engine, settings);
        for (int c = 0; c < 2; ++c) {
            const double dof = edgeError(profile(gl, c), profile(ref, c)), pin = edgeError(profile(pinhole, c), profile(ref, c));
            const double halfDof = edgeError(profile(half, c), profile(ref, c));
            // Measured: focused on the red edge 0.0001 / 0.0003 (red / green: no bleed); focused on the wall
            // 0.0079 / 0.0078 against the pinhole's 0.102 (one gather without the near field's own layer: 0.069).
            // At half resolution 0.0003 / 0.0006 and 0.0140 / 0.0141.
            if (focus < 3.0f) {
                EXPECT_LT(dof, 0.002);
                EXPECT_LT(halfDof, 0.002);
            } else {
                EXPECT_LT(dof, 0.011);
                EXPECT_LT(halfDof, 0.016);
                EXPECT_GT(pin, 0.09);
            }
        }
    }
}

TEST_F(DepthOfFieldAgainstReferenceTest, HardCasesStayFiniteAndInFocusMeansPinhole) {
    render::RendererSettings settings = test::sized(kWidth, kHeight);
    auto pinholeOf = [&](runtime::Engine& engine) {
        render::RendererSettings off = settings;
        off.depthOfField = false;
        return realTime(engine, off);
    };
    auto finiteAndBounded = [](const content::ImageRgbaF& im) {
        for (std::size_t i = 0; i < im.pixels.size(); ++i)
            if (!std::isfinite(im.pixels[i]) || im.pixels[i] < 0.0f || im.pixels[i] > 1.001f) return false;
        return !im.pixels.empty();
    };
    // In focus at every scale, 1e-3 m to 1e4 m (the lens unchanged): the circle of confusion is 0 and the frame
    // is the pinhole's (the fast mode's exactly); out of focus at those scales it is finite and within the
    // radiance's range, in every mode.
    for (const float scale : {1e-3f, 1.0f, 1e4f}) {
        SCOPED_TRACE(scale);
        runtime::Engine focused;
        buildDepthOfFieldEdge(focused, 2.0f, true, 2.0f, 0.0f, scale);
        const content::ImageRgbaF a = realTime(focused, settings), b = pinholeOf(focused);
        ASSERT_EQ(a.pixels.size(), b.pixels.size());
        double worst = 0.0;
        for (std::size_t i = 0; i < a.pixels.size(); ++i) worst = std::max(worst, double(std::abs(a.pixels[i] - b.pixels[i])));
        EXPECT_LT(worst, 1e-3) << "in focus";
        EXPECT_NEAR(profile(b)[120], 1.0, 1e-3) << "the edge is in view at this scale";
        render::RendererSettings fast = settings;
        fast.dofMode = render::RendererSettings::DepthOfFieldMode::Pyramid;
        // The fast mode has no far-field rule: the out-of-focus sky behind the sharp edge is blurred with it, so
        // next to the edge it bleeds (measured up to 0.43 at 1e-3 m and 1 m, nothing at 1e4 m where the sky's
        // circle is small), and the Gaussian's tail reaches past the disk's radius (5.4 px): beyond twice that,
        // measured 0.0044 of the edge's 1 (0 at 1e4 m).
        const content::ImageRgbaF f = realTime(focused, fast);
        ASSERT_EQ(f.pixels.size(), b.pixels.size());
        double fastWorst = 0.0;
        for (std::size_t i = 0; i < f.pixels.size(); ++i)
            if (std::abs(int(i / 4 % std::size_t(kWidth)) - 80) > 11) fastWorst = std::max(fastWorst, double(std::abs(f.pixels[i] - b.pixels[i])));
        EXPECT_LT(fastWorst, 0.005) << "the fast mode away from the edge";
        // At half resolution an in-focus pixel keeps its own full-resolution colour; the out-of-focus sky beside
        // the edge takes the half-resolution far field, whose depth weights leave 1% to a texel holding the edge
        // (measured up to 0.0033 of the edge's 1 at 1e-3 m and 1 m, 0 at 1e4 m).
        render::RendererSettings half = settings;
        half.dofHalfResolution = true;
        const content::ImageRgbaF hr = realTime(focused, half);
        double halfWorst = 0.0;
        for (std::size_t i = 0; i < hr.pixels.size(); ++i) halfWorst = std::max(halfWorst, double(std::abs(hr.pixels[i] - b.pixels[i])));
        EXPECT_LT(halfWorst, 0.004) << "in focus, half resolution";
        runtime::Engine blurred;
        buildDepthOfFieldEdge(blurred, 1.0f, true, 2.0f, 6.0f, scale);
        EXPECT_TRUE(finiteAndBounded(realTime(blurred, settings))) << "out of focus";
        EXPECT_TRUE(finiteAndBounded(realTime(blurred, fast))) << "out of focus, fast mode";
        EXPECT_TRUE(finiteAndBounded(realTime(blurred, half))) << "out of focus, half resolution";
    }
    // Focus at infinity (1e9 m): the edge at 1 m blurs to the clamp, finite. The clamp: with the largest radius at
    // 2% of the height (1.8 pixels) the edge's 8.6-pixel blur spans no more than the clamp's disk.
    runtime::Engine infinity;
    buildDepthOfFieldEdge(infinity, 1.0f, true, 1e9f);
    EXPECT_TRUE(finiteAndBounded(realTime(infinity, settings)));
    runtime::Engine clamped;
    buildDepthOfFieldEdge(clamped, 1.0f, true);
    render::RendererSettings narrow = settings;
    narrow.dofMaxRadius = 0.02f;
    const std::vector<double> p = profile(realTime(clamped, narrow));
    int blurredColumns = 0;
    for (double v : p) blurredColumns += v > 0.01 && v < 0.99 ? 1 : 0;
    EXPECT_GE(blurredColumns, 1);
    EXPECT_LE(blurredColumns, 4) << "2 x 1.8 pixels of blur, and a pixel for rounding";
}

TEST_F(DepthOfFieldAgainstReferenceTest, TheGatherApproachesTheAccumulatedLensOfTheRasterisedScene) {
    // A reference from the GL renderer itself, which separates depth of field's error from shading's: the mean of
    // 64 pinhole frames seen from points of the aperture (an 8 x 8 stratified concentric grid), each frustum
    // sheared so that the focus plane stays where the lens puts it, converges to the thin-lens image of the
    // rasterised scene. The depth_of_field scene at f/0.5 (circles up to the 6% clamp), 320x180; the gather and
    // the fast mode against it.
    const int w = 320, h = 180;
    runtime::Engine engine;
    ASSERT_TRUE(engine.loadScene(std::string(FACET_SOURCE_DIR) + "/tests/scenes/depth_of_field.json"));
    engine.registry().each<ecs::Camera>([](ecs::Entity, ecs::Camera& c) { c.aperture = 0.5f; });
    engine.update(1.0 / 60.0);
    render::ExtractSettings es;
    es.aspect = float(w) / float(h);
    const render::RenderWorld world = render::extractRenderWorld(engine.registry(), es);
    ASSERT_GT(world.camera.lensRadius, 0.04f);
    auto renderer = render::Renderer::create(test::sized(w, h));
    ASSERT_TRUE(renderer) << renderer.error().toString();
    auto frame = [&](const render::RenderWorld& wd) {
        auto stats = (*renderer)->render(wd, engine.assets());
        EXPECT_TRUE(stats) << stats.error().toString();
        return (*renderer)->readHdr();
    };
    const content::ImageRgbaF gather = frame(world);
    render::RenderWorld pinholeWorld = world;
    pinholeWorld.camera.lensRadius = 0.0f;
    const content::ImageRgbaF pinhole = frame(pinholeWorld);
    render::RendererSettings fastSettings = test::sized(w, h);
    fastSettings.dofMode = render::RendererSettings::DepthOfFieldMode::Pyramid;
    auto fastRenderer = render::Renderer::create(fastSettings);
    ASSERT_TRUE(fastRenderer) << fastRenderer.error().toString();
    ASSERT_TRUE((*fastRenderer)->render(world, engine.assets()));
    const content::ImageRgbaF fast = (*fastRenderer)->readHdr();
    render::RendererSettings halfSettings = test::sized(w, h);
    halfSettings.dofHalfResolution = true;
    auto halfRenderer = render::Renderer::create(halfSettings);
    ASSERT_TRUE(halfRenderer) << halfRenderer.error().toString();
    ASSERT_TRUE((*halfRenderer)->render(world, engine.assets()));
    const content::ImageRgbaF half = (*halfRenderer)->readHdr();
    auto accumulated = render::accumulateThinLens(**renderer, world, engine.assets(), 8);
    ASSERT_TRUE(accumulated) << accumulated.error().toString();
    ASSERT_EQ(accumulated->pixels.size(), gather.pixels.size());
    const std::vector<float>& sum = accumulated->pixels;
    double gatherError = 0.0, pinholeError = 0.0, fastError = 0.0, halfError = 0.0, total = 0.0;
    for (std::size_t k = 0; k < sum.size(); ++k) {
        if (k % 4 == 3) continue;
        gatherError += std::abs(gather.pixels[k] - sum[k]);
        halfError += std::abs(half.pixels[k] - sum[k]);
        pinholeError += std::abs(pinhole.pixels[k] - sum[k]);
        fastError += std::abs(fast.pixels[k] - sum[k]);
        total += sum[k];
    }
    // Measured: mean absolute error over the mean radiance 0.077 for the gather, 0.314 for the pinhole frame (the
    // 64-view mean itself still shows its views' steps on the widest circles, part of the 0.077).
    EXPECT_LT(gatherError / total, 0.09);
    EXPECT_GT(pinholeError / total, 0.25) << "the lens is wide enough to measure";
    // The fast mode (a blur pyramid read at each pixel's circle): measured 0.167, what its speed gives up (no near
    // and far fields, a Gaussian for the disk); it must stay well below the pinhole's error and above the gather's.
    EXPECT_LT(fastError / total, 0.18);
    EXPECT_GT(fastError, gatherError);
    // The gather at half resolution: measured 0.0712 (its 64 samples cover each circle four times as densely).
    EXPECT_LT(halfError / total, 0.08);
}
