// Temporal anti-aliasing (passes/TemporalPass.cpp, shaders/taa/) against a 16x supersampled render of the same
// frame (rendered at 4x the width and height without anti-aliasing and box-filtered 4x4 after tonemapping), in
// facet bench aa's scene and measurement (bench::buildAntiAliasingScene, bench::measureAntiAliasing): at rest over
// 1, 4, 8 and 16 frames, in motion (a square moving about a pixel a frame over thin bars: ghosting), beside none
// and FXAA; a camera cut; an exposure change; the switch; a still image's warm-up is deterministic.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>

#include <facet/bench/AntiAliasingMeasure.hpp>
#include <facet/bench/BenchScenes.hpp>
#include <facet/ecs/Components.hpp>
#include <facet/render/extract/ExtractRenderWorld.hpp>
#include <facet/runtime/SceneRenderer.hpp>

#include "GlTestContext.hpp"
#include "RenderScene.hpp"

using namespace facet;

namespace {

using test::hasPass;

class TaaTest : public test::GlTest {};

constexpr int kWidth = 160, kHeight = 90;
constexpr float kStep = 0.02f;  // metres a frame at 2 m: about a pixel

render::RendererSettings measured(int sequence = 16, float clipFloor = 0.1f) {
    render::RendererSettings settings = test::sized(kWidth, kHeight);
    settings.taa.warmupFrames = 1;  // frame 1 is the first of the history
    settings.taa.sequenceLength = sequence;
    settings.taa.clipFloor = clipFloor;
    return settings;
}

double mean(const std::vector<double>& v) {
    double s = 0.0;
    for (double e : v) s += e / double(v.size());
    return s;
}

// One frame of `engine` through `renderer` (the world extracted after a 1/60 s step, exposed at `ev100` when
// given), its display image.
content::ImageRgba8 frame(render::Renderer& renderer, runtime::Engine& engine, render::FrameStats* stats = nullptr, bool cut = false,
                          std::optional<float> ev100 = std::nullopt) {
    engine.update(1.0 / 60.0);
    render::ExtractSettings es;
    es.aspect = float(kWidth) / float(kHeight);
    es.ev100Override = ev100;
    render::RenderWorld world = render::extractRenderWorld(engine.registry(), es);
    world.cameraCut = cut;
    auto s = renderer.render(world, engine.assets());
    EXPECT_TRUE(s) << s.error().toString();
    if (s && stats) *stats = *s;
    return renderer.readColor();
}

}  // namespace

TEST_F(TaaTest, ConvergesTowardsTheSupersampledFrameAndGhostsLessThanNoneInMotion) {
    const bench::AntiAliasingReferences refs = bench::antiAliasingReferences(kWidth, kHeight, 16, kStep);
    ASSERT_FALSE(refs.atRest.empty());
    const auto none = bench::measureAntiAliasing(measured(), ecs::AntiAliasing::None, refs, 16, kStep);
    const auto fxaa = bench::measureAntiAliasing(measured(), ecs::AntiAliasing::Fxaa, refs, 16, kStep);
    const auto taa = bench::measureAntiAliasing(measured(), ecs::AntiAliasing::Taa, refs, 16, kStep);
    const auto noFloor = bench::measureAntiAliasing(measured(16, 0.0f), ecs::AntiAliasing::Taa, refs, 16, kStep);
    ASSERT_EQ(taa.atRest.size(), 16u);
    ASSERT_EQ(taa.inMotion.size(), 16u);
    // Measured (facet bench aa's table): none 0.0189 at rest and in motion, FXAA 0.0117; TAA's first frame is
    // the jittered frame alone (0.0189), then 0.0065 / 0.0045 / 0.0038 after 4 / 8 / 16 frames; in motion 0.0067
    // (worst frame 0.0081); without the clip floor the bars are lost: 0.0101 at rest, 0.0113 in motion.
    EXPECT_NEAR(taa.atRest[0], none.atRest[0], 0.002) << "one frame is one sample";
    EXPECT_LT(taa.atRest[3], 0.0075);
    EXPECT_LT(taa.atRest[7], 0.0052);
    EXPECT_LT(taa.atRest[15], 0.0045);
    EXPECT_LT(taa.atRest[15], 0.4 * fxaa.atRest[15]);
    EXPECT_LT(mean(taa.inMotion), 0.0074);
    EXPECT_LT(*std::max_element(taa.inMotion.begin(), taa.inMotion.end()), 0.0090);
    EXPECT_LT(mean(taa.inMotion), 0.7 * mean(fxaa.inMotion));
    EXPECT_GT(noFloor.atRest[15], 1.8 * taa.atRest[15]) << "the floor keeps the sub-pixel bars";
}

TEST_F(TaaTest, MovingMeshesGetMotionVectorsAndACutStartsAfresh) {
    runtime::Engine moving, fresh;
    const ecs::Entity square = bench::buildAntiAliasingScene(moving, ecs::AntiAliasing::Taa);
    auto renderer = render::Renderer::create(measured());
    ASSERT_TRUE(renderer) << renderer.error().toString();
    render::FrameStats stats;
    for (int f = 0; f < 4; ++f) (void)frame(**renderer, moving, &stats);
    EXPECT_TRUE(hasPass(stats, "taa resolve") && hasPass(stats, "taa output"));
    EXPECT_FALSE(hasPass(stats, "taa motion")) << "nothing moved";
    moving.registry().patch<ecs::Transform>(square, [](ecs::Transform& t) { t.translation.x = 0.3f; });
    (void)frame(**renderer, moving, &stats);
    EXPECT_TRUE(hasPass(stats, "taa motion")) << "the square's own motion vectors";
    // After a cut the frame is the one a fresh renderer gives: no history survives it.
    const content::ImageRgba8 afterCut = frame(**renderer, moving, nullptr, true);
    const ecs::Entity other = bench::buildAntiAliasingScene(fresh, ecs::AntiAliasing::Taa);
    fresh.registry().patch<ecs::Transform>(other, [](ecs::Transform& t) { t.translation.x = 0.3f; });
    auto second = render::Renderer::create(measured());
    ASSERT_TRUE(second);
    EXPECT_EQ(afterCut.pixels, frame(**second, fresh).pixels);
}

TEST_F(TaaTest, OffIsTheFrameAsItWasAndAStillImageIsDeterministic) {
    runtime::Engine none, taa;
    bench::buildAntiAliasingScene(none, ecs::AntiAliasing::None);
    bench::buildAntiAliasingScene(taa, ecs::AntiAliasing::Taa);
    const render::RendererSettings settings = test::sized(kWidth, kHeight);  // 16 warm-up frames
    render::RendererSettings off = settings;
    off.antiAliasing = render::RendererSettings::AntiAliasing::None;
    const runtime::SceneRenderResult plain = test::renderScene(none, settings), forcedOff = test::renderScene(taa, off);
    ASSERT_FALSE(plain.frames.empty() || forcedOff.frames.empty());
    for (const auto& p : forcedOff.frames.back().passes) EXPECT_FALSE(p.name.starts_with("taa")) << p.name;
    EXPECT_EQ(plain.color.pixels, forcedOff.color.pixels);
    runtime::Engine again;
    bench::buildAntiAliasingScene(again, ecs::AntiAliasing::Taa);
    const runtime::SceneRenderResult a = test::renderScene(taa, settings), b = test::renderScene(again, settings);
    EXPECT_EQ(a.color.pixels, b.color.pixels) << "the same warm-up gives the same image";
    EXPECT_NE(a.color.pixels, plain.color.pixels);
}

TEST_F(TaaTest, AnExposureChangeRescalesTheHistory) {
    // The camera's exposure drops by 2 EV (to a quarter) between two frames, as a manual change does and
    // automatic exposure's adaptation does a little each frame. The history is stored pre-exposed, so the
    // resolve scales it by the exposures' ratio: the first frame after the change is then the frame of a renderer
    // that had the new exposure all along. Unscaled, the history is 4x the new frame and only the variance clip
    // pulls it back.
    runtime::Engine changing, steady;
    bench::buildAntiAliasingScene(changing, ecs::AntiAliasing::Taa);
    bench::buildAntiAliasingScene(steady, ecs::AntiAliasing::Taa);
    auto a = render::Renderer::create(measured()), b = render::Renderer::create(measured());
    ASSERT_TRUE(a && b);
    constexpr float kBefore = 6.0f, kAfter = 8.0f;
    for (int f = 0; f < 8; ++f) {
        (void)frame(**a, changing, nullptr, false, kBefore);
        (void)frame(**b, steady, nullptr, false, kAfter);
    }
    const content::ImageRgba8 changed = frame(**a, changing, nullptr, false, kAfter), reference = frame(**b, steady, nullptr, false, kAfter);
    ASSERT_EQ(changed.pixels.size(), reference.pixels.size());
    double error = 0.0;
    int worst = 0;
    for (std::size_t i = 0; i < changed.pixels.size(); ++i) {
        if (i % 4 == 3) continue;
        const int d = std::abs(int(changed.pixels[i]) - int(reference.pixels[i]));
        error += d / 255.0 / double(changed.pixels.size() * 3 / 4);
        worst = std::max(worst, d);
    }
    // Measured: mean 0.00087, worst 20 / 255 (jitter phases differ between the two renderers' histories: the
    // steady one never had a brighter frame); with the history unscaled (the bug 15dc137 fixed) 0.0354 and 71.
    EXPECT_LT(error, 0.002);
    EXPECT_LT(worst, 32);
}

TEST_F(TaaTest, HardCasesACameraPanAndSubpixelLights) {
    // facet bench aa's hard cases: the camera panning a pixel a frame over the bars (every pixel reprojected by
    // its depth), and sub-pixel lights (2 cm, 2000 nits, half a pixel) with the square moving over them and with
    // the camera panning. Each against none and FXAA, at rest after 16 frames and over 16 frames of motion.
    struct Case {
        const char* name;
        bench::AntiAliasingCase which;
    };
    for (const Case& c : {Case{"bars, camera panning", {false, true}}, Case{"lights, square moving", {true, false}},
                          Case{"lights, camera panning", {true, true}}}) {
        SCOPED_TRACE(c.name);
        const bench::AntiAliasingReferences refs = bench::antiAliasingReferences(kWidth, kHeight, 16, kStep, c.which);
        ASSERT_FALSE(refs.atRest.empty());
        const auto none = bench::measureAntiAliasing(measured(), ecs::AntiAliasing::None, refs, 16, kStep, c.which);
        const auto fxaa = bench::measureAntiAliasing(measured(), ecs::AntiAliasing::Fxaa, refs, 16, kStep, c.which);
        const auto taa = bench::measureAntiAliasing(measured(), ecs::AntiAliasing::Taa, refs, 16, kStep, c.which);
        ASSERT_EQ(taa.inMotion.size(), 16u);
        // Measured (one run of facet bench aa): bars panning: none 0.0188, FXAA 0.0118, TAA 0.0110 (worst 0.0125);
        // lights: at rest none 0.0042, FXAA 0.0021, TAA 0.0015; square moving TAA 0.0030 (worst 0.0044; 0.0038
        // before the floor was dropped behind moving meshes: the square's ghost over black); panning TAA 0.0034
        // (worst 0.0042): a light's accumulated history is clipped to the floor whenever the frame's sample misses
        // it, so in motion FXAA (0.0020) beats TAA on sub-pixel lights. TAA always beats none.
        EXPECT_LT(mean(taa.inMotion), 0.9 * mean(none.inMotion));
        if (c.which.subpixelLights) {
            EXPECT_LT(taa.atRest[15], 0.0017);
            EXPECT_LT(taa.atRest[15], 0.8 * fxaa.atRest[15]);
            EXPECT_LT(mean(taa.inMotion), c.which.panCamera ? 0.0037 : 0.0033);
        } else {
            EXPECT_LT(mean(taa.inMotion), 0.0120);
            EXPECT_LT(mean(taa.inMotion), mean(fxaa.inMotion));
        }
    }
}

TEST_F(TaaTest, StillFramesOfTheCagesAndANormalMappedFloor) {
    // facet bench aa's still frames, each against its own 16x supersampled frame: the cages scene's thin SDF bars
    // and frames (at 96x54 to keep the test short), and a polished floor under a high-frequency normal map, with
    // and without specular anti-aliasing.
    using AA = render::RendererSettings::AntiAliasing;
    const auto errors = [](const std::function<bool(runtime::Engine&)>& load, int w, int h) {
        const render::RendererSettings base = test::sized(w, h);
        const std::vector<double> reference = bench::supersampledStill(load, base);
        std::vector<double> e;
        for (const auto& [aa, specular] : {std::pair{AA::None, false}, std::pair{AA::Fxaa, false}, std::pair{AA::Taa, false}, std::pair{AA::None, true}}) {
            render::RendererSettings s = base;
            s.antiAliasing = aa;
            s.specularAntiAliasing = specular;
            e.push_back(bench::stillFrameError(load, s, reference));
        }
        return e;
    };
    const auto cages = errors([](runtime::Engine& e) { return bool(e.loadScene("cages")); }, 96, 54);
    const auto floor = errors(
        [](runtime::Engine& e) {
            bench::buildNormalMappedFloor(e, ecs::AntiAliasing::None);
            return true;
        },
        kWidth, kHeight);
    // Measured: cages none 0.0185, FXAA 0.0156, TAA 0.0117 (specular AA changes nothing: the SDF march has none).
    EXPECT_LT(cages[2], 0.0125);
    EXPECT_LT(cages[2], 0.7 * cages[0]);
    EXPECT_LT(cages[1], cages[0]);
    // Measured: floor none 0.0052, FXAA 0.0056, TAA 0.0055: what differs from the supersampled frame is not
    // aliasing but the highlight's shape (the mip chain averages the bumps flat, so the highlight is tighter than
    // the supersampled one, in every frame alike), which no resolve can fix. Geometric specular AA makes it
    // worse, 0.0191: the screen-space derivatives of the mapped normal change from pixel to pixel and sparkle.
    // A known limit (docs/architecture.md, "Temporal anti-aliasing"); the bound guards against it growing.
    EXPECT_LT(floor[0], 0.0058);
    EXPECT_LT(floor[2], 0.0060);
    EXPECT_LT(floor[3], 0.021);
}

TEST_F(TaaTest, MovingSdfShapesGetMotionVectors) {
    // The square made an SDF box, moving a pixel a frame over the bars: `taa sdf motion` writes its surface
    // pixels' motion (found from the depth by the root's distance), so the history follows it as a mesh's does.
    const bench::AntiAliasingCase sdf{false, false, true};
    const bench::AntiAliasingReferences refs = bench::antiAliasingReferences(kWidth, kHeight, 8, kStep, sdf);  // 8 frames: marched at 4x
    ASSERT_FALSE(refs.atRest.empty());
    const auto fxaa = bench::measureAntiAliasing(measured(), ecs::AntiAliasing::Fxaa, refs, 16, kStep, sdf);
    for (const auto path : {render::RenderPath::Forward, render::RenderPath::Deferred}) {
        SCOPED_TRACE(int(path));
        render::RendererSettings settings = measured();
        settings.path = path;
        const auto taa = bench::measureAntiAliasing(settings, ecs::AntiAliasing::Taa, refs, 16, kStep, sdf);
        ASSERT_EQ(taa.inMotion.size(), 8u);
        // Measured over 8 frames, both paths: 0.0073 in motion, worst 0.0081 (FXAA 0.0124); without the SDF motion
        // vectors (the history reprojected by the camera alone and left to the clip) 0.0132, worst 0.0177. facet bench aa's
        // 16 frames: 0.0080 against 0.0158 without; a mesh square 0.0067.
        EXPECT_LT(mean(taa.inMotion), 0.0080);
        EXPECT_LT(*std::max_element(taa.inMotion.begin(), taa.inMotion.end()), 0.0090);
        EXPECT_LT(mean(taa.inMotion), 0.7 * mean(fxaa.inMotion));
    }
    // The pass runs only while a root moves.
    runtime::Engine engine;
    const ecs::Entity box = bench::buildAntiAliasingScene(engine, ecs::AntiAliasing::Taa, {.sdfSquare = true});
    auto renderer = render::Renderer::create(measured());
    ASSERT_TRUE(renderer);
    render::FrameStats stats;
    for (int f = 0; f < 3; ++f) (void)frame(**renderer, engine, &stats);
    EXPECT_FALSE(hasPass(stats, "taa sdf motion"));
    engine.registry().patch<ecs::Transform>(box, [](ecs::Transform& t) { t.translation.x = 0.05f; });
    (void)frame(**renderer, engine, &stats);
    EXPECT_TRUE(hasPass(stats, "taa sdf motion"));
    EXPECT_FALSE(hasPass(stats, "taa motion")) << "no mesh moved";
}
