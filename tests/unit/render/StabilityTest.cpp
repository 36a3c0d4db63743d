// Numerical hard cases: the hard-cases scene (roughness 0 and 1, grazing silhouettes, a light lying on the
// floor) re-rendered 1e5 m from the origin, at 1e-4 and 1e4 scale, and at 1e-6 and 1e6 intensity with the
// exposure compensated, must match the plain render; a zero-length normal-map texel must not produce NaN.
// Every render's HDR buffer is checked for NaN/Inf.
#include <gtest/gtest.h>

#include <cmath>

#include <facet/content/Image.hpp>
#include <facet/ecs/Components.hpp>
#include <facet/ecs/Hierarchy.hpp>
#include <facet/runtime/SceneRenderer.hpp>

#include "GlTestContext.hpp"
#include "RenderScene.hpp"
#include "ImageCompare.hpp"
#include "TempDir.hpp"

using namespace facet;

namespace {
class StabilityTest : public test::GlTest {};

const std::string kScene = std::string(FACET_SOURCE_DIR) + "/tests/scenes/hard_cases.json";

struct Variant {
    float scale = 1.0f;
    vec3 offset{0.0f};
    float intensity = 1.0f;  // multiplies every light and the sky; the exposure is compensated
    // Snap positions to where they land `snapTo` metres away (a float there has coarser steps), but render at the
    // origin: the reference for a far-away render, so that only the renderer's precision is compared, not the
    // scene's own placement precision at that distance.
    vec3 snapTo{0.0f};
};

struct Frame {
    content::ImageRgba8 color;
    content::ImageRgbaF hdr;
};

Frame renderVariant(const Variant& v, render::RenderPath path = render::RenderPath::Forward) {
    runtime::Engine engine;
    EXPECT_TRUE(engine.loadScene(kScene));
    auto& r = engine.registry();
    // Scale and move the whole scene about the world origin; keep illuminance (inverse square) and exposure.
    r.each<ecs::Transform>([&](ecs::Entity e, ecs::Transform& t) {
        if (!ecs::parentOf(r, e).isNull()) return;
        t.translation = t.translation * v.scale + v.offset;
        t.translation = (t.translation + v.snapTo) - v.snapTo;
        if (!r.has<ecs::Camera>(e)) t.scale *= v.scale;
        r.markChanged<ecs::Transform>(e);
    });
    r.each<ecs::Camera>([&](ecs::Entity, ecs::Camera& c) { c.nearPlane *= v.scale; });
    r.each<ecs::Light>([&](ecs::Entity, ecs::Light& l) {
        l.range *= v.scale;
        l.intensity *= v.scale * v.scale * v.intensity;
    });
    r.each<ecs::Environment>([&](ecs::Entity, ecs::Environment& env) { env.intensity *= v.intensity; });
    runtime::SceneRenderOptions options;
    options.readHdr = true;
    // The scene camera's EV100 (f/2, 1/100 s, ISO 400) = log2(4 / 0.01 * 100 / 400), shifted by the intensity.
    options.ev100Override = float(std::log2(100.0) + std::log2(double(v.intensity)));
    auto result = test::renderScene(engine, test::sized(160, 90, path), options);
    return {std::move(result.color), std::move(result.hdr)};
}

void expectFinite(const content::ImageRgbaF& hdr) {
    std::size_t bad = 0;
    for (float v : hdr.pixels) bad += !std::isfinite(v);
    EXPECT_EQ(bad, 0u) << "non-finite HDR values";
}

// The frames match within the golden tolerance and no pixel differs by more than `maxError` /255 (the measured
// worst, which docs/testing.md quotes).
void expectSameImage(const Frame& actual, const Frame& reference, int maxError) {
    expectFinite(actual.hdr);
    const auto cmp = test::compareImages(actual.color, reference.color, {});
    std::printf("%s\n", cmp.message.c_str());
    EXPECT_TRUE(cmp.match) << cmp.message;
    EXPECT_LE(cmp.maxError * 255.0, double(maxError)) << cmp.message;
}
}  // namespace

TEST_F(StabilityTest, FarFromTheOriginRendersLikeAtTheOrigin) {
    // 1e5 m: a float has 8 mm steps there, so the scene's own positions move by up to 4 mm; the reference is the
    // scene with the same snapped positions at the origin. Camera-relative rendering keeps the rest exact.
    const vec3 far(1e5f, 0.0f, -1e5f);
    for (render::RenderPath path : {render::RenderPath::Forward, render::RenderPath::ForwardPlus, render::RenderPath::Deferred}) {
        const Frame reference = renderVariant({.snapTo = far}, path);
        expectFinite(reference.hdr);
        expectSameImage(renderVariant({.offset = far}, path), reference, 0);  // measured: identical
    }
}

TEST_F(StabilityTest, TinyAndHugeScalesRenderLikeUnitScale) {
    const Frame reference = renderVariant({});
    expectSameImage(renderVariant({.scale = 1e-4f}), reference, 1);  // measured 0/255
    expectSameImage(renderVariant({.scale = 1e4f}), reference, 1);
}

TEST_F(StabilityTest, TinyAndHugeIntensitiesExposeLikeUnitIntensity) {
    const Frame reference = renderVariant({});
    expectSameImage(renderVariant({.intensity = 1e-6f}), reference, 2);  // measured 1/255
    expectSameImage(renderVariant({.intensity = 1e6f}), reference, 2);
}

TEST_F(StabilityTest, ZeroLengthNormalMapTexelsKeepTheGeometricNormal) {
    // A float normal map holding exactly 0.5 decodes to the zero vector, which normalize() would turn to NaN.
    test::TempDir dir;
    content::ImageRgbaF hole{2, 2, std::vector<float>(16, 0.5f)};
    ASSERT_TRUE(content::writeImage(dir / "hole.exr", hole, true));
    auto shade = [&](bool withMap, render::RenderPath path) {
        runtime::Engine engine;
        EXPECT_TRUE(engine.loadScene(kScene));
        auto& r = engine.registry();
        const TextureHandle map = *engine.assets().loadTexture("hole.exr", dir.path(), content::ColorSpace::Linear);
        r.each<ecs::Material>([&](ecs::Entity, ecs::Material& m) { m.normalTexture = withMap ? map : TextureHandle{}; });
        runtime::SceneRenderOptions options;
        options.readHdr = true;
        auto result = test::renderScene(engine, test::sized(160, 90, path), options);
        return Frame{std::move(result.color), std::move(result.hdr)};
    };
    for (render::RenderPath path : {render::RenderPath::Forward, render::RenderPath::ForwardPlus, render::RenderPath::Deferred})
        expectSameImage(shade(true, path), shade(false, path), 0);  // measured: identical
}

TEST_F(StabilityTest, BrightEmissionPlusLightingStaysFiniteOnEveryPath) {
    // Emission and lighting both at the fp16 ceiling: deferred adds them by blending, forward in the shader.
    // llvmpipe saturates an out-of-range fp16 blend at 65504 rather than producing Inf, so the test also checks
    // that no pre-exposed value exceeds the 64512 ceiling the shaders promise (which only the clamps guarantee).
    for (render::RenderPath path : {render::RenderPath::Forward, render::RenderPath::Deferred}) {
        runtime::Engine engine;
        auto& r = engine.registry();
        r.create(ecs::Transform{vec3(0, 0, 3)}, ecs::Camera{});
        ecs::Material hot;
        hot.emissive = vec3(1.0f);
        hot.emissiveStrength = 1e9f;
        hot.metallic = 0.0f;
        r.create(ecs::Transform{}, ecs::MeshRenderer{*engine.assets().loadMesh("builtin:sphere", {})}, hot);
        ecs::Light sun;
        sun.type = ecs::LightType::Directional;
        sun.intensity = 1e9f;
        r.create(ecs::Transform{}, sun);
        runtime::SceneRenderOptions options;
        options.readHdr = true;
        options.ev100Override = -4.0f;
        const content::ImageRgbaF hdr = test::renderScene(engine, test::sized(32, 18, path), options).hdr;
        expectFinite(hdr);
        const float exposure = 1.0f / (1.2f * std::exp2(-4.0f));  // readHdr() undoes the pre-exposure
        float brightest = 0.0f;
        for (std::size_t i = 0; i < hdr.pixels.size(); ++i)
            if (i % 4 != 3) brightest = std::max(brightest, hdr.pixels[i] * exposure);
        EXPECT_LE(brightest, 64512.0f * 1.001f) << (path == render::RenderPath::Deferred ? "deferred" : "forward");
        EXPECT_GT(brightest, 30000.0f) << "the scene does reach the ceiling";
    }
}
