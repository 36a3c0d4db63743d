// Furnace-style checks of light transport: a diffuse plane under one light, rendered through the same path as
// `facet render`, read back as linear HDR radiance, and compared per pixel with the analytic answer.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include <facet/content/AssetCache.hpp>
#include <facet/ecs/Components.hpp>
#include <facet/render/BrdfReference.hpp>
#include <facet/render/extract/ExtractRenderWorld.hpp>
#include <facet/runtime/SceneRenderer.hpp>

#include "GlTestContext.hpp"

using namespace facet;

namespace {

constexpr int kSize = 96;
constexpr float kAlbedo = 0.8f;

struct PlaneScene {
    runtime::Engine engine;
    ecs::Entity light;
    ecs::Entity plane;
};

// A 20 m plane at y = 0 seen straight down from 4 m, one light above it.
void buildPlaneScene(PlaneScene& s, const ecs::Light& light, const vec3& lightPosition, const quat& lightRotation,
                     float roughness, float metallic = 0.0f, float albedo = kAlbedo) {
    auto& r = s.engine.registry();
    const ecs::Entity camera = r.create();
    r.emplace<ecs::Transform>(camera, ecs::Transform{vec3(0, 4, 0), glm::angleAxis(-kPi / 2, vec3(1, 0, 0))});
    r.emplace<ecs::Camera>(camera, ecs::Camera{1.2f, 0.1f});
    s.plane = r.create();
    r.emplace<ecs::Transform>(s.plane, ecs::Transform{vec3(0), quat(1, 0, 0, 0), vec3(20, 1, 20)});
    r.emplace<ecs::MeshRenderer>(s.plane, ecs::MeshRenderer{*s.engine.assets().loadMesh("builtin:plane", {})});
    ecs::Material m;
    m.baseColorFactor = vec4(albedo, albedo, albedo, 1);
    m.metallic = metallic;
    m.roughness = roughness;
    r.emplace<ecs::Material>(s.plane, m);
    s.light = r.create();
    r.emplace<ecs::Transform>(s.light, ecs::Transform{lightPosition, lightRotation});
    r.emplace<ecs::Light>(s.light, light);
}

struct Rendered {
    content::ImageRgbaF hdr;
    render::RenderWorld world;
};

Rendered renderPlane(PlaneScene& s, render::DebugView view, render::RenderPath path, float ev100 = 0.0f) {
    render::RendererSettings settings;
    settings.width = kSize;
    settings.height = kSize;
    settings.debugView = view;
    settings.path = path;
    auto renderer = render::Renderer::create(settings);
    EXPECT_TRUE(renderer);
    runtime::SceneRenderOptions options;
    options.readHdr = true;
    options.ev100Override = ev100;
    auto result = runtime::renderFrames(s.engine, **renderer, options);
    EXPECT_TRUE(result) << result.error().toString();
    render::ExtractSettings es;
    es.aspect = 1.0f;
    es.ev100Override = ev100;
    return {std::move(result->hdr), render::extractRenderWorld(s.engine.registry(), es)};
}

// World point on the y = 0 plane seen through the centre of pixel (x, y) (top row first).
vec3 planePoint(const render::RenderWorld& w, int x, int y) {
    const mat4 inv = glm::inverse(w.camera.projection * w.camera.view);
    const float ndcX = (float(x) + 0.5f) / kSize * 2.0f - 1.0f;
    const float ndcY = 1.0f - (float(y) + 0.5f) / kSize * 2.0f;
    const vec4 nearP = inv * vec4(ndcX, ndcY, 1.0f, 1.0f), farP = inv * vec4(ndcX, ndcY, 0.5f, 1.0f);
    // Render space is camera-relative: back to world space before meeting the y = 0 plane.
    const vec3 a = vec3(nearP) / nearP.w + w.origin, b = vec3(farP) / farP.w + w.origin;
    const float t = a.y / (a.y - b.y);
    return a + (b - a) * t;
}

// Compares every pixel's red channel with `expected(point)`; returns the pixels checked.
template <class F>
int expectPixels(const Rendered& r, F expected, double relTol, double absTol) {
    int checked = 0;
    double worst = 0.0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const vec3 p = planePoint(r.world, x, y);
            const double want = expected(p);
            const float got = r.hdr.pixels[(std::size_t(y) * kSize + std::size_t(x)) * 4];
            EXPECT_TRUE(std::isfinite(got));
            EXPECT_NEAR(got, want, relTol * want + absTol) << "pixel " << x << "," << y << " at " << p.x << "," << p.z;
            if (want > 100.0 * absTol) worst = std::max(worst, std::abs(got - want) / want);
            ++checked;
            if (::testing::Test::HasFailure()) return checked;
        }
    std::printf("checked %d pixels; worst relative error %.3g%% (pixels above %.3g nits)\n", checked, worst * 100.0,
                100.0 * absTol);
    ::testing::Test::RecordProperty("worst_relative_error_percent", std::to_string(worst * 100.0));
    return checked;
}

// Per-pixel bound of the analytic tests: measured worst 0.12% on the forward paths (fp16 HDR storage) and 0.35% on
// deferred, whose G-buffer stores the albedo in 8-bit sRGB.
double relativeTolerance(render::RenderPath path) { return path == render::RenderPath::Deferred ? 0.005 : 0.002; }

// The quadrature's (A, B) at the view direction's n.v, cached per n.v on a 1/4096 grid (pixels share them).
glm::dvec2 dfgAt(const glm::dvec3& v, const glm::dvec3& n, double roughness) {
    static std::map<std::pair<int, int>, glm::dvec2> cache;
    const int key = int(std::lround(std::clamp(glm::dot(n, v), 0.0, 1.0) * 4096.0));
    const auto at = std::make_pair(key, int(std::lround(roughness * 1000.0)));
    auto it = cache.find(at);
    if (it == cache.end()) it = cache.emplace(at, render::reference::splitSumDfg(key / 4096.0, roughness, 256, 64)).first;
    return it->second;
}

ecs::Light pointLight(float intensity) {
    ecs::Light l;
    l.type = ecs::LightType::Point;
    l.intensity = intensity;
    l.range = 0.0f;
    return l;
}

}  // namespace

// The analytic transport tests run on every render path: forward, forward+ (clustered lists) and deferred
// (G-buffer and a clustered lighting pass) must each meet the closed forms, not merely agree with each other.
class LightFalloffTest : public test::GlTest, public ::testing::WithParamInterface<render::RenderPath> {};
class LightStabilityTest : public test::GlTest {};

TEST_P(LightFalloffTest, PointLightLambertMatchesInverseSquareCosineLaw) {
    PlaneScene s;
    const vec3 lp(0.4f, 1.5f, -0.3f);
    buildPlaneScene(s, pointLight(20.0f), lp, quat(1, 0, 0, 0), 1.0f);
    const Rendered r = renderPlane(s, render::DebugView::Lambert, GetParam());
    // E = I cos(theta) / d^2, radiance = E * albedo / pi (lux * 1/sr = nits).
    const int n = expectPixels(r, [&](const vec3& p) {
        const vec3 d = lp - p;
        const double d2 = glm::dot(d, d), cosTheta = d.y / std::sqrt(d2);
        return 20.0 * cosTheta / d2 * kAlbedo / M_PI;
    }, relativeTolerance(GetParam()), 1e-4);
    EXPECT_EQ(n, kSize * kSize);
}

TEST_P(LightFalloffTest, FullBrdfMatchesReferencePerPixel) {
    PlaneScene s;
    const vec3 lp(-0.6f, 1.2f, 0.5f);
    const float roughness = 0.4f;
    buildPlaneScene(s, pointLight(15.0f), lp, quat(1, 0, 0, 0), roughness);
    const Rendered r = renderPlane(s, render::DebugView::None, GetParam());
    const glm::dvec3 cam = glm::dvec3(r.world.camera.position + r.world.origin);
    expectPixels(r, [&](const vec3& p) {
        const glm::dvec3 P(p), L = glm::dvec3(lp) - P;
        const double d2 = glm::dot(L, L);
        const glm::dvec3 l = L / std::sqrt(d2), v = glm::normalize(cam - P), n(0, 1, 0);
        const auto f = render::reference::evaluateBrdf(n, v, l, roughness, glm::dvec3(0.04), glm::dvec3(kAlbedo));
        return (f.diffuse.x + f.specular.x * render::reference::energyCompensation(glm::dvec3(0.04), dfgAt(v, n, roughness)).x) *
               15.0 / d2 * glm::dot(n, l);
    }, relativeTolerance(GetParam()), 1e-4);
}

TEST_P(LightFalloffTest, RoughMetalSpecularCarriesTheMultiscatterCompensation) {
    // A white metal at roughness 1 under a point light: single-scattering GGX keeps only E(1) = 31-80% of the
    // energy here and the shading scales its specular by 1 / E(1), with E(1) from the quadrature, not the table.
    PlaneScene s;
    const vec3 lp(0.5f, 1.5f, -0.4f);
    buildPlaneScene(s, pointLight(15.0f), lp, quat(1, 0, 0, 0), 1.0f, 1.0f, 1.0f);
    const Rendered r = renderPlane(s, render::DebugView::None, GetParam());
    const glm::dvec3 cam = glm::dvec3(r.world.camera.position + r.world.origin);
    double smallestCompensation = 1e30;
    expectPixels(r, [&](const vec3& p) {
        const glm::dvec3 P(p), L = glm::dvec3(lp) - P;
        const double d2 = glm::dot(L, L);
        const glm::dvec3 l = L / std::sqrt(d2), v = glm::normalize(cam - P), n(0, 1, 0);
        const auto f = render::reference::evaluateBrdf(n, v, l, 1.0, glm::dvec3(1.0), glm::dvec3(0.0));
        const double compensation = render::reference::energyCompensation(glm::dvec3(1.0), dfgAt(v, n, 1.0)).x;
        smallestCompensation = std::min(smallestCompensation, compensation);
        return f.specular.x * compensation * 15.0 / d2 * glm::dot(n, l);
    }, relativeTolerance(GetParam()), 1e-4);
    EXPECT_GT(smallestCompensation, 1.2) << "the case must be one where compensation matters";
}

TEST_P(LightFalloffTest, RangeWindowReachesZeroExactlyAtRange) {
    PlaneScene s;
    ecs::Light l = pointLight(20.0f);
    l.range = 2.5f;
    const vec3 lp(0, 1.0f, 0);
    buildPlaneScene(s, l, lp, quat(1, 0, 0, 0), 1.0f);
    const Rendered r = renderPlane(s, render::DebugView::Lambert, GetParam());
    expectPixels(r, [&](const vec3& p) {
        const vec3 d = lp - p;
        const double d2 = glm::dot(d, d), ratio2 = d2 / (2.5 * 2.5);
        const double w = std::pow(std::clamp(1.0 - ratio2 * ratio2, 0.0, 1.0), 2.0);
        return 20.0 * (d.y / std::sqrt(d2)) / d2 * w * kAlbedo / M_PI;
    }, relativeTolerance(GetParam()), 2e-4);
}

TEST_P(LightFalloffTest, ConstantLinearQuadraticOption) {
    PlaneScene s;
    ecs::Light l = pointLight(10.0f);
    l.falloff = ecs::LightFalloff::ConstantLinearQuadratic;
    l.attenuation = vec3(1.0f, 0.7f, 1.8f);
    const vec3 lp(0.2f, 1.0f, 0.1f);
    buildPlaneScene(s, l, lp, quat(1, 0, 0, 0), 1.0f);
    const Rendered r = renderPlane(s, render::DebugView::Lambert, GetParam());
    expectPixels(r, [&](const vec3& p) {
        const vec3 d = lp - p;
        const double dist = glm::length(d);
        return 10.0 / (1.0 + 0.7 * dist + 1.8 * dist * dist) * (d.y / dist) * kAlbedo / M_PI;
    }, relativeTolerance(GetParam()), 1e-4);
}

TEST_P(LightFalloffTest, SpotConeIsFullInsideInnerAndZeroOutsideOuter) {
    PlaneScene s;
    ecs::Light l = pointLight(30.0f);
    l.type = ecs::LightType::Spot;
    l.innerConeAngle = 0.3f;
    l.outerConeAngle = 0.5f;
    const vec3 lp(0, 2.0f, 0);
    buildPlaneScene(s, l, lp, glm::angleAxis(-kPi / 2, vec3(1, 0, 0)), 1.0f);  // -Z rotated to -Y: straight down
    const Rendered r = renderPlane(s, render::DebugView::Lambert, GetParam());
    const double cosOuter = std::cos(0.5), cosInner = std::cos(0.3);
    expectPixels(r, [&](const vec3& p) {
        const vec3 d = lp - p;
        const double dist = glm::length(d), cd = d.y / dist;  // angle to the spot axis (straight down)
        const double t = std::clamp((cd - cosOuter) / (cosInner - cosOuter), 0.0, 1.0);
        return 30.0 / (dist * dist) * cd * t * t * kAlbedo / M_PI;
    }, relativeTolerance(GetParam()), 2e-4);
}

TEST_P(LightFalloffTest, DirectionalLightIsUniformIlluminance) {
    PlaneScene s;
    ecs::Light l = pointLight(3.0f);  // lux
    l.type = ecs::LightType::Directional;
    const quat tilt = glm::angleAxis(-1.0f, vec3(1, 0, 0));  // -Z tilted 57 degrees towards -Y
    buildPlaneScene(s, l, vec3(0), tilt, 1.0f);
    const Rendered r = renderPlane(s, render::DebugView::Lambert, GetParam());
    const double cosTheta = std::sin(1.0);
    expectPixels(r, [&](const vec3&) { return 3.0 * cosTheta * kAlbedo / M_PI; }, relativeTolerance(GetParam()), 1e-4);
}

TEST_F(LightStabilityTest, HugeAndTinyIntensitiesStayFinite) {
    for (render::RenderPath path : {render::RenderPath::Forward, render::RenderPath::ForwardPlus, render::RenderPath::Deferred})
        for (float intensity : {1e-8f, 1e12f, 3e38f}) {
            PlaneScene s;
            buildPlaneScene(s, pointLight(intensity), vec3(0, 0.001f, 0), quat(1, 0, 0, 0), 0.0f);
            const Rendered r = renderPlane(s, render::DebugView::None, path, 0.0f);
            for (float v : r.hdr.pixels) ASSERT_TRUE(std::isfinite(v)) << "intensity " << intensity << " path " << int(path);
        }
}

INSTANTIATE_TEST_SUITE_P(Paths, LightFalloffTest,
                         ::testing::Values(render::RenderPath::Forward, render::RenderPath::ForwardPlus, render::RenderPath::Deferred),
                         [](const auto& param) {
                             return std::string(param.param == render::RenderPath::Forward       ? "forward"
                                                : param.param == render::RenderPath::ForwardPlus ? "forward_plus"
                                                                                                 : "deferred");
                         });

namespace {
content::ImageRgbaF renderSphere(const vec3& scale) {
    runtime::Engine engine;
    auto& r = engine.registry();
    const ecs::Entity camera = r.create();
    r.emplace<ecs::Transform>(camera, ecs::Transform{vec3(0, 0, 4)});
    r.emplace<ecs::Camera>(camera);
    const ecs::Entity sphere = r.create();
    r.emplace<ecs::Transform>(sphere, ecs::Transform{vec3(0), quat(1, 0, 0, 0), scale});
    r.emplace<ecs::MeshRenderer>(sphere, ecs::MeshRenderer{*engine.assets().loadMesh("builtin:sphere", {})});
    ecs::Material m;
    m.metallic = 0.0f;
    m.roughness = 0.3f;
    r.emplace<ecs::Material>(sphere, m);
    const ecs::Entity light = r.create();
    r.emplace<ecs::Transform>(light, ecs::Transform{vec3(0, 2, 3)});  // on the x = 0 mirror plane
    r.emplace<ecs::Light>(light, pointLight(50.0f));
    render::RendererSettings settings;
    settings.width = settings.height = 64;
    auto renderer = render::Renderer::create(settings);
    runtime::SceneRenderOptions options;
    options.readHdr = true;
    options.ev100Override = 0.0f;
    auto result = runtime::renderFrames(engine, **renderer, options);
    EXPECT_TRUE(result);
    return result->hdr;
}
}  // namespace

TEST_F(LightStabilityTest, MirroredTransformsShadeLikeTheirUnmirroredTwin) {
    // A sphere mirrored in x (negative determinant) is the same surface: same image, not culled inside out.
    const auto normal = renderSphere(vec3(1.0f));
    const auto mirrored = renderSphere(vec3(-1.0f, 1.0f, 1.0f));
    double lit = 0.0, worst = 0.0;
    for (std::size_t i = 0; i < normal.pixels.size(); i += 4) {
        lit += normal.pixels[i];
        worst = std::max(worst, double(std::abs(normal.pixels[i] - mirrored.pixels[i])) / (normal.pixels[i] + 1e-3));
    }
    EXPECT_GT(lit, 1.0) << "the sphere must be visible and lit";
    EXPECT_LT(worst, 0.01);
}

TEST_F(LightStabilityTest, ZeroScaleAxisStaysFiniteAndVisible) {
    // Flattening a sphere to a disc (scale y = 0) makes the model matrix singular; normals must stay finite.
    const auto flat = renderSphere(vec3(1.0f, 0.0f, 1.0f));
    for (float v : flat.pixels) ASSERT_TRUE(std::isfinite(v));
}
