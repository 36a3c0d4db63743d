#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <facet/core/OnceLog.hpp>
#include <facet/ecs/Components.hpp>
#include <facet/ecs/Hierarchy.hpp>
#include <facet/render/extract/ExtractRenderWorld.hpp>

using namespace facet;

TEST(ExposureTest, Ev100FollowsTheSunny16RuleAndFrostbiteScale) {
    // f/16, 1/100 s, ISO 100 is EV100 = log2(256 * 100) = 14.64 (Lagarde 2014, sec. 5.1).
    EXPECT_NEAR(render::ev100FromCamera(16.0f, 0.01f, 100.0f), std::log2(25600.0f), 1e-4f);
    // Doubling ISO lowers EV100 by one stop.
    EXPECT_NEAR(render::ev100FromCamera(2.8f, 1.0f / 60, 800.0f) - render::ev100FromCamera(2.8f, 1.0f / 60, 1600.0f), 1.0f, 1e-5f);
    EXPECT_NEAR(render::exposureFromEv100(0.0f), 1.0f / 1.2f, 1e-7f);
    EXPECT_NEAR(render::exposureFromEv100(1.0f), 1.0f / 2.4f, 1e-7f);
}

TEST(ProjectionTest, ReversedZInfiniteMapsNearToOneAndInfinityToZero) {
    const mat4 p = render::reversedZInfinitePerspective(1.0f, 16.0f / 9.0f, 0.1f);
    auto depth = [&](float z) {
        const vec4 c = p * vec4(0, 0, z, 1);
        return c.z / c.w;
    };
    EXPECT_NEAR(depth(-0.1f), 1.0f, 1e-6f);
    EXPECT_NEAR(depth(-1.0f), 0.1f, 1e-6f);
    EXPECT_NEAR(depth(-1e7f), 0.0f, 1e-7f);
    EXPECT_GT(depth(-1e7f), 0.0f) << "still in front of the far 'plane' at infinity";
    const vec4 edge = p * vec4(0, std::tan(0.5f) * 5.0f, -5.0f, 1);
    EXPECT_NEAR(edge.y / edge.w, 1.0f, 1e-5f) << "vertical fov reaches the top of the screen";
}

TEST(ExtractTest, PicksLowestIndexCameraAndPacksLightsAndDraws) {
    ecs::Registry r;
    const auto cam1 = r.create(), cam2 = r.create();
    r.emplace<ecs::Transform>(cam1, ecs::Transform{vec3(1, 2, 3)});
    r.emplace<ecs::Camera>(cam1, ecs::Camera{0.5f, 0.2f, 16.0f, 0.01f, 100.0f});
    r.emplace<ecs::Transform>(cam2, ecs::Transform{vec3(9, 9, 9)});
    r.emplace<ecs::Camera>(cam2);
    const auto spot = r.create();
    r.emplace<ecs::Transform>(spot, ecs::Transform{vec3(0, 5, 0), glm::angleAxis(-kPi / 2, vec3(1, 0, 0))});
    ecs::Light l;
    l.type = ecs::LightType::Spot;
    l.color = vec3(1, 0.5f, 0.25f);
    l.intensity = 100.0f;
    l.innerConeAngle = 0.2f;
    l.outerConeAngle = 0.4f;
    r.emplace<ecs::Light>(spot, l);
    const auto off = r.create();
    r.emplace<ecs::Transform>(off);
    r.emplace<ecs::Light>(off, ecs::Light{.intensity = 0.0f});  // contributes nothing: not extracted
    const auto mesh = r.create();
    r.emplace<ecs::Transform>(mesh, ecs::Transform{vec3(0, 0, -4)});
    r.emplace<ecs::MeshRenderer>(mesh, ecs::MeshRenderer{MeshHandle{0, 0}});
    const auto broken = r.create();
    r.emplace<ecs::Transform>(broken, ecs::Transform{vec3(INFINITY, 0, 0)});
    r.emplace<ecs::MeshRenderer>(broken, ecs::MeshRenderer{MeshHandle{0, 0}});
    ecs::updateWorldTransforms(r);

    const auto w = render::extractRenderWorld(r, {});
    EXPECT_EQ(w.origin, vec3(1, 2, 3)) << "render space is camera-relative";
    EXPECT_EQ(w.camera.position, vec3(0.0f));
    EXPECT_EQ(vec3(w.camera.view[3]), vec3(0.0f)) << "the view matrix is a rotation only";
    EXPECT_NEAR(w.camera.ev100, std::log2(25600.0f), 1e-4f);
    ASSERT_EQ(w.lights.size(), 1u);
    const auto& g = w.lights[0];
    EXPECT_EQ(g.kind, render::LightKind::Spot);
    EXPECT_NEAR(glm::length(g.direction - vec3(0, -1, 0)), 0.0f, 1e-6f);
    EXPECT_EQ(g.position, vec3(0, 5, 0) - vec3(1, 2, 3));
    EXPECT_EQ(g.radiance, vec3(100, 50, 25));
    // Cone: cos(outer) maps to 0, cos(inner) maps to 1.
    EXPECT_NEAR(std::cos(0.4f) * g.coneScale + g.coneOffset, 0.0f, 1e-5f);
    EXPECT_NEAR(std::cos(0.2f) * g.coneScale + g.coneOffset, 1.0f, 1e-4f);
    // Packed for the GPU only at upload: the kind as the shader's float code, the slot in colorIntensity.w.
    const render::GpuLight packed = render::packLight(g, 3);
    EXPECT_EQ(packed.directionType.w, 1.0f);
    EXPECT_EQ(vec3(packed.positionRange), g.position);
    EXPECT_EQ(packed.colorIntensity, vec4(100, 50, 25, 3));
    EXPECT_EQ(packed.spotFalloff.x, g.coneScale);
    ASSERT_EQ(w.draws.size(), 1u) << "the entity with an infinite transform is skipped";
    const auto w2 = render::extractRenderWorld(r, {.aspect = 1.0f, .ev100Override = 3.0f});
    EXPECT_EQ(w2.camera.ev100, 3.0f);
}

TEST(ExtractTest, SceneWithoutCameraGetsOneThatSeesTheDraws) {
    ecs::Registry r;
    const auto mesh = r.create();
    r.emplace<ecs::Transform>(mesh, ecs::Transform{vec3(10, 0, 0)});
    r.emplace<ecs::MeshRenderer>(mesh, ecs::MeshRenderer{MeshHandle{0, 0}});
    ecs::updateWorldTransforms(r);
    const auto w = render::extractRenderWorld(r, {});
    const vec4 clip = w.camera.projection * w.camera.view * vec4(vec3(10, 0, 0) - w.origin, 1.0f);
    EXPECT_GT(clip.w, 0.0f);
    EXPECT_LE(std::abs(clip.x / clip.w), 1.0f);
    EXPECT_LE(std::abs(clip.y / clip.w), 1.0f);
}

TEST(ExtractTest, AViewOverrideRendersFromItsPoseWithTheSceneCamerasExposure) {
    ecs::Registry r;
    const auto camera = r.create();
    r.emplace<ecs::Transform>(camera, ecs::Transform{vec3(0, 0, 5)});
    r.emplace<ecs::Camera>(camera, ecs::Camera{});
    r.get<ecs::Camera>(camera).exposureCompensation = 1.5f;
    const auto mesh = r.create();
    r.emplace<ecs::Transform>(mesh, ecs::Transform{vec3(10, 0, 0)});
    r.emplace<ecs::MeshRenderer>(mesh, ecs::MeshRenderer{MeshHandle{0, 0}});
    ecs::updateWorldTransforms(r);
    render::ExtractSettings settings;
    // An editor camera at (10, 2, 8) looking down -Z, narrower than the scene's.
    settings.view = render::ExtractSettings::View{glm::translate(mat4(1.0f), vec3(10, 2, 8)), 0.5f, 0.1f};
    const auto w = render::extractRenderWorld(r, settings);
    EXPECT_EQ(w.origin, vec3(10, 2, 8)) << "render space is re-based on the view, not the scene camera";
    EXPECT_EQ(vec3(w.draws.model[0][3]), vec3(0, -2, -8));
    EXPECT_EQ(w.camera.verticalFov, 0.5f);
    EXPECT_EQ(w.camera.nearPlane, 0.1f);
    EXPECT_EQ(w.camera.exposureCompensation, 1.5f) << "exposure still comes from the scene camera";
    const vec4 clip = w.camera.projection * w.camera.view * vec4(vec3(w.draws.model[0][3]), 1.0f);
    EXPECT_NEAR(clip.x / clip.w, 0.0f, 1e-6f);
}

TEST(ExtractTest, AFrameLoopWarnsOncePerCauseNotEveryFrame) {
    ecs::Registry r;
    const auto mesh = r.create();
    r.emplace<ecs::Transform>(mesh, ecs::Transform{vec3(0, 0, 0)});
    r.emplace<ecs::MeshRenderer>(mesh, ecs::MeshRenderer{MeshHandle{0, 0}});
    const auto broken = r.create();
    r.emplace<ecs::Transform>(broken, ecs::Transform{vec3(NAN, 0, 0)});
    r.emplace<ecs::MeshRenderer>(broken, ecs::MeshRenderer{MeshHandle{0, 0}});
    ecs::updateWorldTransforms(r);
    std::vector<std::string> warnings;
    core::setLogSink([&](core::LogLevel level, std::string_view m) {
        if (level == core::LogLevel::Warning) warnings.emplace_back(m);
    });
    core::OnceLog once;
    render::ExtractSettings settings;
    settings.warnings = &once;
    for (int frame = 0; frame < 60; ++frame) (void)render::extractRenderWorld(r, settings);
    EXPECT_EQ(warnings, (std::vector<std::string>{"scene has no camera; using a default camera framing the scene",
                                                  "1 entities with non-finite transforms were not rendered"}))
        << "60 frames, two causes, two warnings";
    once.reset();  // a new scene
    (void)render::extractRenderWorld(r, settings);
    EXPECT_EQ(warnings.size(), 4u) << "reported again for the next scene";
    (void)render::extractRenderWorld(r, {});
    (void)render::extractRenderWorld(r, {});
    EXPECT_EQ(warnings.size(), 8u) << "without a OnceLog every extraction warns";
    core::setLogSink(nullptr);
}

TEST(NormalMatrixTest, FiniteForSingularAndOutwardForMirrored) {
    const mat3 flat = render::normalMatrixOf(glm::scale(mat4(1.0f), vec3(2.0f, 0.0f, 3.0f)));
    const vec3 up = glm::normalize(flat * vec3(0, 1, 0));
    EXPECT_TRUE(isFinite(vec4(up, 0.0f)));
    EXPECT_NEAR(up.y, 1.0f, 1e-6f) << "a disc flattened along y still faces +y";
    const mat3 mirror = render::normalMatrixOf(glm::scale(mat4(1.0f), vec3(-1.0f, 1.0f, 1.0f)));
    EXPECT_NEAR(glm::normalize(mirror * vec3(1, 0, 0)).x, -1.0f, 1e-6f) << "the +x normal of a mirrored mesh points to -x";
    const mat4 skew = glm::rotate(glm::scale(mat4(1.0f), vec3(1.0f, 4.0f, 0.5f)), 0.7f, vec3(1, 1, 0));
    const mat3 reference = glm::transpose(glm::inverse(mat3(skew)));
    for (const vec3& n : {vec3(1, 0, 0), vec3(0, 1, 0), glm::normalize(vec3(1, 2, 3))})
        EXPECT_LT(glm::length(glm::normalize(render::normalMatrixOf(skew) * n) - glm::normalize(reference * n)), 1e-5f);
}
