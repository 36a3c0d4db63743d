// Screen-space reflections (ReflectionPass, ssr/trace.frag) against independent answers: a perfect mirror against
// the rasterised mirror image of the scene (what an exact ray trace of a planar mirror shows), the glossy floors
// of a roughness sweep against the reference path tracer with the IBL-only frame's error beside them, and the
// switches that must leave the frame exactly as it was without reflections.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <facet/bench/BenchScenes.hpp>
#include <facet/ecs/Components.hpp>
#include <facet/runtime/SceneRenderer.hpp>

#include "GlTestContext.hpp"
#include "ReferenceOfEngine.hpp"
#include "RenderScene.hpp"

using namespace facet;

namespace {

using test::hasPass;

class ReflectionsAgainstReferenceTest : public test::GlTest {};

constexpr int kWidth = 160, kHeight = 90;

struct Frame {
    content::ImageRgbaF hdr;
    render::FrameStats stats;
};

Frame realTime(const bench::ReflectionScene& scene, render::RendererSettings settings) {
    runtime::Engine engine;
    bench::buildReflectionScene(engine, scene);
    runtime::SceneRenderOptions options;
    options.readHdr = true;
    runtime::SceneRenderResult r = test::renderScene(engine, settings, options);
    return {std::move(r.hdr), r.frames.empty() ? render::FrameStats{} : r.frames.back()};
}

float channel(const content::ImageRgbaF& im, int x, int y, int c) {
    return im.pixels[4 * (std::size_t(y) * std::size_t(im.width) + std::size_t(x)) + std::size_t(c)];
}

// Which sphere (0 red, 1 green, 2 blue; -1 none) a pixel of the emissive scenes shows: its brightest channel,
// where that channel holds more than half the sphere's radiance.
int sphereAt(const content::ImageRgbaF& im, int x, int y) {
    int best = -1;
    float brightest = 500.0f;
    for (int c = 0; c < 3; ++c)
        if (channel(im, x, y, c) > brightest) brightest = channel(im, x, y, c), best = c;
    return best;
}

// A reflection frame of an emissive reflection scene against its exact mirror image (the scene mirrored below a
// missing floor), over the floor pixels of `scene`: per sphere (0 red, 1 green, 2 blue; `spheres` of them) the
// pixels each image shows it in, how far apart their centroids lie across the image; reflected pixels with no
// pixel of the mirror image within 1 px (outside), and the mirror image's with no reflected one (missing).
struct MirrorComparison {
    int outside = 0, missing = 0, pixels = 0;
    int got[3] = {0, 0, 0}, wanted[3] = {0, 0, 0};
    double centroidAcross[3] = {0, 0, 0};
};
MirrorComparison compareWithMirrorImage(const content::ImageRgbaF& mirror, const content::ImageRgbaF& exact, const bench::ReflectionScene& scene,
                                        int spheres) {
    MirrorComparison m;
    for (int s = 0; s < spheres; ++s) {
        double sx[2] = {0, 0}, n[2] = {0, 0};
        for (int y = 1; y < kHeight - 1; ++y)
            for (int x = 1; x < kWidth - 1; ++x) {
                if (!bench::reflectionSceneFloorPixel(scene, x, y, kWidth, kHeight)) continue;
                const bool got = sphereAt(mirror, x, y) == s, want = sphereAt(exact, x, y) == s;
                if (got) sx[0] += x, n[0] += 1;
                if (want) sx[1] += x, n[1] += 1;
                // Within 1 px: a pixel of one image has a pixel of the other among its 3x3 neighbours.
                auto near = [&](const content::ImageRgbaF& other) {
                    for (int dy = -1; dy <= 1; ++dy)
                        for (int dx = -1; dx <= 1; ++dx)
                            if (sphereAt(other, x + dx, y + dy) == s) return true;
                    return false;
                };
                if (got && !near(exact)) ++m.outside;
                if (want && !near(mirror)) ++m.missing;
                m.pixels += want;
            }
        m.got[s] = int(n[0]);
        m.wanted[s] = int(n[1]);
        m.centroidAcross[s] = n[0] > 0 && n[1] > 0 ? std::abs(sx[0] / n[0] - sx[1] / n[1]) : 1e9;
    }
    return m;
}

}  // namespace

TEST_F(ReflectionsAgainstReferenceTest, AMirrorFloorReflectsWhereTheMirrorImageIs) {
    // The emissive spheres over a roughness-0 metal floor, against the same camera looking at the spheres
    // mirrored below the floor with no floor at all: for a planar mirror that is the exact reflection. Over the
    // floor pixels, each reflected sphere's pixels must lie within 1 px of the mirror image's and its centroid
    // across the image within half a pixel; with the floor a mesh and an SDF plane (SDF reflectors), from the
    // previous frame's colour and from this frame's (measured the same: 0.21, 0.11, 0.32 px; 13 missing). At half
    // resolution (a ray per 2x2 pixels from the lower-left one) the edges stay within 1 px and the centroids
    // move by up to 0.83 px (that bias is why it is not the default). The resolve (a joint bilateral over the
    // rays around each pixel) brings half resolution's centroids to 0.21 / 0.06 / 0.39 px, with 1 of 782 pixels
    // past 1 px (its edge is soft over about a pixel: 58% of a sphere's radiance where the mirror image has
    // none); at full resolution it changes nothing measurable (0.21 / 0.13 / 0.32). Jittered half-resolution
    // starts with the resolve measured 0.46 / 0.08 / 0.45 px and 2 pixels past 1 px: a 3x3 spatial filter does
    // not average a per-block choice away (that needs accumulation over frames), so jitter is off by default.
    struct Case {
        render::RenderPath path;
        bool sdfFloor, half, thisFrame = false, jitter = false, resolve = false;
        double centroid = 0.45;  // px, across
        int maxOutside = 0;      // reflected pixels farther than 1 px from the mirror image's
    };
    for (const Case& c : {Case{render::RenderPath::Forward, false, false}, Case{render::RenderPath::Deferred, false, false},
                          Case{render::RenderPath::Forward, true, false}, Case{render::RenderPath::Deferred, true, false},
                          Case{render::RenderPath::Forward, false, true}, Case{render::RenderPath::Forward, false, false, true},
                          Case{render::RenderPath::Deferred, false, false, true}, Case{render::RenderPath::Forward, true, false, true},
                          Case{render::RenderPath::Forward, false, false, false, false, true},
                          Case{render::RenderPath::Forward, false, true, false, false, true, 0.45, 1},
                          Case{render::RenderPath::Deferred, false, true, false, true, true, 0.5, 2}}) {
        const render::RenderPath path = c.path;
        SCOPED_TRACE(std::to_string(int(path)) + (c.sdfFloor ? " SDF floor" : " mesh floor") + (c.half ? ", half resolution" : "") +
                     (c.thisFrame ? ", this frame's colour" : ""));
        render::RendererSettings settings = test::sized(kWidth, kHeight, path);
        settings.reflections.halfResolution = c.half;
        if (c.thisFrame) settings.reflections.source = render::ReflectionSettings::Source::ThisFrame;
        settings.reflections.jitter = c.jitter;
        settings.reflections.resolve = c.resolve;
        const Frame mirror = realTime({0.0f, false, false, 1.0f, c.sdfFloor}, settings);
        const Frame exact = realTime({0.0f, false, true}, test::sized(kWidth, kHeight, path));
        ASSERT_EQ(mirror.hdr.width, kWidth);
        EXPECT_TRUE(hasPass(mirror.stats, "ssr trace"));
        const MirrorComparison m = compareWithMirrorImage(mirror.hdr, exact.hdr, {}, 3);
        for (int sphere = 0; sphere < 3; ++sphere) {
            ASSERT_GT(m.wanted[sphere], 40) << "sphere " << sphere << " is reflected in the floor";
            ASSERT_GT(m.got[sphere], m.wanted[sphere] / 2) << "sphere " << sphere;
            // Across: measured 0.21, 0.11 and 0.32 px (the same with the SDF floor). (Down the image the reflection lacks the rows next to the
            // contact, whose rays need the spheres' undersides, which the camera does not see: a screen-space
            // limit, not a misplacement; those rows fade to the IBL and move the vertical centroid 0.8-1.5 px.)
            EXPECT_LT(m.centroidAcross[sphere], c.half && !c.resolve ? 0.9 : c.centroid) << "sphere " << sphere;
        }
        const int outside = m.outside, missing = m.missing, pixels = m.pixels;
        // Measured: no reflected pixel farther than 1 px from the mirror image (forward and deferred), and 13 of
        // the image's 782 pixels (1.7%) without a reflected one within 1 px (the undersides above).
        EXPECT_LE(outside, c.maxOutside);
        EXPECT_LT(double(missing) / pixels, 0.025);  // half resolution: 17 of 782
    }
}

TEST_F(ReflectionsAgainstReferenceTest, SdfReflectedObjectsThinPolesAndTheScreenEdge) {
    // Hard cases on the mirror floor, each against its exact mirror image (forward and deferred): the spheres as
    // SDF shapes (reflected SDF surfaces, the mirror image of SDF spheres); a 6 cm pole, about a pixel wide (a
    // thin object: rays that pass behind it must not count as hits, so its reflection is no wider than its
    // mirror image); and the camera
    // turned 0.41 rad so the red sphere's reflection runs off the screen's left edge, where confidence fades over
    // the last 5% of the width (8 px): its reflected radiance next to the edge is a fraction of the mirror
    // image's, and the frame is finite.
    for (const auto path : {render::RenderPath::Forward, render::RenderPath::Deferred}) {
        SCOPED_TRACE(int(path));
        const render::RendererSettings settings = test::sized(kWidth, kHeight, path);
        bench::ReflectionScene sdf{0.0f, false, false};
        sdf.sdfSpheres = true;
        bench::ReflectionScene sdfExact = sdf;
        sdfExact.mirrored = true;
        const Frame sdfMirror = realTime(sdf, settings), sdfMirrorExact = realTime(sdfExact, settings);
        const MirrorComparison spheres = compareWithMirrorImage(sdfMirror.hdr, sdfMirrorExact.hdr, sdf, 3);
        for (int s = 0; s < 3; ++s) {
            EXPECT_GT(spheres.wanted[s], 40) << "SDF sphere " << s;
            EXPECT_LT(spheres.centroidAcross[s], 0.45) << "SDF sphere " << s;
        }
        // Measured: centroids 0.01 / 0.20 / 0.12 px; 30 of 820 reflected pixels past 1 px (3.7%), streaks in the
        // rows next to the contact: there the rays need the spheres' undersides, which mesh spheres leave as
        // misses (fading to the IBL) and the SDF march's depth lets some rays hit; 3 missing.
        EXPECT_LE(spheres.outside, 40);
        EXPECT_LT(double(spheres.missing) / spheres.pixels, 0.025);

        bench::ReflectionScene pole{0.0f, false, false};
        pole.pole = true;
        bench::ReflectionScene poleExact = pole;
        poleExact.mirrored = true;
        const MirrorComparison thin = compareWithMirrorImage(realTime(pole, settings).hdr, realTime(poleExact, settings).hdr, pole, 2);
        // Measured: the mirror image's 25 pixels, 14 reflected, none past 1 px (no streak), 8 missing (a
        // one-pixel-wide pole is where the walk's level-0 steps miss a crossing), centroid 0.00 px.
        EXPECT_GT(thin.wanted[1], 20) << "the pole is reflected";
        EXPECT_GE(thin.got[1], 12);
        EXPECT_EQ(thin.outside, 0) << "no streak beside or below the pole's reflection";
        EXPECT_LE(thin.missing, 10);
        EXPECT_LT(thin.centroidAcross[1], 0.45);

        bench::ReflectionScene turned{0.0f, false, false};
        turned.yaw = -0.41f;
        bench::ReflectionScene turnedExact = turned;
        turnedExact.mirrored = true;
        const Frame reflected = realTime(turned, settings), exact = realTime(turnedExact, settings);
        ASSERT_TRUE(std::all_of(reflected.hdr.pixels.begin(), reflected.hdr.pixels.end(), [](float v) { return std::isfinite(v); }));
        double nearEdge = 0.0, nearEdgeExact = 0.0, inside = 0.0, insideExact = 0.0;
        for (int y = 0; y < kHeight; ++y)
            for (int x = 0; x < 24; ++x) {
                if (!bench::reflectionSceneFloorPixel(turned, x, y, kWidth, kHeight)) continue;
                const double got = channel(reflected.hdr, x, y, 0), want = channel(exact.hdr, x, y, 0);
                if (x < 2) nearEdge += got, nearEdgeExact += want;
                if (x >= 10) inside += got, insideExact += want;
            }
        // Measured: 1.2% of the mirror image's radiance in the two columns at the edge, 88% from column 10 on.
        ASSERT_GT(nearEdgeExact, 0.0) << "the red sphere's mirror image reaches the edge";
        ASSERT_GT(insideExact, 0.0);
        EXPECT_LT(nearEdge, 0.3 * nearEdgeExact) << "faded at the edge";
        EXPECT_GT(inside, 0.6 * insideExact) << "whole a few pixels in";
    }
}

TEST_F(ReflectionsAgainstReferenceTest, GlossyFloorsAgreeWithTheReferenceBetterThanTheEnvironmentAlone) {
    // The lit spheres over metal floors of roughness 0 to 0.5, against the reference tracer with two bounces
    // (camera, floor, what the floor reflects lit directly: the one-bounce specular that SSR models), over the
    // floor pixels. Beside it the error of the frame without reflections (the IBL alone, which reflects the sky
    // where the spheres are). Relative mean absolute error, rgb, forward path, full and half resolution.
    const float roughnesses[] = {0.0f, 0.25f, 0.5f};
    // Measured (64 reference samples): SSR 0.046 / 0.065 / 0.104 against the IBL alone's 0.086 / 0.092 / 0.109.
    // Without the cutoff the two meet at roughness 0.6 (0.108 / 0.108) and SSR is worse above it (0.095 against
    // 0.093 at 0.75, 0.064 against 0.062 at 0.9): ReflectionSettings::roughnessCutoff's 0.6. Half resolution
    // (a ray per 2x2 pixels) measured 0.045 / 0.065 / 0.105: on these floors the error is the full frame's.
    // This frame's lit colour as the source (ReflectionSettings::Source::ThisFrame): 0.046 / 0.065 / 0.104.
    // Resolved (ssr/resolve.frag): 0.046 / 0.064 / 0.104; at half resolution 0.047 / 0.064 / 0.104, jittered
    // 0.048 / 0.064 / 0.104.
    const double bounds[] = {0.05, 0.07, 0.11};
    for (int i = 0; i < 3; ++i) {
        SCOPED_TRACE(roughnesses[i]);
        const bench::ReflectionScene scene{roughnesses[i], true, false};
        runtime::Engine engine;
        bench::buildReflectionScene(engine, scene);
        auto ref = test::referenceOf(engine, kWidth, kHeight, 64, true, 2);
        ASSERT_TRUE(ref) << ref.error().toString();
        render::RendererSettings settings = test::sized(kWidth, kHeight);
        const Frame ssr = realTime(scene, settings);
        settings.reflections.halfResolution = true;
        const Frame half = realTime(scene, settings);
        settings.reflections.halfResolution = false;
        settings.reflections.source = render::ReflectionSettings::Source::ThisFrame;
        const Frame thisFrame = realTime(scene, settings);
        settings.reflections.source = render::ReflectionSettings::Source::PreviousFrame;
        settings.reflections.resolve = true;
        const Frame resolved = realTime(scene, settings);
        settings.reflections.halfResolution = true;
        const Frame halfResolved = realTime(scene, settings);
        settings.reflections.jitter = true;
        const Frame halfJittered = realTime(scene, settings);
        EXPECT_LT(bench::reflectionSceneFloorError(scene, resolved.hdr, ref->radiance), bounds[i]) << "resolved";
        EXPECT_LT(bench::reflectionSceneFloorError(scene, halfResolved.hdr, ref->radiance), bounds[i]) << "half resolution, resolved";
        EXPECT_LT(bench::reflectionSceneFloorError(scene, halfJittered.hdr, ref->radiance), bounds[i]) << "half resolution, jittered, resolved";
        settings.reflections.enabled = false;
        const Frame ibl = realTime(scene, settings);
        const double ssrError = bench::reflectionSceneFloorError(scene, ssr.hdr, ref->radiance);
        const double halfError = bench::reflectionSceneFloorError(scene, half.hdr, ref->radiance);
        const double iblError = bench::reflectionSceneFloorError(scene, ibl.hdr, ref->radiance);
        EXPECT_GE(ssrError, 0.0);
        EXPECT_LT(ssrError, bounds[i]);
        EXPECT_LT(halfError, bounds[i]) << "half resolution";
        EXPECT_LT(ssrError, iblError);
        EXPECT_LT(bench::reflectionSceneFloorError(scene, thisFrame.hdr, ref->radiance), bounds[i]) << "this frame's colour";
        // Halos: the blurred levels of the colour pyramid mix a sphere's silhouette with what lies beside it on
        // screen, so on a rough floor a reflected edge carries a halo about the cone's footprint wide. Measured
        // where it lives: over the floor pixels within 2 px of where a perfect mirror's image of a sphere begins
        // or ends (from the geometry), beside the same band's error with the IBL alone and SSR's over the rest.
        if (roughnesses[i] > 0.0f) {
            auto hit = [&](int x, int y) { return bench::reflectionSceneMirrorHit(scene, x, y, kWidth, kHeight); };
            auto band = [&](int x, int y) {
                const bool own = hit(x, y);
                for (int dy = -2; dy <= 2; ++dy)
                    for (int dx = -2; dx <= 2; ++dx)
                        if (hit(std::clamp(x + dx, 0, kWidth - 1), std::clamp(y + dy, 0, kHeight - 1)) != own) return true;
                return false;
            };
            const double ssrBand = bench::reflectionSceneFloorError(scene, ssr.hdr, ref->radiance, band);
            const double iblBand = bench::reflectionSceneFloorError(scene, ibl.hdr, ref->radiance, band);
            const double ssrRest = bench::reflectionSceneFloorError(scene, ssr.hdr, ref->radiance, [&](int x, int y) { return !band(x, y); });
            // Measured: in the band 0.281 / 0.139 (roughness 0.25 / 0.5), 5.6x / 1.4x the rest of the floor's 0.050
            // / 0.102, and below the IBL alone's 0.415 / 0.169 there: the halo is what remains, but it never makes a
            // silhouette worse than no reflections.
            EXPECT_LT(ssrBand, roughnesses[i] < 0.3f ? 0.30 : 0.15);
            EXPECT_LT(ssrBand, iblBand);
            EXPECT_LT(ssrRest, ssrBand);
        }
    }
}

namespace {

bool finite(const content::ImageRgbaF& im) {
    for (float v : im.pixels)
        if (!std::isfinite(v)) return false;
    return !im.pixels.empty();
}

// Relative mean absolute difference of two frames of the reflection scene over its floor pixels (rgb).
double floorDifference(const content::ImageRgbaF& a, const content::ImageRgbaF& b) {
    return bench::reflectionSceneFloorError(bench::ReflectionScene{}, a, b);
}

}  // namespace

TEST_F(ReflectionsAgainstReferenceTest, SwitchingReflectionsOffLeavesTheFrameAsItWas) {
    // The camera's switch and the renderer's each give the frame of a scene without reflections, bit for bit,
    // with no reflection pass declared; on every path.
    for (const auto path : {render::RenderPath::Forward, render::RenderPath::ForwardPlus, render::RenderPath::Deferred}) {
        SCOPED_TRACE(int(path));
        render::RendererSettings settings = test::sized(kWidth, kHeight, path);
        runtime::Engine cameraOff;
        bench::buildReflectionScene(cameraOff, {0.1f, true, false});
        cameraOff.registry().each<ecs::Camera>([](ecs::Entity, ecs::Camera& camera) { camera.screenSpaceReflections = false; });
        runtime::SceneRenderOptions options;
        options.readHdr = true;
        const runtime::SceneRenderResult off = test::renderScene(cameraOff, settings, options);
        const Frame on = realTime({0.1f, true, false}, settings);
        render::RendererSettings thisFrameSettings = settings;
        thisFrameSettings.reflections.source = render::ReflectionSettings::Source::ThisFrame;
        const Frame thisFrame = realTime({0.1f, true, false}, thisFrameSettings);
        const runtime::SceneRenderResult thisFrameOff = test::renderScene(cameraOff, thisFrameSettings, options);
        settings.reflections.enabled = false;
        const Frame disabled = realTime({0.1f, true, false}, settings);
        ASSERT_FALSE(off.frames.empty());
        for (const auto* stats : {&off.frames.back(), &disabled.stats})
            for (const auto& p : stats->passes) EXPECT_FALSE(p.name.starts_with("ssr")) << p.name;
        EXPECT_TRUE(hasPass(on.stats, "ssr trace") && hasPass(on.stats, "ssr hi-z") && hasPass(on.stats, "ssr history"));
        EXPECT_EQ(off.hdr.pixels, disabled.hdr.pixels);
        EXPECT_EQ(thisFrameOff.hdr.pixels, disabled.hdr.pixels) << "this frame's source, the camera's switch off";
        EXPECT_GT(floorDifference(on.hdr, disabled.hdr), 0.02) << "the reflections change the floor";
        EXPECT_TRUE(hasPass(thisFrame.stats, "ssr colour") && hasPass(thisFrame.stats, "ssr trace") &&
                    hasPass(thisFrame.stats, "ssr composite") && !hasPass(thisFrame.stats, "ssr history"));
        EXPECT_GT(floorDifference(thisFrame.hdr, disabled.hdr), 0.02) << "this frame's source";
    }
}

TEST_F(ReflectionsAgainstReferenceTest, ReflectionsHoldAtEveryScaleAndStayFinite) {
    // The mirror scene at 1 mm and at 10 km (scaled by 1e-3 and 1e4) renders as at 1 m (the thickness is
    // relative, the march in screen space), finite on every path; and a camera inside a mirrored box, which every ray hits from inside, and a
    // camera 1 cm over a glossy floor (grazing rays) stay finite.
    for (const auto path : {render::RenderPath::Forward, render::RenderPath::Deferred}) {
        SCOPED_TRACE(int(path));
        const render::RendererSettings settings = test::sized(kWidth, kHeight, path);
        const Frame unit = realTime({0.0f, true, false, 1.0f}, settings);
        for (const float scale : {1e-3f, 1e4f}) {
            SCOPED_TRACE(scale);
            render::RendererSettings scaledSettings = settings;
            scaledSettings.reflections.maxDistance *= scale;  // the only length in the settings
            const Frame scaled = realTime({0.0f, true, false, scale}, scaledSettings);
            EXPECT_TRUE(finite(scaled.hdr));
            // Measured: 2e-7 at 1 mm, 3e-7 at 10 km (with the 1e4 m default ray length instead, 0.031: the
            // reflections 1e4-4e5 m away fade out as they should).
            EXPECT_LT(floorDifference(scaled.hdr, unit.hdr), 1e-6);
        }
        runtime::Engine box;
        ecs::Camera camera{1.2f, 0.05f};
        camera.screenSpaceReflections = true;
        box.registry().create(ecs::Transform{vec3(0.0f, 0.0f, 0.0f), glm::angleAxis(0.4f, vec3(0, 1, 0))}, camera);
        ecs::Material mirror;
        mirror.roughness = 0.05f;
        mirror.doubleSided = true;
        box.registry().create(ecs::Transform{vec3(0.0f), quat(1, 0, 0, 0), vec3(6.0f)},
                              ecs::MeshRenderer{*box.assets().loadMesh("builtin:cube", {})}, mirror);
        ecs::Material white;
        white.metallic = 0.0f;
        box.registry().create(ecs::Transform{vec3(0.5f, -0.5f, -1.5f), quat(1, 0, 0, 0), vec3(0.4f)},
                              ecs::MeshRenderer{*box.assets().loadMesh("builtin:sphere", {})}, white);
        ecs::Light lamp;
        lamp.intensity = 50.0f;
        box.registry().create(ecs::Transform{vec3(0.0f, 2.0f, 0.0f)}, lamp);
        runtime::SceneRenderOptions options;
        options.readHdr = true;
        const runtime::SceneRenderResult inside = test::renderScene(box, settings, options);
        EXPECT_TRUE(finite(inside.hdr));
        runtime::Engine grazing;
        bench::buildReflectionScene(grazing, {0.2f, true, false});
        std::vector<ecs::Entity> cameras;
        grazing.registry().query<ecs::Transform>().with<ecs::Camera>().each([&](ecs::Entity e, ecs::Transform&) { cameras.push_back(e); });
        for (const ecs::Entity e : cameras)
            grazing.registry().patch<ecs::Transform>(e, [](ecs::Transform& t) { t = ecs::Transform{vec3(0.0f, 0.01f, 5.0f), quat(1, 0, 0, 0)}; });
        const runtime::SceneRenderResult low = test::renderScene(grazing, settings, options);
        EXPECT_TRUE(finite(low.hdr));
    }
}

TEST_F(ReflectionsAgainstReferenceTest, AMovingCameraReflectsThePreviousFrameReprojected) {
    // The default colour source is the previous frame, reprojected with the camera's motion: a frame after the
    // camera moved 40 cm sideways and turned 0.08 rad (about 10 px) reflects as a still frame at the new place
    // does, but for what the previous frame did not see. From this frame's colour the motion changes nothing.
    const auto frameAt = [](render::Renderer& renderer, runtime::Engine& engine, const vec3& position, float yaw) {
        std::vector<ecs::Entity> cameras;
        engine.registry().query<ecs::Transform>().with<ecs::Camera>().each([&](ecs::Entity e, ecs::Transform&) { cameras.push_back(e); });
        for (const ecs::Entity e : cameras)
            engine.registry().patch<ecs::Transform>(e, [&](ecs::Transform& t) {
                t.translation = position;
                t.rotation = glm::angleAxis(yaw, vec3(0, 1, 0)) * glm::angleAxis(-0.22f, vec3(1, 0, 0));
            });
        engine.update(1.0 / 60.0);
        render::ExtractSettings es;
        es.aspect = float(kWidth) / float(kHeight);
        const auto stats = renderer.render(render::extractRenderWorld(engine.registry(), es), engine.assets());
        EXPECT_TRUE(stats) << stats.error().toString();
        return renderer.readHdr();
    };
    const render::RendererSettings settings = test::sized(kWidth, kHeight);
    const vec3 start(0.0f, 1.3f, 5.0f), moved(0.4f, 1.3f, 5.0f);
    runtime::Engine engine;
    bench::buildReflectionScene(engine, {0.0f, true, false});
    auto renderer = render::Renderer::create(settings);
    ASSERT_TRUE(renderer);
    (void)frameAt(**renderer, engine, start, 0.0f);
    const content::ImageRgbaF afterMotion = frameAt(**renderer, engine, moved, 0.08f);
    auto still = render::Renderer::create(settings);
    ASSERT_TRUE(still);
    (void)frameAt(**still, engine, moved, 0.08f);  // as many frames before it as the moving camera had
    const content::ImageRgbaF atRest = frameAt(**still, engine, moved, 0.08f);
    render::RendererSettings off = settings;
    off.reflections.enabled = false;
    auto without = render::Renderer::create(off);
    ASSERT_TRUE(without);
    const content::ImageRgbaF noReflections = frameAt(**without, engine, moved, 0.08f);
    ASSERT_TRUE(finite(afterMotion));
    const double motion = floorDifference(afterMotion, atRest), reflections = floorDifference(noReflections, atRest);
    // Measured: 0.0041 of the floor's radiance, against the 0.054 that the reflections add; reading the history
    // at the hit's place in this frame instead (no reprojection) made it 0.0105.
    EXPECT_LT(motion, 0.005);
    EXPECT_GT(reflections, 0.04);
    // From this frame's colour there is nothing to reproject: after the motion the frame is the still one's.
    render::RendererSettings thisFrame = settings;
    thisFrame.reflections.source = render::ReflectionSettings::Source::ThisFrame;
    auto moving = render::Renderer::create(thisFrame), resting = render::Renderer::create(thisFrame);
    ASSERT_TRUE(moving && resting);
    (void)frameAt(**moving, engine, start, 0.0f);
    const content::ImageRgbaF thisAfterMotion = frameAt(**moving, engine, moved, 0.08f);
    const content::ImageRgbaF thisAtRest = frameAt(**resting, engine, moved, 0.08f);
    ASSERT_TRUE(finite(thisAfterMotion));
    EXPECT_LT(floorDifference(thisAfterMotion, thisAtRest), 1e-6);
    // At rest the two sources differ by the reflections that the previous frame's colour holds and this frame's
    // lit colour does not yet (the spheres' own reflections of the floor): measured 0.0013 of the floor's radiance.
    EXPECT_LT(floorDifference(thisAtRest, atRest), 0.002);
}
