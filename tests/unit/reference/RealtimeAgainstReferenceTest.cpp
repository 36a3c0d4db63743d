// The real-time renderer against the reference path tracer, per technique where it can be isolated. Direct light
// from punctual lights, unshadowed, with multiscatter compensation off (the reference is single-scattering): what
// the two should agree on up to the pixel filter (the real-time frame takes one sample per pixel centre, the
// reference a box filter) and the reference's noise. Bounds sit just above what was measured (comments).
#include <gtest/gtest.h>

#include <facet/content/Flip.hpp>
#include <facet/content/ImageMetrics.hpp>
#include <facet/ecs/Components.hpp>
#include <facet/reference/PathTracer.hpp>
#include <facet/render/extract/ExtractRenderWorld.hpp>
#include <facet/runtime/SceneRenderer.hpp>

#include "GlTestContext.hpp"
#include "ReferenceOfEngine.hpp"
#include "RenderScene.hpp"

using namespace facet;

namespace {

class RealtimeAgainstReferenceTest : public test::GlTest {};

// A 5 x 3 grid of spheres (roughness across, metallic down) on a ground, under a point light, a spot and a
// directional light, none casting shadows; no environment. The spheres are meshes or SDF spheres.
void buildDirectLightScene(runtime::Engine& engine, bool sdfSpheres = false) {
    auto& r = engine.registry();
    r.create(ecs::Transform{vec3(0, 0.4f, 7.5f)}, ecs::Camera{0.75f, 0.1f, 2.0f, 1.0f / 60.0f, 100.0f});
    const MeshHandle sphere = *engine.assets().loadMesh("builtin:sphere", {});
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 5; ++col) {
            ecs::Material m;
            m.baseColorFactor = vec4(0.9f, 0.55f, 0.35f, 1.0f);
            m.metallic = float(row) * 0.5f;
            m.roughness = 0.1f + 0.2f * float(col);
            const vec3 at(1.2f * float(col - 2), 1.2f * float(1 - row), 0.0f);
            if (sdfSpheres) {
                ecs::SdfShape shape;
                shape.size = vec3(0.5f);
                shape.castsShadows = false;
                r.create(ecs::Transform{at}, shape, m);
            } else {
                r.create(ecs::Transform{at, quat(1, 0, 0, 0), vec3(0.5f)}, ecs::MeshRenderer{sphere, false}, m);
            }
        }
    ecs::Light point;
    point.intensity = 60.0f;
    point.range = 20.0f;
    point.castsShadows = false;
    r.create(ecs::Transform{vec3(-2.5f, 2.5f, 3.0f)}, point);
    ecs::Light spot = point;
    spot.type = ecs::LightType::Spot;
    spot.color = vec3(0.6f, 0.8f, 1.0f);
    spot.outerConeAngle = 0.6f;
    spot.innerConeAngle = 0.3f;
    r.create(ecs::Transform{vec3(3.0f, 1.0f, 4.0f), glm::angleAxis(0.6f, vec3(0, 1, 0))}, spot);
    ecs::Light sun;
    sun.type = ecs::LightType::Directional;
    sun.intensity = 2.0f;
    sun.castsShadows = false;
    r.create(ecs::Transform{vec3(0.0f), glm::angleAxis(-0.7f, vec3(1, 0.4f, 0))}, sun);
}

// Pixels whose 3x3 neighbourhood in `coverage` is all geometry (the background is black): inside surfaces, away
// from the edges where one sample per pixel and a box filter must differ.
std::vector<std::uint8_t> interiorMask(const content::ImageRgbaF& coverage) {
    const int w = coverage.width, h = coverage.height;
    std::vector<std::uint8_t> mask(std::size_t(w) * std::size_t(h), 0);
    for (int y = 1; y + 1 < h; ++y)
        for (int x = 1; x + 1 < w; ++x) {
            bool inside = true;
            for (int dy = -1; inside && dy <= 1; ++dy)
                for (int dx = -1; inside && dx <= 1; ++dx) {
                    const float* p = &coverage.pixels[4 * (std::size_t(y + dy) * std::size_t(w) + std::size_t(x + dx))];
                    inside = p[0] + p[1] + p[2] > 0.0f;
                }
            mask[std::size_t(y) * std::size_t(w) + std::size_t(x)] = inside ? 1 : 0;
        }
    return mask;
}

// The scene through the reference at 64 samples per pixel.
core::Expected<reference::ReferenceImage> referenceOf(runtime::Engine& engine, int w, int h, bool multipleScattering) {
    return test::referenceOf(engine, w, h, 64, multipleScattering);
}

// The real-time frame under `settings` against the reference: over the whole image and inside surfaces.
struct FrameErrors {
    content::ImageError whole, interior;
    double flip = -1.0;  // HDR-FLIP mean over the whole image, when asked for (one LDR-FLIP per exposure)
};
FrameErrors errorsAgainst(runtime::Engine& engine, const reference::ReferenceImage& ref, const render::RendererSettings& settings,
                          bool withFlip = false) {
    runtime::SceneRenderOptions options;
    options.readHdr = true;
    const runtime::SceneRenderResult gl = test::renderScene(engine, settings, options);
    const std::vector<std::uint8_t> mask = interiorMask(gl.hdr);
    const auto whole = content::compareImages(gl.hdr, ref.radiance, "real-time", "reference");
    const auto interior = content::compareImages(gl.hdr, ref.radiance, "real-time", "reference", &mask);
    EXPECT_TRUE(whole && interior);
    if (!whole || !interior) return {};
    return {*whole, *interior, withFlip ? content::hdrFlip(gl.hdr, ref.radiance).mean() : -1.0};
}

constexpr render::RenderPath kPaths[] = {render::RenderPath::Forward, render::RenderPath::ForwardPlus, render::RenderPath::Deferred};

}  // namespace

TEST_F(RealtimeAgainstReferenceTest, MultiscatterCompensationAgreesWithTheReferencesMultipleScattering) {
    // The real-time frame scales single scattering by 1 + F0 (1 / E - 1) from its DFG table (Fdez-Aguera 2019);
    // the reference adds Kulla and Conty's lobe from its own albedo table: two methods, one energy.
    const int w = 160, h = 90;
    runtime::Engine engine;
    buildDirectLightScene(engine);
    const auto ref = referenceOf(engine, w, h, true);
    ASSERT_TRUE(ref) << ref.error().toString();
    const content::ImageError e = errorsAgainst(engine, *ref, test::sized(w, h)).interior;
    // Measured inside surfaces (forward): mean 7.2%, p99 49%, against 3.45% and 38% with both off: the two
    // methods put the energy in different places (the scale keeps the specular lobe's shape, the lobe spreads it
    // like a diffuse term), which is the difference to close when the compensation is revisited.
    EXPECT_LT(e.meanRelativeLuminance, 0.08);
    EXPECT_LT(e.p99RelativeLuminance, 0.55);
}

// The direct-light grid (meshes or SDF spheres) on every path against one reference render, with the bounds
// (whole-image mean, interior mean, interior p99) every path must meet.
void expectDirectLightErrorsBelow(bool sdfSpheres, double wholeMean, double interiorMean, double interiorP99) {
    const int w = 160, h = 90;
    runtime::Engine engine;
    buildDirectLightScene(engine, sdfSpheres);
    const auto ref = referenceOf(engine, w, h, false);
    ASSERT_TRUE(ref) << ref.error().toString();
    for (render::RenderPath path : kPaths) {
        SCOPED_TRACE(int(path));
        render::RendererSettings settings = test::sized(w, h, path);
        settings.multiscatterCompensation = false;
        const FrameErrors errors = errorsAgainst(engine, *ref, settings);
        const content::ImageError &e = errors.whole, &ie = errors.interior;
        EXPECT_LT(e.meanRelativeLuminance, wholeMean);
        EXPECT_LT(ie.meanRelativeLuminance, interiorMean);
        EXPECT_LT(ie.p99RelativeLuminance, interiorP99);
    }
}

TEST_F(RealtimeAgainstReferenceTest, DirectLightAgreesOnEveryPath) {
    // Measured (forward, forward+ / deferred): mean relative luminance error 4.25% / 4.22% over the image,
    // 3.45% / 3.28% inside surfaces with a 99th percentile of 38% / 35% there (the rough-0.1 highlights,
    // sampled at one point per pixel in the real-time frame and box-filtered in the reference).
    expectDirectLightErrorsBelow(false, 0.05, 0.04, 0.45);
}

TEST_F(RealtimeAgainstReferenceTest, SdfSpheresAgreeUnderDirectLightOnEveryPath) {
    // The same grid as SDF spheres: the real-time march (relaxed, stopped within a pixel footprint, refined by
    // secant steps, normals by a tetrahedron of field samples) against the reference's double-precision march
    // bisected to the surface with a central-difference gradient. Measured (forward and forward+, deferred): mean
    // 7.04%, 7.09% over the image; inside surfaces 5.01%, 4.78% with a p99 of 42%, 39%. Against the mesh spheres
    // (3.45% inside) the excess is in the roughness-0.1 highlights of the metallic spheres: around the half-metal
    // one the real-time SDF sum is 1.9x the reference's where the mesh's is 0.70x, and the rougher spheres read
    // 0.5-1.5% brighter than the mesh ones do. Silhouettes add more than for meshes (the march's edge pixels
    // against the box filter).
    expectDirectLightErrorsBelow(true, 0.075, 0.055, 0.45);
}

TEST_F(RealtimeAgainstReferenceTest, WholeScenesOnEveryPathStayWithinTheirMeasuredError) {
    // The default frame (multiscatter on in both) of each test scene against the reference at 64 samples per
    // pixel, bounces 1, 160x90: regression bounds just above what was measured, for either renderer. What the
    // error is made of: image-based light the real-time frame leaves unoccluded (hard_cases' mirror sphere shows
    // the sky's ground where the reference, at one bounce, sees the floor black, so near-black reference pixels
    // dominate its relative metrics: HDR-FLIP is the perceptual summary), aliased edges against a box filter, soft
    // SDF shadows against the reference's hard ones (cages), and the reference's own noise.
    struct Bounds {
        const char* scene;
        double relativeMse, mean, p99, flip;  // measured max over paths: see docs/architecture.md
    };
    const std::string scenes = std::string(FACET_SOURCE_DIR) + "/tests/scenes/";
    const Bounds table[] = {{"showcase", 0.047, 0.26, 1.75, 0.090},
                            {"cages", 0.87, 0.21, 3.3, 0.132},
                            {"materials.json", 0.013, 0.038, 0.90, 0.056},
                            {"hard_cases.json", 860.0, 10.1, 625.0, 0.166}};
    const int w = 160, h = 90;
    for (const Bounds& b : table) {
        SCOPED_TRACE(b.scene);
        runtime::Engine engine;
        const std::string name = b.scene;
        ASSERT_TRUE(engine.loadScene(name.ends_with(".json") ? scenes + name : name));
        const auto ref = referenceOf(engine, w, h, true);
        ASSERT_TRUE(ref) << ref.error().toString();
        for (render::RenderPath path : kPaths) {
            SCOPED_TRACE(int(path));
            // Bloom off: the reference models no lens glare (the showcase's camera has 0.04); its anti-aliasing
            // stays (TAA approaches the reference's box-filtered pixels).
            render::RendererSettings settings = test::sized(w, h, path);
            settings.bloom.enabled = false;
            const auto [e, ie, flip] = errorsAgainst(engine, *ref, settings, true);
            EXPECT_LT(e.relativeMse, b.relativeMse);
            EXPECT_LT(e.meanRelativeLuminance, b.mean);
            EXPECT_LT(e.p99RelativeLuminance, b.p99);
            EXPECT_LT(flip, b.flip);
            EXPECT_GT(flip, 0.5 * b.flip) << "an error far below the measured one means a renderer changed: measure again";
        }
    }
}
