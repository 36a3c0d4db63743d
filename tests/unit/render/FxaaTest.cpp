// FXAA (shaders/fxaa.frag) against a 16x supersampled render of the same frame: the scene rendered at 4x the
// width and height and its display values box-filtered 4x4 (the resolve a multisampled frame gets after
// tonemapping), which is what an edge-smoothing filter on the display image approaches; and the switches.
#include <gtest/gtest.h>

#include <cmath>

#include <facet/bench/BenchScenes.hpp>
#include <facet/ecs/Components.hpp>
#include <facet/runtime/SceneRenderer.hpp>

#include "GlTestContext.hpp"
#include "RenderScene.hpp"

using namespace facet;

namespace {

using test::hasPass;

class FxaaTest : public test::GlTest {};

constexpr int kWidth = 160, kHeight = 90;

// A camera at the origin with `antiAliasing`, looking at a bright emissive square at 2 m turned 0.3 rad about the
// view axis (edges at every slope the stair-steps show), on black: facet bench aa's scene without its bars.
void buildTiltedSquare(runtime::Engine& engine, ecs::AntiAliasing antiAliasing) { bench::buildAntiAliasingScene(engine, antiAliasing, {.bars = false}); }

struct Frame {
    content::ImageRgba8 color;
    render::FrameStats stats;
};

Frame renderSquare(ecs::AntiAliasing aa, int width, int height, render::RendererSettings::AntiAliasing choice = render::RendererSettings::AntiAliasing::Camera) {
    runtime::Engine engine;
    buildTiltedSquare(engine, aa);
    render::RendererSettings settings = test::sized(width, height);
    settings.antiAliasing = choice;
    runtime::SceneRenderResult r = test::renderScene(engine, settings);
    return {std::move(r.color), r.frames.empty() ? render::FrameStats{} : r.frames.back()};
}

// Mean absolute difference over the pixels the reference has partly covered (its edges: between 5% and 95% of
// the square's display value).
double edgeError(const content::ImageRgba8& image, const std::vector<double>& reference) {
    double inside = 0.0;
    for (std::size_t p = 0; p < reference.size() / 3; ++p) inside = std::max(inside, reference[3 * p + 1]);
    double sum = 0.0;
    int count = 0;
    for (std::size_t p = 0; p < reference.size() / 3; ++p) {
        const double want = reference[3 * p + 1];
        if (want <= 0.05 * inside || want >= 0.95 * inside) continue;
        for (std::size_t c = 0; c < 3; ++c) sum += std::abs(image.pixels[4 * p + c] / 255.0 - reference[3 * p + c]);
        count += 3;
    }
    return count ? sum / count : 1.0;
}

}  // namespace

TEST_F(FxaaTest, SmoothsEdgesTowardsTheSupersampledFrame) {
    const std::vector<double> reference = bench::boxFilterDisplay(renderSquare(ecs::AntiAliasing::None, 4 * kWidth, 4 * kHeight).color, 4);
    const Frame none = renderSquare(ecs::AntiAliasing::None, kWidth, kHeight);
    const Frame fxaa = renderSquare(ecs::AntiAliasing::Fxaa, kWidth, kHeight);
    EXPECT_TRUE(hasPass(fxaa.stats, "fxaa"));
    EXPECT_FALSE(hasPass(none.stats, "fxaa"));
    const double aliased = edgeError(none.color, reference), smoothed = edgeError(fxaa.color, reference);
    // Measured over the reference's edge pixels: 0.175 without anti-aliasing, 0.055 with FXAA.
    EXPECT_LT(smoothed, 0.065);
    EXPECT_LT(smoothed, 0.4 * aliased);
}

TEST_F(FxaaTest, TheSwitchesDecideAndNoneIsTheFrameAsItWas) {
    using Choice = render::RendererSettings::AntiAliasing;
    const Frame none = renderSquare(ecs::AntiAliasing::None, kWidth, kHeight);
    const Frame forcedOff = renderSquare(ecs::AntiAliasing::Fxaa, kWidth, kHeight, Choice::None);
    const Frame forcedOn = renderSquare(ecs::AntiAliasing::None, kWidth, kHeight, Choice::Fxaa);
    const Frame camera = renderSquare(ecs::AntiAliasing::Fxaa, kWidth, kHeight);
    EXPECT_FALSE(hasPass(forcedOff.stats, "fxaa"));
    EXPECT_EQ(none.color.pixels, forcedOff.color.pixels);
    EXPECT_TRUE(hasPass(forcedOn.stats, "fxaa"));
    EXPECT_EQ(forcedOn.color.pixels, camera.color.pixels);
    EXPECT_NE(none.color.pixels, camera.color.pixels);
}
