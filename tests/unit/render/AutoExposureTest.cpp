// Automatic exposure (render/AutoExposure.hpp, passes/AutoExposurePass.cpp): the metering's CPU functions, the
// GPU histogram against a CPU histogram of the read-back frame, the same scene lit 1e-6x to 1e6x converging to
// the same image, adaptation at the configured speeds, the compensation, and the switch.
#include <gtest/gtest.h>

#include <cmath>

#include <facet/content/ProceduralMesh.hpp>
#include <facet/ecs/Components.hpp>
#include <facet/render/RendererDiagnostics.hpp>
#include <facet/render/extract/ExtractRenderWorld.hpp>
#include <facet/runtime/SceneRenderer.hpp>

#include "GlTestContext.hpp"
#include "RenderScene.hpp"

using namespace facet;

namespace {

using test::hasPass;

class AutoExposureTest : public test::GlTest {};

constexpr int kWidth = 96, kHeight = 54;

// A grey floor, a white and a dark sphere, a bright emissive panel, a point light and a procedural sky with a
// sun, every light source scaled by `light`; the camera meters automatically.
void buildScene(runtime::Engine& engine, float light, bool autoExposure = true, float compensation = 0.0f, bool centreWeighted = false) {
    auto& r = engine.registry();
    ecs::Camera camera{0.9f};
    camera.autoExposure = autoExposure;
    camera.exposureCompensation = compensation;
    camera.centreWeighted = centreWeighted;
    r.create(ecs::Transform{vec3(0.0f, 1.2f, 4.0f), glm::angleAxis(-0.25f, vec3(1, 0, 0))}, camera);
    const MeshHandle plane = engine.assets().addMesh(content::makePlane(5.0f, 1), "test:ae-floor");
    const MeshHandle sphere = engine.assets().addMesh(content::makeUvSphere(0.5f, 24, 16), "test:ae-sphere");
    ecs::Material grey;
    grey.baseColorFactor = vec4(0.4f, 0.4f, 0.4f, 1.0f);
    grey.metallic = 0.0f;
    grey.roughness = 0.7f;
    r.create(ecs::Transform{}, ecs::MeshRenderer{plane, false}, grey);
    ecs::Material white = grey, dark = grey, glow = grey;
    white.baseColorFactor = vec4(0.9f, 0.9f, 0.9f, 1.0f);
    dark.baseColorFactor = vec4(0.05f, 0.05f, 0.05f, 1.0f);
    glow.baseColorFactor = vec4(0.0f, 0.0f, 0.0f, 1.0f);
    glow.emissive = vec3(1.0f, 0.9f, 0.8f);
    glow.emissiveStrength = 400.0f * light;
    r.create(ecs::Transform{vec3(-0.8f, 0.5f, 0.0f)}, ecs::MeshRenderer{sphere, false}, white);
    r.create(ecs::Transform{vec3(0.8f, 0.5f, 0.3f)}, ecs::MeshRenderer{sphere, false}, dark);
    r.create(ecs::Transform{vec3(0.0f, 1.6f, -1.5f), glm::angleAxis(1.5707963f, vec3(1, 0, 0)), vec3(0.3f)}, ecs::MeshRenderer{plane, false}, glow);
    ecs::Light point;
    point.intensity = 300.0f * light;
    point.castsShadows = false;
    r.create(ecs::Transform{vec3(1.0f, 2.5f, 1.0f)}, point);
    ecs::Environment sky;
    sky.intensity = 2000.0f * light;
    sky.sunAngularRadius = 0.01f;
    sky.sunRadiance = 50.0f;
    r.create(ecs::Transform{}, sky);
}

struct Frame {
    content::ImageRgba8 color;
    content::ImageRgbaF hdr;
    render::FrameStats stats;
};

Frame renderOnce(runtime::Engine& engine, const render::RendererSettings& settings) {
    runtime::SceneRenderOptions options;
    options.readHdr = true;
    runtime::SceneRenderResult r = test::renderScene(engine, settings, options);
    return {std::move(r.color), std::move(r.hdr), r.frames.empty() ? render::FrameStats{} : r.frames.back()};
}

}  // namespace

TEST(AutoExposureMeteringTest, ThePercentileWindowIgnoresTheTailsAndAdaptationKeepsItsSpeed) {
    // 10 pixels in each of 1-EV bins 0, 10 and 20, each at position 127 of 256 in its bin (a pixel's position
    // stands for the middle of its 1/256th: 127.5 / 256): the window 1/3 .. 2/3 holds bin 10 alone; 0 .. 1 their
    // mean; 0 .. 1/2 bin 0 and half of bin 10.
    render::LuminanceHistogram h{0.0f, 32.0f, std::vector<std::uint32_t>(32, 0u), std::vector<std::uint32_t>(32, 0u)};
    for (int b : {0, 10, 20}) {
        h.counts[std::size_t(b)] = 10;
        h.offsets[std::size_t(b)] = 10 * 127;
    }
    const double x = 127.5 / 256.0;
    const auto middle = render::meteredLog2Luminance(h, 1.0f / 3.0f, 2.0f / 3.0f);
    ASSERT_TRUE(middle);
    EXPECT_NEAR(*middle, 10.0 + x, 1e-6);
    const auto all = render::meteredLog2Luminance(h, 0.0f, 1.0f);
    ASSERT_TRUE(all);
    EXPECT_NEAR(*all, 10.0 + x, 1e-6);
    const auto low = render::meteredLog2Luminance(h, 0.0f, 0.5f);
    ASSERT_TRUE(low);
    EXPECT_NEAR(*low, (10.0 * x + 5.0 * (10.0 + x)) / 15.0, 1e-6);
    EXPECT_FALSE(render::meteredLog2Luminance(render::LuminanceHistogram{0.0f, 1.0f, {0, 0}, {0, 0}}, 0.1f, 0.9f));
    // The meter: a 12.5-nit average is EV100 log2(12.5 * 100 / 12.5) = log2(100).
    EXPECT_NEAR(render::ev100FromLog2Luminance(std::log2(12.5)), std::log2(100.0), 1e-6);
    // Adaptation: 3 EV/s up, 1 EV/s down, by the clock; zero time changes nothing; a zero speed jumps.
    EXPECT_FLOAT_EQ(render::adaptEv100(5.0f, 9.0f, 0.5f, 3.0f, 1.0f), 6.5f);
    EXPECT_FLOAT_EQ(render::adaptEv100(5.0f, 1.0f, 0.5f, 3.0f, 1.0f), 4.5f);
    EXPECT_FLOAT_EQ(render::adaptEv100(5.0f, 5.2f, 0.5f, 3.0f, 1.0f), 5.2f);
    EXPECT_FLOAT_EQ(render::adaptEv100(5.0f, 9.0f, 0.0f, 3.0f, 1.0f), 5.0f);
    EXPECT_FLOAT_EQ(render::adaptEv100(5.0f, 9.0f, 0.5f, 0.0f, 1.0f), 9.0f);
    // Centre weighting: 4 in the middle third, 2 in the next ring, 1 at the border; uniform 1.
    EXPECT_EQ(render::meteringWeight(48, 27, 96, 54, true), 4u);
    EXPECT_EQ(render::meteringWeight(20, 27, 96, 54, true), 2u);
    EXPECT_EQ(render::meteringWeight(2, 2, 96, 54, true), 1u);
    EXPECT_EQ(render::meteringWeight(48, 27, 96, 54, false), 1u);
}

TEST_F(AutoExposureTest, TheGpuHistogramIsTheCpuHistogramOfTheReadBackFrame) {
    for (const bool centre : {false, true}) {
        SCOPED_TRACE(centre);
        runtime::Engine engine;
        buildScene(engine, 1.0f, true, 0.0f, centre);
        // No read-back latency: the frame's own histogram is metered after it (with the default, the previous
        // frame's: the same binning, a frame later).
        render::RendererSettings settings = test::sized(kWidth, kHeight);
        settings.autoExposure.readBackLatency = 0;
        auto renderer = render::Renderer::create(settings);
        ASSERT_TRUE(renderer) << renderer.error().toString();
        engine.update(1.0 / 60.0);
        render::ExtractSettings es;
        es.aspect = float(kWidth) / float(kHeight);
        const auto stats = (*renderer)->render(render::extractRenderWorld(engine.registry(), es), engine.assets());
        ASSERT_TRUE(stats) << stats.error().toString();
        EXPECT_TRUE(hasPass(*stats, "exposure histogram"));
        const content::ImageRgbaF hdr = (*renderer)->readHdr();
        const render::LuminanceHistogram& gpu = render::diagnostics::lastLuminanceHistogram(**renderer);
        const render::LuminanceHistogram cpu =
            render::luminanceHistogram(hdr, settings.autoExposure.minLog2Luminance, settings.autoExposure.maxLog2Luminance, settings.autoExposure.bins, centre);
        ASSERT_EQ(gpu.counts.size(), cpu.counts.size());
        // The read-back radiance is the pre-exposed target times 1 / exposure on the CPU, the GPU divides in the
        // shader: a pixel within float rounding of a bin or 1/256th boundary may fall on the other side.
        std::uint64_t total = 0, moved = 0;
        double offsetDifference = 0.0;
        for (std::size_t b = 0; b < cpu.counts.size(); ++b) {
            total += cpu.counts[b];
            moved += std::uint64_t(std::abs(std::int64_t(gpu.counts[b]) - std::int64_t(cpu.counts[b])));
            offsetDifference += std::abs(double(gpu.offsets[b]) - double(cpu.offsets[b]));
        }
        EXPECT_GT(total, std::uint64_t(kWidth * kHeight / 2));
        EXPECT_EQ(moved, 0u) << "pixels in other bins";
        EXPECT_LE(offsetDifference, double(total) * 0.01) << "1/256th steps";
    }
}

TEST_F(AutoExposureTest, TheSameSceneLitAMillionTimesBrighterOrDarkerGivesTheSameImage) {
    // The display image at every light level from 1e-6x to 1e6x, each a fresh renderer (priming frames find the
    // exposure), against the image at 1x; the metered EV100 follows the light by log2 of its scale.
    const render::RendererSettings settings = test::sized(kWidth, kHeight);
    runtime::Engine unitEngine;
    buildScene(unitEngine, 1.0f);
    const Frame unit = renderOnce(unitEngine, settings);
    ASSERT_EQ(unit.color.pixels.size(), std::size_t(kWidth * kHeight * 4));
    for (const float light : {1e-6f, 1e-3f, 1e3f, 1e6f}) {
        SCOPED_TRACE(light);
        runtime::Engine engine;
        buildScene(engine, light);
        const Frame f = renderOnce(engine, settings);
        ASSERT_EQ(f.color.pixels.size(), unit.color.pixels.size());
        int worst = 0;
        double mean = 0.0;
        for (std::size_t i = 0; i < f.color.pixels.size(); ++i) {
            const int d = std::abs(int(f.color.pixels[i]) - int(unit.color.pixels[i]));
            worst = std::max(worst, d);
            mean += d / double(f.color.pixels.size());
        }
        // Measured: every channel within 1/255 of the 1x image at every level, mean 0.04-0.12 / 255.
        EXPECT_LE(worst, 1);
        EXPECT_LT(mean, 0.2);
        EXPECT_NEAR(std::log2(unit.stats.exposure / f.stats.exposure), std::log2(light), 0.02) << "the exposure follows the light";
    }
}

TEST_F(AutoExposureTest, AdaptationFollowsTheConfiguredSpeeds) {
    // Metered at 1x, then the light steps 16x up (4 EV): with 3 EV/s towards brighter scenes and frames of 0.1 s
    // the EV100 climbs 0.3 a frame until it meets the new metering; back at 1x it falls 0.1 a frame (1 EV/s).
    // With the default read-back latency each frame meters the previous one, so the climb starts a frame later;
    // without it, at once.
    for (const int latency : {1, 0}) {
        SCOPED_TRACE(latency);
        runtime::Engine bright, dim;
        buildScene(dim, 1.0f);
        buildScene(bright, 16.0f);
        render::RendererSettings settings = test::sized(kWidth, kHeight);
        settings.autoExposure.readBackLatency = latency;
        auto renderer = render::Renderer::create(settings);
        ASSERT_TRUE(renderer) << renderer.error().toString();
        auto frame = [&](runtime::Engine& engine) {
            engine.update(0.1);
            render::ExtractSettings es;
            es.aspect = float(kWidth) / float(kHeight);
            render::RenderWorld world = render::extractRenderWorld(engine.registry(), es);
            world.deltaSeconds = 0.1f;
            const auto stats = (*renderer)->render(world, engine.assets());
            EXPECT_TRUE(stats) << stats.error().toString();
            return render::diagnostics::meteredEv100(**renderer);
        };
        const float start = frame(dim);
        std::vector<float> up, down;
        for (int i = 0; i < 16; ++i) up.push_back(frame(bright));
        const float top = up.back();
        const float late = float(latency);
        EXPECT_NEAR(top - start, 4.0f, 0.02f) << "settles on the brighter scene's metering";
        for (int i = 0; i < 13; ++i) EXPECT_NEAR(up[std::size_t(i)] - start, 0.3f * std::max(float(i + 1) - late, 0.0f), 1e-3f) << "frame " << i;
        for (int i = 0; i < 10; ++i) down.push_back(frame(dim));
        for (int i = 0; i < 10; ++i) EXPECT_NEAR(top - down[std::size_t(i)], 0.1f * std::max(float(i + 1) - late, 0.0f), 1e-3f) << "frame " << i;
    }
}

TEST_F(AutoExposureTest, CompensationShiftsBothExposuresAndOffMeansNoPass) {
    const render::RendererSettings settings = test::sized(kWidth, kHeight);
    for (const bool automatic : {false, true}) {
        SCOPED_TRACE(automatic);
        runtime::Engine plain, brighter;
        buildScene(plain, 1.0f, automatic);
        buildScene(brighter, 1.0f, automatic, 1.5f);
        const Frame a = renderOnce(plain, settings), b = renderOnce(brighter, settings);
        EXPECT_NEAR(b.stats.exposure / a.stats.exposure, std::exp2(1.5f), 1e-3f * std::exp2(1.5f));
        EXPECT_EQ(hasPass(a.stats, "exposure histogram"), automatic);
    }
    // The renderer's switch: off, a camera with autoExposure renders as one without it, bit for bit.
    runtime::Engine manual, automatic;
    buildScene(manual, 1.0f, false);
    buildScene(automatic, 1.0f, true);
    render::RendererSettings off = settings;
    off.autoExposure.enabled = false;
    const Frame m = renderOnce(manual, settings), o = renderOnce(automatic, off);
    EXPECT_FALSE(hasPass(o.stats, "exposure histogram"));
    EXPECT_EQ(m.hdr.pixels, o.hdr.pixels);
    EXPECT_EQ(m.color.pixels, o.color.pixels);
}
