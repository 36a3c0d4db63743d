// SDF shapes: the CPU maths (singular values, repetition, the over-relaxed marcher) against analytic geometry;
// on the GPU, traced hit distances against analytic ray intersections at every covered pixel, hard SDF shadows against analytic segment occlusion (ray-sphere, slabs) on every render path,
// soft penumbrae, the render paths against each other, and the hard cases (grazing rays, thin features, smooth
// unions, far away, camera inside) free of NaN/Inf. Primitive distances: SdfDistanceTest.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <facet/content/Image.hpp>
#include <facet/ecs/Components.hpp>
#include <facet/ecs/Hierarchy.hpp>
#include <facet/render/Renderer.hpp>
#include <facet/render/RendererDiagnostics.hpp>
#include <facet/render/extract/ExtractRenderWorld.hpp>
#include <facet/render/internal/sdf/SdfMath.hpp>
#include <facet/runtime/Engine.hpp>
#include <facet/runtime/SceneRenderer.hpp>

#include "GlTestContext.hpp"
#include "ImageCompare.hpp"
#include "RenderScene.hpp"

using namespace facet;

namespace {

float maxOf(const vec3& v) { return std::max(v.x, std::max(v.y, v.z)); }
float minOf(const vec3& v) { return std::min(v.x, std::min(v.y, v.z)); }

// A one-shape scene compiled the way extraction does, placed at `model` (render space = world, origin 0).
// `scale` is the model's smallest singular value, given rather than computed so that the marcher is not tested
// with the function it relies on.
render::SdfScene singleShape(ecs::SdfPrimitive primitive, const vec3& size, const mat4& model = mat4(1.0f), float scale = 1.0f) {
    ecs::Registry r;
    const ecs::Entity e = r.create(ecs::Transform{}, ecs::SdfShape{primitive, size, 0.0f});
    r.emplace<ecs::WorldTransform>(e, ecs::WorldTransform{model});
    render::ExtractSettings s;
    const render::RenderWorld world = render::extractRenderWorld(r, s);
    render::SdfScene scene = world.sdf;
    // extractRenderWorld re-bases on its default camera; undo that so the scene sits where `model` says.
    for (render::GpuSdfNode& n : scene.nodes) {
        n.toRender = model;
        n.toLocal = glm::inverse(model);
        n.repeat.w = scale;
    }
    return scene;
}

}  // namespace

TEST(SdfMath, SmallestSingularValueBoundsTheStepUnderAnyScale) {
    const mat4 rotation = glm::mat4_cast(glm::angleAxis(0.7f, glm::normalize(vec3(1, 2, 3))));
    EXPECT_NEAR(render::sdf::smallestSingularValue(rotation * glm::scale(mat4(1.0f), vec3(2.0f, 3.0f, 0.5f))), 0.5f, 1e-4f);
    EXPECT_NEAR(render::sdf::smallestSingularValue(glm::scale(mat4(1.0f), vec3(-4.0f, 4.0f, 4.0f))), 4.0f, 1e-3f);
    // Shear from a non-uniformly scaled parent with a rotated child: the true sigma_min, not a column length.
    const mat4 sheared = glm::scale(mat4(1.0f), vec3(3.0f, 1.0f, 1.0f)) * glm::mat4_cast(glm::angleAxis(0.8f, vec3(0, 0, 1)));
    const mat3 a = glm::transpose(mat3(sheared)) * mat3(sheared);
    float least = 1e30f;  // brute force over directions: min |M v| for unit v
    for (int i = 0; i < 20000; ++i) {
        const float t = float(i) * 0.001f, ph = float(i) * 0.0137f;
        const vec3 v(std::cos(t) * std::sin(ph), std::sin(t) * std::sin(ph), std::cos(ph));
        least = std::min(least, std::sqrt(glm::dot(v, a * v)));
    }
    EXPECT_NEAR(render::sdf::smallestSingularValue(sheared), least, 2e-3f);
    EXPECT_LE(render::sdf::smallestSingularValue(sheared), least + 1e-5f) << "a lower bound";
    // S R has the singular values of S whatever the rotation: strongly non-uniform scales after rotations, where
    // the eigenvalue formula cancels badly in float.
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (const vec3& scale : {vec3(10.0f, 1.0f, 0.01f), vec3(1.0f, 1.0f, 1e-4f), vec3(1.0f, 1.0f, 1e-3f)}) {
        const float exact = std::min({scale.x, scale.y, scale.z});
        for (int i = 0; i < 500; ++i) {
            const quat q = glm::normalize(quat(u(rng), u(rng), u(rng), u(rng)));
            const float s = render::sdf::smallestSingularValue(glm::scale(mat4(1.0f), scale) * glm::mat4_cast(q));
            ASSERT_LE(s, exact * (1.0f + 1e-6f)) << "never overstated";
            ASSERT_GE(s, exact * 0.99f) << "and tight";
        }
    }
}

TEST(SdfMath, RepetitionFoldsIntoTheNearestOfTheCells) {
    const vec3 spacing(2.0f, 1.0f, 1.0f);
    const glm::uvec3 counts(4, 1, 1);  // cells centred at x = -3, -1, 1, 3
    EXPECT_NEAR(render::sdf::repeatPoint(vec3(3.2f, 5.0f, 0.0f), spacing, counts).x, 0.2f, 1e-6f);
    EXPECT_NEAR(render::sdf::repeatPoint(vec3(-0.9f, 0.0f, 0.0f), spacing, counts).x, 0.1f, 1e-6f);
    EXPECT_NEAR(render::sdf::repeatPoint(vec3(10.0f, 0.0f, 0.0f), spacing, counts).x, 7.0f, 1e-6f) << "beyond the last cell";
    EXPECT_EQ(render::sdf::unpackRepeatCounts(render::sdf::packRepeatCounts(1024, 1, 37)), glm::uvec3(1024, 1, 37));
}

TEST(SdfMath, MarchedHitsMatchAnalyticIntersections) {
    // Hundreds of random rays at a sphere, a box and a plane (the box rotated and non-uniformly scaled, so the
    // distance bound comes from the singular value): relative hit errors far below the pixel angle, with and
    // without over-relaxation, but for rays grazing the plane.
    const mat4 boxModel = glm::translate(mat4(1.0f), vec3(0.3f, -0.2f, 0.1f)) * glm::mat4_cast(glm::angleAxis(0.5f, vec3(0, 1, 0))) *
                          glm::scale(mat4(1.0f), vec3(1.0f, 0.5f, 2.0f));
    const render::SdfScene sphere = singleShape(ecs::SdfPrimitive::Sphere, vec3(1.0f));
    const render::SdfScene box = singleShape(ecs::SdfPrimitive::Box, vec3(0.5f), boxModel, 0.5f);  // T R S: sigma_min = 0.5
    const render::SdfScene plane = singleShape(ecs::SdfPrimitive::Plane, vec3(1.0f));
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (float relaxation : {1.0f, 1.6f}) {
        render::sdf::MarchSettings s;
        s.relaxation = relaxation;
        s.maxSteps = 1024;  // rays grazing the plane converge slowly (each step shrinks the gap by sin of the angle)
        s.pixelAngle = 1e-4f;
        std::vector<double> errors;
        for (int i = 0; i < 300; ++i) {
            const vec3 origin = glm::normalize(vec3(u(rng), u(rng), u(rng))) * 6.0f + vec3(0.0f, 0.01f, 0.0f);
            // Aim near the origin, so that most rays hit.
            const vec3 dir = glm::normalize(vec3(u(rng), u(rng), u(rng)) * 0.6f - origin);
            // Sphere.
            const float b = glm::dot(origin, dir), c = glm::dot(origin, origin) - 1.0f, disc = b * b - c;
            const float analytic = disc >= 0.0f ? -b - std::sqrt(disc) : -1.0f;
            const float t = render::sdf::march(sphere, 0, origin, dir, 0.0f, 100.0f, s);
            if (analytic > 0.0f) {
                ASSERT_GT(t, 0.0f) << "sphere ray " << i;
                errors.push_back(std::abs(t - analytic) / analytic);
            }
            // Box (slabs in the box's space; the parameter is the same along the transformed ray).
            const mat4 inv = glm::inverse(boxModel);
            const vec3 o = vec3(inv * vec4(origin, 1.0f)), d = vec3(inv * vec4(dir, 0.0f));
            const vec3 t0 = (vec3(-0.5f) - o) / d, t1 = (vec3(0.5f) - o) / d;
            const float enter = maxOf(glm::min(t0, t1)), leave = minOf(glm::max(t0, t1));
            const float tb = render::sdf::march(box, 0, origin, dir, 0.0f, 100.0f, s);
            if (enter < leave && enter > 0.0f) {
                ASSERT_GT(tb, 0.0f) << "box ray " << i;
                errors.push_back(std::abs(tb - enter) / enter);
            }
            // Plane y = 0.
            if (dir.y * origin.y < 0.0f) {
                const float tp = -origin.y / dir.y;
                const float marched = render::sdf::march(plane, 0, origin, dir, 0.0f, 1e4f, s);
                if (tp < 1e3f) {
                    ASSERT_GT(marched, 0.0f) << "plane ray " << i;
                    errors.push_back(std::abs(marched - tp) / tp);
                }
            }
        }
        std::sort(errors.begin(), errors.end());
        const double p99 = errors[errors.size() * 99 / 100], worst = errors.back();
        std::printf("CPU march, relaxation %.1f: %zu hits, relative hit error median %.2e, 99th percentile %.2e, worst %.2e "
                    "(pixel angle %.0e)\n", relaxation, errors.size(), errors[errors.size() / 2], p99, worst, double(s.pixelAngle));
        EXPECT_GT(errors.size(), 700u);  // measured 807 (relaxation 1.0) and 809 (1.6)
        // Measured: 99th percentile 1.60e-6 unrelaxed, 1.27e-6 relaxed (pixel angle 1e-4); worst 2.42e-5 unrelaxed.
        // The relaxed worst, 2.36e-2, is one ray in 809: it leaves the plane's solid 0.11 degrees off the plane, 131 m
        // out, where a hit within a footprint of the surface is 1 / sin(0.11 deg) = 510 footprints of depth and the
        // secant refinement (4 steps of at most 64 footprints) closes only 256 of them, stopping 3.1 m short.
        EXPECT_LT(p99, relaxation == 1.0f ? 2.5e-6 : 2e-6);
        EXPECT_LT(worst, relaxation == 1.0f ? 4e-5 : 3.5e-2);
    }
}

// ----------------------------------------------------------------------------------------------------- GPU

namespace {

class SdfGpuTest : public test::GlTest {};

struct Traced {
    std::vector<float> depth;
    content::ImageRgba8 color;
    content::ImageRgbaF hdr;
    render::RenderWorld world;
    render::FrameStats stats;
};

Traced trace(runtime::Engine& engine, int w, int h, render::RenderPath path = render::RenderPath::Forward,
              const render::SdfSettings& sdf = {}) {
    render::RendererSettings settings = test::sized(w, h, path);
    settings.sdf = sdf;
    auto renderer = render::Renderer::create(settings);
    EXPECT_TRUE(renderer);
    runtime::SceneRenderOptions options;
    options.readHdr = true;
    auto result = runtime::renderFrames(engine, **renderer, options);
    EXPECT_TRUE(result) << result.error().toString();
    Traced t;
    t.depth = (*renderer)->readDepth();
    t.color = result->color;
    t.hdr = result->hdr;
    t.stats = result->frames.back();
    render::ExtractSettings extract;
    extract.aspect = float(w) / float(h);
    t.world = render::extractRenderWorld(engine.registry(), extract);
    return t;
}

void addCamera(runtime::Engine& engine, const vec3& eye, const vec3& target) {
    ecs::Camera cam;
    cam.nearPlane = 0.05f;
    engine.registry().create(ecs::Transform{eye, glm::quatLookAt(glm::normalize(target - eye), vec3(0, 1, 0))}, cam);
}

ecs::Entity addShape(runtime::Engine& engine, ecs::SdfShape shape, const vec3& at, const vec3& scale = vec3(1.0f)) {
    ecs::Material m;
    m.metallic = 0.0f;
    m.roughness = 0.5f;
    return engine.registry().create(ecs::Transform{at, quat(1, 0, 0, 0), scale}, shape, m);
}

// A 10 m dielectric mesh plane at y = 0 that casts no shadow: the receiver of the shadow tests.
void addGround(runtime::Engine& engine) {
    ecs::Material ground;
    ground.metallic = 0.0f;
    engine.registry().create(ecs::Transform{vec3(0), quat(1, 0, 0, 0), vec3(10, 1, 10)},
                             ecs::MeshRenderer{*engine.assets().loadMesh("builtin:plane", {}), false}, ground);
}

// The render-space ray through pixel (x, y) (top row first).
void pixelRay(const render::RenderWorld& world, int w, int h, int x, int y, vec3& dir, float& viewZPerT) {
    const float ndcX = (float(x) + 0.5f) / float(w) * 2.0f - 1.0f, ndcY = 1.0f - (float(y) + 0.5f) / float(h) * 2.0f;
    const vec3 view = glm::normalize(vec3(ndcX / world.camera.projection[0][0], ndcY / world.camera.projection[1][1], -1.0f));
    dir = vec3(glm::inverse(world.camera.view) * vec4(view, 0.0f));
    viewZPerT = -view.z;
}

std::size_t nonFinite(const content::ImageRgbaF& hdr) {
    std::size_t bad = 0;
    for (float v : hdr.pixels) bad += !std::isfinite(v);
    return bad;
}

}  // namespace

TEST_F(SdfGpuTest, TracedDepthMatchesAnalyticSpheresBoxesAndPlanes) {
    runtime::Engine engine;
    addShape(engine, {ecs::SdfPrimitive::Sphere, vec3(0.8f)}, vec3(-1.2f, 0.8f, 0.0f));
    addShape(engine, {ecs::SdfPrimitive::Box, vec3(0.5f, 0.4f, 0.6f)}, vec3(1.2f, 0.4f, 0.2f), vec3(1.5f, 1.0f, 0.7f));
    addShape(engine, {ecs::SdfPrimitive::Plane, vec3(1.0f)}, vec3(0.0f));
    addCamera(engine, vec3(0.3f, 2.0f, 5.0f), vec3(0.0f, 0.4f, 0.0f));
    engine.registry().create(ecs::Transform{vec3(0, 5, 3)}, ecs::Light{});
    const int w = 160, h = 90;
    const Traced t = trace(engine, w, h);
    EXPECT_EQ(nonFinite(t.hdr), 0u);
    const vec3 eye = vec3(0.0f);  // render space: the camera is the origin
    const vec3 sphereCenter = vec3(-1.2f, 0.8f, 0.0f) - t.world.origin;
    const vec3 boxCenter = vec3(1.2f, 0.4f, 0.2f) - t.world.origin, boxHalf = vec3(0.5f, 0.4f, 0.6f) * vec3(1.5f, 1.0f, 0.7f);
    const float planeY = -t.world.origin.y;
    const float pixelAngle = 1.0f / (t.world.camera.projection[1][1] * float(h));
    std::vector<double> errors;
    // Red: off by more than 5%; green: the error in pixel angles; blue: traced short of the analytic hit.
    content::ImageRgba8 errorImage{w, h, std::vector<std::uint8_t>(std::size_t(w) * h * 4, 0)};
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            vec3 dir;
            float viewZPerT;
            pixelRay(t.world, w, h, x, y, dir, viewZPerT);
            float analytic = 1e30f;
            const vec3 oc = eye - sphereCenter;
            const float b = glm::dot(oc, dir), disc = b * b - (glm::dot(oc, oc) - 0.64f);
            if (disc >= 0.0f && -b - std::sqrt(disc) > 0.0f) analytic = -b - std::sqrt(disc);
            const vec3 t0 = (boxCenter - boxHalf - eye) / dir, t1 = (boxCenter + boxHalf - eye) / dir;
            const float enter = maxOf(glm::min(t0, t1)), leave = minOf(glm::max(t0, t1));
            if (enter < leave && enter > 0.0f) analytic = std::min(analytic, enter);
            if (dir.y < 0.0f) analytic = std::min(analytic, (planeY - eye.y) / dir.y);
            const float d = t.depth[std::size_t(y) * w + std::size_t(x)];
            // A ray at angle a above a plane closes its gap by sin(a) per step, so about 1 / sin(a) steps: beyond ~100
            // eye heights (here 200 m) the step budget runs out and the plane stops short of the horizon.
            if (analytic > 200.0f) continue;
            ASSERT_GT(d, 0.0f) << "pixel " << x << "," << y << " missed; analytic distance " << analytic;
            const float traced = t.world.camera.projection[3][2] / d / viewZPerT;
            errors.push_back(std::abs(traced - analytic) / analytic);
            const double e = errors.back();
            const std::size_t i = (std::size_t(y) * w + std::size_t(x)) * 4;
            errorImage.pixels[i] = std::uint8_t(e > 0.05 ? 255 : 0);
            errorImage.pixels[i + 1] = std::uint8_t(std::min(255.0, e / pixelAngle * 60.0));
            errorImage.pixels[i + 2] = traced < analytic ? 200 : 0;
            errorImage.pixels[i + 3] = 255;
        }
    std::filesystem::create_directories(FACET_TEST_OUTPUT_DIR);
    (void)content::writeImage(std::filesystem::path(FACET_TEST_OUTPUT_DIR) / "sdf_hit_error.png", errorImage);
    std::sort(errors.begin(), errors.end());
    const double p98 = errors[errors.size() * 98 / 100];
    const auto silhouettes = std::size_t(errors.end() - std::upper_bound(errors.begin(), errors.end(), 0.05));
    std::printf("GPU trace: %zu pixels, relative hit error median %.2e, 98th percentile %.2e (pixel angle %.2e); %zu pixels "
                "off by more than 5%% (a silhouette pixel whose centre ray passes within its footprint of an edge)\n",
                errors.size(), errors[errors.size() / 2], p98, pixelAngle, silhouettes);
    // Measured: 11992 pixels, median 4.47e-7, 98th percentile 5.02e-6 (pixel angle 5.18e-3), 18 silhouette pixels.
    EXPECT_GT(errors.size(), 11000u);
    EXPECT_LT(errors[errors.size() / 2], 7e-7);
    EXPECT_LT(p98, 8e-6);
    EXPECT_LE(silhouettes, 25u);
}

namespace {

const char* pathName(render::RenderPath path) {
    switch (path) {
        case render::RenderPath::Forward: return "forward";
        case render::RenderPath::ForwardPlus: return "forward_plus";
        case render::RenderPath::Deferred: return "deferred";
    }
    return "?";
}

// Whether the segment from o along unit d for t in [0, length] meets the ball: the roots of |o + t d - c|^2 = r^2.
bool segmentMeetsSphere(const glm::dvec3& o, const glm::dvec3& d, double length, const glm::dvec3& centre, double radius) {
    const glm::dvec3 oc = o - centre;
    const double b = glm::dot(oc, d), disc = b * b - (glm::dot(oc, oc) - radius * radius);
    if (disc < 0.0) return false;
    const double root = std::sqrt(disc);
    return -b + root >= 0.0 && -b - root <= length;
}

// The same for an axis-aligned box: the slabs' entry and exit (Kay and Kajiya 1986).
bool segmentMeetsBox(const glm::dvec3& o, const glm::dvec3& d, double length, const glm::dvec3& lo, const glm::dvec3& hi) {
    double enter = 0.0, leave = length;
    for (int i = 0; i < 3; ++i) {
        if (d[i] == 0.0) {
            if (o[i] < lo[i] || o[i] > hi[i]) return false;
            continue;
        }
        const double t0 = (lo[i] - o[i]) / d[i], t1 = (hi[i] - o[i]) / d[i];
        enter = std::max(enter, std::min(t0, t1));
        leave = std::min(leave, std::max(t0, t1));
    }
    return enter <= leave;
}

}  // namespace

TEST_F(SdfGpuTest, HardSdfShadowsMatchAnalyticOcclusionOnEveryPath) {
    // Casters with closed-form intersections: an SDF sphere and an axis-aligned SDF box, non-uniformly scaled (so
    // the marcher's distance is the scaled bound, not exact), above a mesh plane, lit by a point light. A pixel's
    // surface point P, rebuilt from depth, is in shadow exactly when the segment from P to the light (2 cm short
    // of either end, for the receiver's offset) meets the ball (ray-sphere roots) or the box (slabs). Receivers
    // are the mesh plane and the casters themselves (their far sides shadowed by their own solids).
    runtime::Engine engine;
    auto& r = engine.registry();
    addGround(engine);
    const vec3 sphereAt(-0.6f, 1.1f, 0.2f), boxAt(1.2f, 0.7f, -0.1f);
    const float sphereRadius = 0.5f;
    const vec3 boxHalf(0.4f, 0.3f, 0.5f), boxScale(1.5f, 1.0f, 0.8f);
    addShape(engine, {ecs::SdfPrimitive::Sphere, vec3(sphereRadius)}, sphereAt);
    addShape(engine, {ecs::SdfPrimitive::Box, boxHalf}, boxAt, boxScale);
    ecs::Light lamp;
    lamp.intensity = 80.0f;
    r.create(ecs::Transform{vec3(0.3f, 4.0f, 0.4f)}, lamp);
    addCamera(engine, vec3(0.0f, 3.0f, 4.5f), vec3(0.3f, 0.3f, 0.0f));
    const int w = 160, h = 90;
    for (render::RenderPath path : {render::RenderPath::Forward, render::RenderPath::Deferred, render::RenderPath::ForwardPlus}) {
        render::RendererSettings settings = test::sized(w, h, path);
        settings.sdf.shadowSoftness = 0.0f;  // hard: a segment meets a caster or it does not
        auto renderer = render::Renderer::create(settings);
        ASSERT_TRUE(renderer);
        ASSERT_TRUE(runtime::renderFrames(engine, **renderer, {}));
        const std::vector<float> visibility = render::diagnostics::readSdfShadowVisibility(**renderer, 0);
        ASSERT_EQ(visibility.size(), std::size_t(w * h));
        const std::vector<float> depth = (*renderer)->readDepth();
        render::ExtractSettings extract;
        extract.aspect = float(w) / float(h);
        const render::RenderWorld world = render::extractRenderWorld(r, extract);
        const glm::dvec3 L(world.lights[0].position);
        const glm::dvec3 sphereCentre(sphereAt - world.origin);
        const glm::dvec3 boxLo(boxAt - boxHalf * boxScale - world.origin), boxHi(boxAt + boxHalf * boxScale - world.origin);
        const float groundY = -world.origin.y;
        // Per pixel: -1 nothing drawn, else 1 shadowed, 0 lit; and whether the receiver is the ground.
        std::vector<int> reference(visibility.size(), -1);
        std::vector<bool> onGround(visibility.size(), false);
        const mat4 toRender = glm::inverse(world.camera.view);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
                if (depth[i] <= 0.0f) continue;
                vec3 dir;
                float viewZPerT;
                pixelRay(world, w, h, x, y, dir, viewZPerT);
                const float distance = world.camera.projection[3][2] / depth[i] / viewZPerT;
                const vec3 P = vec3(toRender * vec4(0, 0, 0, 1)) + dir * distance;
                onGround[i] = std::abs(P.y - groundY) < 1e-3f * distance;
                const glm::dvec3 toLight = glm::normalize(L - glm::dvec3(P));
                const glm::dvec3 o = glm::dvec3(P) + toLight * 0.02;
                const double length = glm::distance(L, glm::dvec3(P)) - 0.04;
                const bool hit = segmentMeetsSphere(o, toLight, length, sphereCentre, sphereRadius) ||
                                 segmentMeetsBox(o, toLight, length, boxLo, boxHi);
                reference[i] = hit ? 1 : 0;
            }
        std::size_t compared = 0, mismatched = 0, shadowedGround = 0, shadowedCasters = 0, edges = 0;
        // Comparison image in the test output: grey agree, red GPU-only shadow, green reference-only shadow.
        content::ImageRgba8 picture{w, h, std::vector<std::uint8_t>(std::size_t(w * h * 4), 0)};
        for (int y = 1; y < h - 1; ++y)
            for (int x = 1; x < w - 1; ++x) {
                const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
                if (reference[i] < 0) continue;
                // A pixel beside a change of the reference is where the shadow edge crosses it: either answer is right.
                bool edge = false;
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        const int n = reference[std::size_t(y + dy) * std::size_t(w) + std::size_t(x + dx)];
                        edge |= n >= 0 && n != reference[i];
                    }
                if (edge) {
                    ++edges;
                    continue;
                }
                ++compared;
                (onGround[i] ? shadowedGround : shadowedCasters) += std::size_t(reference[i]);
                const bool gpu = visibility[i] < 0.5f;
                mismatched += gpu != (reference[i] == 1);
                const std::uint8_t grey = gpu ? 70 : 190;
                picture.pixels[4 * i] = gpu == (reference[i] == 1) ? grey : (gpu ? 255 : 0);
                picture.pixels[4 * i + 1] = gpu == (reference[i] == 1) ? grey : (gpu ? 0 : 255);
                picture.pixels[4 * i + 2] = gpu == (reference[i] == 1) ? grey : 0;
                picture.pixels[4 * i + 3] = 255;
            }
        std::filesystem::create_directories(FACET_TEST_OUTPUT_DIR);
        (void)content::writeImage(std::filesystem::path(FACET_TEST_OUTPUT_DIR) / (std::string("sdf_shadows_") + pathName(path) + ".png"),
                                  picture);
        std::printf("SDF shadows (%s): %zu of %zu pixels differ from analytic occlusion (%.3f%%); shadowed: %zu on the ground, %zu on "
                    "the casters; %zu edge pixels left out\n",
                    pathName(path), mismatched, compared, 100.0 * double(mismatched) / double(compared), shadowedGround, shadowedCasters,
                    edges);
        // Measured on every path: 9485 compared, 351 shadowed on the ground and 57 on the sphere's underside, 4
        // differing. Those 4 are on the box's front face within a pixel of its right silhouette, lit at grazing
        // incidence (cos 0.03): the normal there, from taps a pixel footprint apart, leans onto the unlit side face,
        // so the SDF receiver counts itself as facing away from the light.
        EXPECT_GT(compared, std::size_t(w * h / 2)) << pathName(path);
        EXPECT_GT(shadowedGround, 250u) << pathName(path);
        EXPECT_GT(shadowedCasters, 40u) << pathName(path);
        EXPECT_LE(mismatched, 6u) << pathName(path);
    }
}

TEST_F(SdfGpuTest, SoftShadowPenumbraeWidenWithTheLightsSize) {
    // Penumbrae between the umbra (0) and light (1), wider for a larger source, never beyond [0, 1].
    runtime::Engine engine;
    auto& r = engine.registry();
    addGround(engine);
    addShape(engine, {ecs::SdfPrimitive::Torus, vec3(0.6f, 0.15f, 0.0f)}, vec3(0.0f, 1.4f, 0.0f));
    addShape(engine, {ecs::SdfPrimitive::Box, vec3(0.4f)}, vec3(1.5f, 0.4f, 0.5f));
    ecs::Light lamp;
    lamp.intensity = 80.0f;
    r.create(ecs::Transform{vec3(0.3f, 4.0f, 0.4f)}, lamp);
    addCamera(engine, vec3(0.0f, 3.0f, 4.5f), vec3(0.3f, 0.3f, 0.0f));
    std::size_t penumbra[2] = {0, 0}, umbra[2] = {0, 0};
    for (int k = 0; k < 2; ++k) {
        render::RendererSettings settings = test::sized(160, 90);
        settings.sdf.shadowSoftness = k == 0 ? 0.03f : 0.12f;
        auto renderer = render::Renderer::create(settings);
        ASSERT_TRUE(renderer);
        ASSERT_TRUE(runtime::renderFrames(engine, **renderer, {}));
        for (float v : render::diagnostics::readSdfShadowVisibility(**renderer, 0)) {
            ASSERT_GE(v, 0.0f);
            ASSERT_LE(v, 1.0f);
            penumbra[k] += v > 0.02f && v < 0.98f;
            umbra[k] += v <= 0.02f;
        }
    }
    std::printf("SDF penumbra pixels: %zu at 0.03 rad, %zu at 0.12 rad (umbra %zu, %zu)\n", penumbra[0], penumbra[1], umbra[0], umbra[1]);
    EXPECT_GT(umbra[0], 700u);
    EXPECT_GT(umbra[1], 700u);
    // Measured: 105 and 574 penumbra pixels (5.5x for a source 4x as wide; a penumbra's width grows linearly with
    // the source's angular radius), umbrae 933 and 941.
    EXPECT_GT(penumbra[0], 70u);
    EXPECT_LT(penumbra[0], 160u);
    EXPECT_GT(penumbra[1], 4 * penumbra[0]);
    EXPECT_LT(penumbra[1], 7 * penumbra[0]);
}

TEST_F(SdfGpuTest, HardCasesStayFinite) {
    struct Case {
        const char* name;
        void (*build)(runtime::Engine&);
    };
    const Case cases[] = {
        {"grazing rays along a plane",
         [](runtime::Engine& e) {
             addShape(e, {ecs::SdfPrimitive::Plane, vec3(1.0f)}, vec3(0.0f));
             addCamera(e, vec3(0.0f, 0.02f, 0.0f), vec3(0.0f, 0.0f, -100.0f));
         }},
        {"features thinner than a pixel",
         [](runtime::Engine& e) {
             addShape(e, {ecs::SdfPrimitive::Torus, vec3(1.0f, 0.0005f, 0.0f)}, vec3(0.0f));
             addShape(e, {ecs::SdfPrimitive::Capsule, vec3(0.0002f, 1.0f, 0.0f), 0.0f, 30, 1, 1, vec3(0.05f, 1.0f, 1.0f)}, vec3(0.0f));
             addCamera(e, vec3(0.0f, 0.5f, 4.0f), vec3(0.0f));
         }},
        {"smooth unions",
         [](runtime::Engine& e) {
             const ecs::Entity op = e.registry().create(ecs::Transform{}, ecs::SdfOp{ecs::SdfOperation::SmoothUnion, 0.8f});
             for (int i = 0; i < 3; ++i)
                 ecs::setParent(e.registry(), addShape(e, {ecs::SdfPrimitive::Sphere, vec3(0.5f)}, vec3(float(i) - 1.0f, 0.0f, 0.0f)), op);
             const ecs::Entity cut = e.registry().create(ecs::Transform{vec3(0, 1.2f, 0)}, ecs::SdfOp{ecs::SdfOperation::SmoothSubtract, 0.3f});
             ecs::setParent(e.registry(), addShape(e, {ecs::SdfPrimitive::Box, vec3(1.0f, 0.3f, 0.5f)}, vec3(0.0f)), cut);
             ecs::setParent(e.registry(), addShape(e, {ecs::SdfPrimitive::Cylinder, vec3(0.3f, 1.0f, 0.0f)}, vec3(0.0f)), cut);
             addCamera(e, vec3(0.0f, 1.0f, 4.0f), vec3(0.0f, 0.5f, 0.0f));
         }},
        {"shapes 1e4 m away",
         [](runtime::Engine& e) {
             addShape(e, {ecs::SdfPrimitive::Sphere, vec3(300.0f)}, vec3(0.0f, 0.0f, -1e4f));
             addCamera(e, vec3(0.0f), vec3(0.0f, 0.0f, -1.0f));
         }},
        {"camera inside a shape",
         [](runtime::Engine& e) {
             addShape(e, {ecs::SdfPrimitive::RoundedBox, vec3(2.0f), 0.3f}, vec3(0.0f));
             addCamera(e, vec3(0.2f, 0.1f, 0.3f), vec3(0.0f, 0.0f, -1.0f));
         }},
    };
    for (const Case& c : cases) {
        runtime::Engine engine;
        c.build(engine);
        engine.registry().create(ecs::Transform{vec3(1, 3, 2)}, ecs::Light{});
        engine.registry().create(ecs::Environment{});
        for (render::RenderPath path : {render::RenderPath::Forward, render::RenderPath::Deferred}) {
            const Traced t = trace(engine, 96, 54, path);
            EXPECT_EQ(nonFinite(t.hdr), 0u) << c.name;
            std::size_t covered = 0;
            for (float d : t.depth) covered += d > 0.0f;
            EXPECT_GT(covered, 0u) << c.name << ": the shape should be visible";
        }
    }
}

TEST_F(SdfGpuTest, EveryPathRendersTheCagesAlike) {
    content::ImageRgba8 reference;
    for (render::RenderPath path : {render::RenderPath::Forward, render::RenderPath::ForwardPlus, render::RenderPath::Deferred}) {
        runtime::Engine engine;
        ASSERT_TRUE(engine.loadScene("cages"));
        const Traced t = trace(engine, 160, 90, path);
        EXPECT_EQ(nonFinite(t.hdr), 0u);
        if (path == render::RenderPath::Forward) {
            reference = t.color;
            continue;
        }
        const auto cmp = test::compareImages(t.color, reference, {5.0 / 255.0, 0.1});
        EXPECT_TRUE(cmp.match) << cmp.message;
    }
}

TEST_F(SdfGpuTest, GeneratedGlslTracesWhatTheInterpreterTraces) {
    // A small tree with every instruction (leaves, smooth and hard combinations, a repeated operation).
    content::ImageRgba8 interpreted;
    for (bool generated : {false, true}) {
        runtime::Engine engine;
        auto& r = engine.registry();
        const ecs::Entity rows = r.create(ecs::Transform{vec3(0, 0.5f, 0)}, ecs::SdfOp{ecs::SdfOperation::Union, 0.0f, 3, 1, 2, vec3(1.2f, 1, 1.2f)});
        const ecs::Entity blend = r.create(ecs::Transform{}, ecs::SdfOp{ecs::SdfOperation::SmoothUnion, 0.2f});
        ecs::setParent(r, blend, rows);
        ecs::setParent(r, addShape(engine, {ecs::SdfPrimitive::Sphere, vec3(0.35f)}, vec3(0, 0.2f, 0)), blend);
        ecs::setParent(r, addShape(engine, {ecs::SdfPrimitive::Cylinder, vec3(0.15f, 0.4f, 0)}, vec3(0)), blend);
        const ecs::Entity cut = r.create(ecs::Transform{vec3(0, 0, 2.0f)}, ecs::SdfOp{ecs::SdfOperation::Subtract});
        ecs::setParent(r, addShape(engine, {ecs::SdfPrimitive::RoundedBox, vec3(0.5f), 0.1f}, vec3(0)), cut);
        ecs::setParent(r, addShape(engine, {ecs::SdfPrimitive::Torus, vec3(0.5f, 0.15f, 0)}, vec3(0, 0.5f, 0)), cut);
        addShape(engine, {ecs::SdfPrimitive::Plane, vec3(1.0f)}, vec3(0));
        addCamera(engine, vec3(0.5f, 2.5f, 5.0f), vec3(0, 0.3f, 0.5f));
        r.create(ecs::Transform{vec3(1, 4, 3)}, ecs::Light{});
        render::SdfSettings sdf;
        sdf.generatedShader = generated;
        const Traced t = trace(engine, 160, 90, render::RenderPath::Deferred, sdf);
        EXPECT_EQ(nonFinite(t.hdr), 0u);
        if (!generated) {
            interpreted = t.color;
            continue;
        }
        const auto cmp = test::compareImages(t.color, interpreted, {2.0 / 255.0, 0.05});
        EXPECT_TRUE(cmp.match) << cmp.message;
    }
}
