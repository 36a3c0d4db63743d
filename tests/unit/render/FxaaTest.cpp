// FXAA (shaders/fxaa.frag) against a 16x supersampled render of the same frame: the scene rendered at 4x the
// width and height and its display values box-filtered 4x4 (the resolve a multisampled frame gets after
// tonemapping), which is what an edge-smoothing filter on the display image approaches; and the switches.
#include <gtest/gtest.h>

#include <cmath>

#include <facet/content/ProceduralMesh.hpp>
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
// view axis (edges at every slope the stair-steps show), on black.
void buildTiltedSquare(runtime::Engine& engine, ecs::AntiAliasing antiAliasing) {
    auto& r = engine.registry();
    ecs::Camera camera{0.8f};
    camera.antiAliasing = antiAliasing;
    r.create(ecs::Transform{}, camera);
    ecs::Material glow;
    glow.baseColorFactor = vec4(0.0f, 0.0f, 0.0f, 1.0f);
    glow.metallic = 0.0f;
    glow.emissive = vec3(1.0f);
    glow.emissiveStrength = 40.0f;
    const MeshHandle plane = engine.assets().addMesh(content::makePlane(0.5f, 1), "test:fxaa-plane");
    const quat facing = glm::angleAxis(0.3f, vec3(0, 0, 1)) * glm::angleAxis(1.5707963f, vec3(1, 0, 0));
    r.create(ecs::Transform{vec3(0.0f, 0.0f, -2.0f), facing, vec3(0.9f)}, ecs::MeshRenderer{plane, false}, glow);
}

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

// The supersampled frame's display values box-filtered down by `factor`, as floats in [0, 1].
std::vector<double> boxDown(const content::ImageRgba8& big, int factor) {
    const int w = big.width / factor, h = big.height / factor;
    std::vector<double> out(std::size_t(w) * std::size_t(h) * 3, 0.0);
    for (int y = 0; y < big.height; ++y)
        for (int x = 0; x < big.width; ++x)
            for (int c = 0; c < 3; ++c)
                out[3 * (std::size_t(y / factor) * std::size_t(w) + std::size_t(x / factor)) + std::size_t(c)] +=
                    big.pixels[4 * (std::size_t(y) * std::size_t(big.width) + std::size_t(x)) + std::size_t(c)] / (255.0 * factor * factor);
    return out;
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
    const std::vector<double> reference = boxDown(renderSquare(ecs::AntiAliasing::None, 4 * kWidth, 4 * kHeight).color, 4);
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
