// Bloom (BloomPass, shaders/bloom/): it moves radiance and must not make or lose any (the frame's total radiance
// with and without it, up to what the border and fp16 change), it leaves a uniform frame alone, it stays finite
// for a pixel brighter than fp16 holds and at the screen's edge, and a camera without it renders as before.
#include <gtest/gtest.h>

#include <cmath>

#include <facet/content/ProceduralMesh.hpp>
#include <facet/ecs/Components.hpp>
#include <facet/runtime/SceneRenderer.hpp>

#include "GlTestContext.hpp"
#include "RenderScene.hpp"

using namespace facet;

namespace {

class BloomTest : public test::GlTest {};

constexpr int kWidth = 160, kHeight = 90;

// A camera at the origin looking down -Z with `bloom`, and an emissive square of `size` metres at 2 m, its
// centre at `centre` (x, y), `nits` bright; nothing else (no lights, no environment).
void buildEmitter(runtime::Engine& engine, float bloom, vec2 centre, float size, float nits) {
    auto& r = engine.registry();
    ecs::Camera camera{0.8f};
    camera.bloom = bloom;
    r.create(ecs::Transform{}, camera);
    ecs::Material glow;
    glow.baseColorFactor = vec4(0.0f, 0.0f, 0.0f, 1.0f);
    glow.metallic = 0.0f;
    glow.emissive = vec3(1.0f, 0.8f, 0.6f);
    glow.emissiveStrength = nits;
    const MeshHandle plane = engine.assets().addMesh(content::makePlane(0.5f, 1), "test:bloom-plane");
    r.create(ecs::Transform{vec3(centre, -2.0f), glm::angleAxis(1.5707963f, vec3(1, 0, 0)), vec3(size)}, ecs::MeshRenderer{plane, false}, glow);
}

struct Frame {
    content::ImageRgbaF hdr;
    render::FrameStats stats;
};

Frame renderEmitter(float bloom, vec2 centre, float size, float nits, render::RendererSettings settings = test::sized(kWidth, kHeight)) {
    runtime::Engine engine;
    buildEmitter(engine, bloom, centre, size, nits);
    runtime::SceneRenderOptions options;
    options.readHdr = true;
    runtime::SceneRenderResult r = test::renderScene(engine, settings, options);
    return {std::move(r.hdr), r.frames.empty() ? render::FrameStats{} : r.frames.back()};
}

double total(const content::ImageRgbaF& im) {
    double sum = 0.0;
    for (std::size_t i = 0; i < im.pixels.size(); ++i)
        if (i % 4 != 3) sum += im.pixels[i];
    return sum;
}

bool finite(const content::ImageRgbaF& im) {
    for (float v : im.pixels)
        if (!std::isfinite(v)) return false;
    return !im.pixels.empty();
}

float red(const content::ImageRgbaF& im, int x, int y) { return im.pixels[4 * (std::size_t(y) * std::size_t(kWidth) + std::size_t(x))]; }

bool hasBloomPass(const render::FrameStats& stats) {
    for (const auto& p : stats.passes)
        if (p.name.starts_with("bloom")) return true;
    return false;
}

}  // namespace

TEST_F(BloomTest, ItMovesRadianceWithoutMakingOrLosingAny) {
    // A 10 cm square at 2 m (about 7 px), 1000 nits, bloom 0.5 on both paths: the glare reaches 20 px away,
    // and with a glare that stays on screen (3 levels) the frame's total radiance is what it was; with the
    // default 6 levels, what spreads past the 160x90 frame's border is gone; the Karis average takes more.
    for (const auto path : {render::RenderPath::Forward, render::RenderPath::Deferred}) {
        SCOPED_TRACE(int(path));
        render::RendererSettings settings = test::sized(kWidth, kHeight, path);
        const Frame without = renderEmitter(0.0f, vec2(0.0f), 0.1f, 1000.0f, settings);
        const Frame with = renderEmitter(0.5f, vec2(0.0f), 0.1f, 1000.0f, settings);
        EXPECT_TRUE(hasBloomPass(with.stats));
        EXPECT_FALSE(hasBloomPass(without.stats));
        render::RendererSettings near = settings;
        near.bloom.levels = 3;
        const Frame onScreen = renderEmitter(0.5f, vec2(0.0f), 0.1f, 1000.0f, near);
        near.bloom.fireflyAverage = true;
        const Frame karis = renderEmitter(0.5f, vec2(0.0f), 0.1f, 1000.0f, near);
        const double whole = total(without.hdr);
        // Measured with the eye's spread (the default): 0.9993 with 3 levels; 0.970 with 6 (the widest levels reach
        // past the frame's 45-px half height); the Karis average (3 levels) 0.900: it takes from the chain, not
        // from the full-resolution near field.
        EXPECT_NEAR(total(onScreen.hdr) / whole, 1.0, 2e-3);
        EXPECT_GT(total(with.hdr) / whole, 0.96);
        EXPECT_LT(total(with.hdr) / whole, 1.0);
        EXPECT_NEAR(total(karis.hdr) / whole, 0.90, 0.02);
        EXPECT_EQ(red(without.hdr, 60, 45), 0.0f);
        // Measured: 20 px away the glare is 0.00086 of the square's radiance (the eye's spread falls as t^-2 .. t^-3).
        EXPECT_GT(red(with.hdr, 60, 45), 5e-4f * red(without.hdr, 80, 45)) << "the glare reaches 20 px from the square";
        EXPECT_LT(red(with.hdr, 80, 45), red(without.hdr, 80, 45)) << "the square gives away what the glare spreads";
    }
}

TEST_F(BloomTest, AUniformFrameIsLeftAlone) {
    // A 100-nit square much larger than the view: every pixel's bloom is its own radiance.
    const Frame without = renderEmitter(0.0f, vec2(0.0f), 40.0f, 100.0f), with = renderEmitter(0.5f, vec2(0.0f), 40.0f, 100.0f);
    double worst = 0.0;
    for (std::size_t i = 0; i < with.hdr.pixels.size(); ++i)
        if (i % 4 != 3) worst = std::max(worst, std::abs(double(with.hdr.pixels[i]) / without.hdr.pixels[i] - 1.0));
    // Measured: 0.0011 (fp16 rounding through the chain).
    EXPECT_LT(worst, 2e-3);
}

TEST_F(BloomTest, AnExtremePixelAndTheScreensEdgeStayFinite) {
    // 1e9 nits (pre-exposed far past fp16's 65504: the HDR target clamps the emission at 32256 or 64512, and the
    // chain clamps each level at 64512), and a bright square touching the right edge. Off-screen the chain
    // continues the frame as its border (so that a uniform frame stays uniform), so a source the border cuts
    // glows as if it went on past it: more radiance comes in than its own glare took out.
    const Frame extreme = renderEmitter(0.5f, vec2(0.0f), 0.02f, 1e9f);
    EXPECT_TRUE(finite(extreme.hdr));
    const Frame edgeWithout = renderEmitter(0.0f, vec2(1.45f, 0.0f), 0.1f, 1000.0f), edge = renderEmitter(0.5f, vec2(1.45f, 0.0f), 0.1f, 1000.0f);
    EXPECT_TRUE(finite(edge.hdr));
    // Measured: 1.29 of the frame's radiance at strength 0.5 with the eye's spread, 1.52 flat (documented in
    // docs/architecture.md, "Bloom").
    EXPECT_GT(total(edge.hdr) / total(edgeWithout.hdr), 1.0);
    EXPECT_LT(total(edge.hdr) / total(edgeWithout.hdr), 1.35);
}

TEST_F(BloomTest, WithoutBloomNothingRunsAndTheFrameIsUnchanged) {
    render::RendererSettings off = test::sized(kWidth, kHeight);
    off.bloom.enabled = false;
    const Frame none = renderEmitter(0.0f, vec2(0.0f), 0.1f, 1000.0f), disabled = renderEmitter(0.5f, vec2(0.0f), 0.1f, 1000.0f, off);
    EXPECT_FALSE(hasBloomPass(none.stats));
    EXPECT_FALSE(hasBloomPass(disabled.stats));
    EXPECT_EQ(none.hdr.pixels, disabled.hdr.pixels);
}
