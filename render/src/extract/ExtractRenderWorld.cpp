// ECS -> RenderWorld. Materials are de-duplicated per entity (one RenderMaterial per drawn entity for now);
// entities with a MeshRenderer but no Material get the glTF default material.
#include <algorithm>
#include <cmath>
#include <limits>

#include <facet/core/OnceLog.hpp>
#include <facet/ecs/Components.hpp>
#include <facet/render/extract/ExtractRenderWorld.hpp>

#include "ExtractSdf.hpp"

namespace facet::render {
namespace {

RenderMaterial toRenderMaterial(const ecs::Material& m) {
    RenderMaterial r;
    r.baseColor = m.baseColorFactor;
    r.emissive = m.emissive * m.emissiveStrength;
    r.metallic = m.metallic;
    r.roughness = m.roughness;
    r.normalScale = m.normalScale;
    r.occlusionStrength = m.occlusionStrength;
    r.alphaCutoff = m.alphaCutoff;
    r.alphaMode = static_cast<RenderAlphaMode>(static_cast<int>(m.alphaMode));
    r.doubleSided = m.doubleSided;
    r.baseColorTexture = m.baseColorTexture;
    r.metallicRoughnessTexture = m.metallicRoughnessTexture;
    r.normalTexture = m.normalTexture;
    r.occlusionTexture = m.occlusionTexture;
    r.emissiveTexture = m.emissiveTexture;
    const ecs::TextureTransform* transforms[] = {&m.baseColorTransform, &m.metallicRoughnessTransform, &m.normalTransform,
                                                 &m.occlusionTransform, &m.emissiveTransform};
    for (std::size_t slot = 0; slot < 5; ++slot) {
        vec3 row0, row1;
        transforms[slot]->rows(row0, row1);
        r.uvTransforms[2 * slot] = vec4(row0, float(transforms[slot]->texCoord));
        r.uvTransforms[2 * slot + 1] = vec4(row1, 0.0f);
    }
    return r;
}

// Rigid part of a world matrix (camera scale would skew the view).
mat4 rigidInverse(const mat4& world) {
    const vec3 x = glm::normalize(vec3(world[0])), y0 = vec3(world[1]);
    const vec3 z = glm::normalize(glm::cross(x, y0));
    const vec3 y = glm::cross(z, x);
    mat4 r(vec4(x, 0.0f), vec4(y, 0.0f), vec4(z, 0.0f), world[3]);
    return glm::inverse(r);
}

// Draws and their materials; returns how many entities were skipped for non-finite transforms.
std::size_t extractDraws(const ecs::Registry& registry, RenderWorld& world) {
    std::size_t skipped = 0;
    registry.each<ecs::MeshRenderer, ecs::WorldTransform>(
        [&](ecs::Entity e, const ecs::MeshRenderer& mr, const ecs::WorldTransform& wt) {
            if (mr.mesh.isNull()) return;
            if (!isFinite(wt.matrix)) {
                ++skipped;
                return;
            }
            const ecs::Material* m = registry.tryGet<ecs::Material>(e);
            world.materials.push_back(m ? toRenderMaterial(*m) : toRenderMaterial(ecs::Material{}));
            world.draws.push(wt.matrix, mr.mesh, static_cast<std::uint32_t>(world.materials.size() - 1), mr.castsShadows, e.packed());
        });
    return skipped;
}

// Lights, packed for the GPU; returns how many were skipped (non-finite transform or direction).
std::size_t extractLights(const ecs::Registry& registry, RenderWorld& world) {
    std::size_t skipped = 0;
    registry.each<ecs::Light, ecs::WorldTransform>([&](ecs::Entity, const ecs::Light& l, const ecs::WorldTransform& wt) {
        if (!isFinite(wt.matrix)) {
            ++skipped;
            return;
        }
        if (l.intensity <= 0.0f) return;
        const vec3 position(wt.matrix[3]);
        const vec3 forward = -vec3(wt.matrix[2]);  // lights shine down their local -Z
        if (!(glm::length(forward) > 0.0f)) {
            ++skipped;
            return;
        }
        world.lights.push_back(makeLight({.kind = static_cast<LightKind>(static_cast<int>(l.type)),
                                          .position = position,
                                          .direction = forward,
                                          .color = l.color,
                                          .intensity = l.intensity,
                                          .range = l.range,
                                          .innerCone = l.innerConeAngle,
                                          .outerCone = l.outerConeAngle,
                                          .constantLinearQuadratic = l.falloff == ecs::LightFalloff::ConstantLinearQuadratic,
                                          .attenuation = l.attenuation}));
        world.lightCastsShadows.push_back(l.castsShadows ? 1 : 0);
    });
    return skipped;
}

void extractEnvironment(const ecs::Registry& registry, const ExtractSettings& settings, RenderWorld& world) {
    // Environment: the one with the lowest entity index, like the camera.
    std::uint32_t environmentIndex = std::numeric_limits<std::uint32_t>::max();
    std::size_t environments = 0;
    registry.each<ecs::Environment>([&](ecs::Entity e, const ecs::Environment& env) {
        ++environments;
        if (e.index >= environmentIndex) return;
        environmentIndex = e.index;
        RenderEnvironment r;
        r.map = env.map;
        auto finiteOr0 = [](const vec3& v) { return isFinite(v) ? glm::max(v, vec3(0.0f)) : vec3(0.0f); };
        r.zenith = finiteOr0(env.zenith);
        r.horizon = finiteOr0(env.horizon);
        r.ground = finiteOr0(env.ground);
        const float sunLength = glm::length(env.sunDirection);
        r.sunDirection = std::isfinite(sunLength) && sunLength > 0.0f ? env.sunDirection / sunLength : vec3(0.0f, 1.0f, 0.0f);
        r.sunCosRadius = env.sunAngularRadius > 0.0f && std::isfinite(env.sunAngularRadius)
                             ? std::cos(std::min(env.sunAngularRadius, 0.5f)) : 1.0f;
        r.sunRadiance = std::isfinite(env.sunRadiance) ? std::max(env.sunRadiance, 0.0f) : 0.0f;
        r.intensity = std::isfinite(env.intensity) ? std::max(env.intensity, 0.0f) : 0.0f;
        r.rotation = std::isfinite(env.rotation) ? env.rotation : 0.0f;
        world.environment = r;
    });
    if (environments > 1) core::warnOnce(settings.warnings, "environments", std::to_string(environments) + " Environment components; using the first");
}

// The active camera's settings and world matrix (a default one framing the draws when the scene has none).
ecs::Camera activeCamera(const ecs::Registry& registry, const ExtractSettings& settings, const RenderWorld& world, mat4& cameraWorld) {
    // Active camera: lowest entity index, for a deterministic choice.
    const ecs::Camera* camera = nullptr;
    cameraWorld = mat4(1.0f);
    std::uint32_t cameraIndex = std::numeric_limits<std::uint32_t>::max();
    registry.each<ecs::Camera, ecs::WorldTransform>([&](ecs::Entity e, const ecs::Camera& c, const ecs::WorldTransform& wt) {
        if (e.index < cameraIndex && isFinite(wt.matrix)) {
            cameraIndex = e.index;
            camera = &c;
            cameraWorld = wt.matrix;
        }
    });
    ecs::Camera cam;
    if (camera) {
        cam = *camera;
    } else {
        // Frame the draws' origins from +Z so that a scene without a camera still shows something.
        vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
        for (const mat4& m : world.draws.model) {
            lo = glm::min(lo, vec3(m[3]));
            hi = glm::max(hi, vec3(m[3]));
        }
        const vec3 center = world.draws.size() ? (lo + hi) * 0.5f : vec3(0.0f);
        const float radius = world.draws.size() ? glm::length(hi - lo) * 0.5f + 1.0f : 1.0f;
        const float distance = radius / std::sin(cam.verticalFov * 0.5f);
        cameraWorld = glm::translate(mat4(1.0f), center + vec3(0.0f, 0.0f, distance));
        core::warnOnce(settings.warnings, "no camera", "scene has no camera; using a default camera framing the scene");
    }
    return cam;
}

}  // namespace

RenderWorld extractRenderWorld(const ecs::Registry& registry, const ExtractSettings& settings) {
    RenderWorld world;
    const std::size_t skipped = extractDraws(registry, world) + extractLights(registry, world);
    extractEnvironment(registry, settings, world);
    mat4 cameraWorld(1.0f);
    ecs::Camera cam = activeCamera(registry, settings, world, cameraWorld);
    if (settings.view) {
        cameraWorld = settings.view->cameraWorld;
        cam.verticalFov = settings.view->verticalFov;
        cam.nearPlane = settings.view->nearPlane;
    }
    // Re-base everything on the camera (see RenderWorld::origin).
    world.origin = vec3(cameraWorld[3]);
    for (mat4& m : world.draws.model) m[3] = vec4(vec3(m[3]) - world.origin, 1.0f);
    for (RenderLight& l : world.lights) l.position -= world.origin;
    extractSdf(registry, world.origin, world.sdf, settings.warnings);
    cameraWorld[3] = vec4(0.0f, 0.0f, 0.0f, 1.0f);
    world.camera.view = rigidInverse(cameraWorld);
    world.camera.position = vec3(0.0f);
    world.camera.nearPlane = cam.nearPlane;
    world.camera.verticalFov = cam.verticalFov;
    world.camera.projection = reversedZInfinitePerspective(cam.verticalFov, settings.aspect, cam.nearPlane);
    world.camera.ev100 = settings.ev100Override ? *settings.ev100Override : ev100FromCamera(cam.aperture, cam.shutter, cam.iso);
    auto finiteIn = [](float v, float lo, float hi, float fallback) { return std::isfinite(v) ? std::clamp(v, lo, hi) : fallback; };
    world.camera.exposureCompensation = finiteIn(cam.exposureCompensation, -20.0f, 20.0f, 0.0f);
    world.camera.exposure = exposureFromEv100(world.camera.ev100 - world.camera.exposureCompensation);
    world.camera.autoExposure = cam.autoExposure && !settings.ev100Override;  // an explicit EV100 wins
    world.camera.adaptationToBright = finiteIn(cam.adaptationToBright, 0.0f, 1e30f, 0.0f);
    world.camera.adaptationToDark = finiteIn(cam.adaptationToDark, 0.0f, 1e30f, 0.0f);
    world.camera.meteringLow = finiteIn(cam.meteringLow, 0.0f, 1.0f, 0.1f);
    world.camera.meteringHigh = std::max(finiteIn(cam.meteringHigh, 0.0f, 1.0f, 0.9f), world.camera.meteringLow);
    world.camera.centreWeighted = cam.centreWeighted;
    world.camera.focusDistance = cam.focusDistance;
    world.camera.reflections = cam.screenSpaceReflections;
    world.camera.fxaa = cam.antiAliasing == ecs::AntiAliasing::Fxaa;
    world.camera.taa = cam.antiAliasing == ecs::AntiAliasing::Taa;
    world.camera.bloom = std::isfinite(cam.bloom) ? std::clamp(cam.bloom, 0.0f, 1.0f) : 0.0f;
    world.camera.lensRadius = cam.depthOfField ? focalLength(cam.sensorHeight, cam.verticalFov) / (2.0f * cam.aperture) : 0.0f;

    if (skipped)
        core::warnOnce(settings.warnings, "non-finite transforms " + std::to_string(skipped),
                       std::to_string(skipped) + " entities with non-finite transforms were not rendered");
    return world;
}

}  // namespace facet::render
