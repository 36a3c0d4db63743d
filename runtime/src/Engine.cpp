#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include <facet/content/BuiltinScenes.hpp>
#include <facet/content/FileFormat.hpp>
#include <facet/content/GltfImporter.hpp>
#include <facet/content/SceneFormat.hpp>
#include <facet/core/File.hpp>
#include <facet/core/Log.hpp>
#include <facet/ecs/Components.hpp>
#include <facet/ecs/Hierarchy.hpp>
#include <facet/runtime/Engine.hpp>
#include <facet/runtime/Input.hpp>

#include "TransformInterpolation.hpp"

namespace facet::runtime {

Engine::Engine(EngineSettings settings) : settings_(settings) {
    if (!(settings_.fixedTimestep > 0.0)) settings_.fixedTimestep = 1.0 / 60.0;
    settings_.maxFixedStepsPerFrame = std::max(settings_.maxFixedStepsPerFrame, 1);
}

void Engine::addFixedSystem(std::string name, System system) { addParallelSystem(std::move(name), std::move(system)).exclusive(); }

ecs::Scheduler::SystemBuilder Engine::addParallelSystem(std::string name, System system) {
    const double dt = settings_.fixedTimestep;
    return scheduler_.add(std::move(name), [run = std::move(system), dt](ecs::Registry& r) { run(r, dt); });
}
void Engine::addFrameSystem(std::string name, System system) { frameSystems_.push_back({std::move(name), std::move(system)}); }

void Engine::update(double frameSeconds) {
    if (!std::isfinite(frameSeconds) || frameSeconds < 0.0) frameSeconds = 0.0;
    accumulator_ += frameSeconds;
    Input& input = registry_.context<Input>();
    Time& time = registry_.context<Time>();
    time.frameSeconds = frameSeconds;
    time.fixedTimestep = settings_.fixedTimestep;
    ++time.frame;
    restoreSteppedPoses(registry_);
    int steps = 0;
    while (accumulator_ >= settings_.fixedTimestep && steps < settings_.maxFixedStepsPerFrame) {
        recordPoseBeforeStep(registry_);
        time.elapsed = simulatedSeconds();
        input.beginFixedStep();
        if (scheduler_.size()) {
            scheduler_.run(registry_, jobs());
        }
        input.endFixedStep();
        registry_.advanceTick();
        accumulator_ -= settings_.fixedTimestep;
        ++fixedSteps_;
        ++steps;
    }
    time.elapsed = simulatedSeconds();
    if (steps == settings_.maxFixedStepsPerFrame) accumulator_ = std::min(accumulator_, settings_.fixedTimestep);
    time.alpha = interpolationAlpha();
    time.stepsThisFrame = steps;
    showBlendedPoses(registry_, float(time.alpha));
    for (auto& s : frameSystems_) s.run(registry_, frameSeconds);
    ecs::updateWorldTransforms(registry_);
}

namespace {

// A model file brings geometry but often no camera or light: add a camera that frames the model's bounds
// (looking down -Z from the front, slightly above), a three-point light rig scaled to its size, and the default
// procedural sky when the model brings no environment.
void addViewingRig(ecs::Registry& r, const content::AssetCache& assets) {
    vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    r.each<ecs::MeshRenderer, ecs::WorldTransform>([&](ecs::Entity, const ecs::MeshRenderer& mr, const ecs::WorldTransform& w) {
        const content::MeshAsset* m = assets.mesh(mr.mesh);
        if (!m || !isFinite(w.matrix)) return;
        const content::Bounds b = m->data.bounds();
        for (int i = 0; i < 8; ++i) {
            const vec3 corner((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y, (i & 4) ? b.max.z : b.min.z);
            const vec3 p = vec3(w.matrix * vec4(corner, 1.0f));
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
    });
    if (lo.x > hi.x) lo = hi = vec3(0.0f);
    const vec3 center = (lo + hi) * 0.5f;
    const float radius = std::max(glm::length(hi - lo) * 0.5f, 1e-3f);
    bool hasCamera = false, hasLight = false, hasEnvironment = false;
    r.each<ecs::Camera>([&](ecs::Entity, const ecs::Camera&) { hasCamera = true; });
    r.each<ecs::Environment>([&](ecs::Entity, const ecs::Environment&) { hasEnvironment = true; });
    r.each<ecs::Light>([&](ecs::Entity, const ecs::Light&) { hasLight = true; });
    if (!hasCamera) {
        ecs::Camera cam;
        cam.nearPlane = radius * 0.01f;
        // f/1.4, 1/30 s, ISO 1600: EV100 1.9, which exposes the rig's few lux of illuminance to mid-grey.
        cam.aperture = 1.4f;
        cam.shutter = 1.0f / 30.0f;
        cam.iso = 1600.0f;
        const float distance = radius / std::sin(cam.verticalFov * 0.5f) * 1.1f;
        const quat pitch = glm::angleAxis(-0.25f, vec3(1, 0, 0));
        const vec3 eye = center + pitch * vec3(0, 0, distance);
        r.create(ecs::Name{"Default camera"}, ecs::Transform{eye, pitch}, cam);
    }
    if (!hasEnvironment) {
        // The default procedural sky as ambient light and reflections: 0.5 nits at the horizon gives ~1.5 lux
        // of fill, under the key light's 8 lux.
        ecs::Environment sky;
        sky.intensity = 0.5f;
        r.create(ecs::Name{"Default sky"}, sky);
    }
    if (!hasLight) {
        // Key, fill and rim as directional lights in lux, so they light any scale of model alike.
        struct RigLight {
            const char* name;
            vec3 euler;
            float lux;
        } rig[] = {{"Key light", vec3(-0.6f, 0.5f, 0), 8.0f}, {"Fill light", vec3(-0.3f, -0.9f, 0), 3.0f},
                   {"Rim light", vec3(-0.5f, 2.8f, 0), 4.0f}};
        for (const RigLight& l : rig) {
            ecs::Light light;
            light.type = ecs::LightType::Directional;
            light.intensity = l.lux;
            r.create(ecs::Name{l.name}, ecs::Transform{vec3(0.0f), quat(l.euler)}, light);
        }
    }
}

bool isModelFile(std::string_view path) { return content::isModel(content::fileFormatOf(std::filesystem::path(path))); }

// Adds a built-in scene, a scene file or a model (with its viewing rig) to `registry`, its assets to `assets`.
core::Expected<void> loadInto(std::string_view sceneOrFile, ecs::Registry& registry, content::AssetCache& assets) {
    if (isModelFile(sceneOrFile)) {
        auto imported = content::importGltf(std::string(sceneOrFile), registry, assets);
        if (!imported) return std::unexpected(imported.error());
        ecs::updateWorldTransforms(registry);
        addViewingRig(registry, assets);
        ecs::updateWorldTransforms(registry);
        return {};
    }
    auto loaded = content::isBuiltinScene(sceneOrFile) ? content::loadBuiltinScene(sceneOrFile, registry, assets)
                                                       : content::loadScene(std::string(sceneOrFile), registry, assets);
    if (!loaded) return std::unexpected(loaded.error());
    ecs::updateWorldTransforms(registry);
    return {};
}

}  // namespace

core::Expected<void> Engine::loadScene(std::string_view sceneOrFile) {
    frameWarnings_.reset();
    return loadInto(sceneOrFile, registry_, assets_);
}

core::Expected<void> Engine::replaceScene(std::string_view sceneOrFile) {
    // The scene is loaded into a scratch registry first, with a fresh asset cache under the same policy: a
    // failure leaves the current scene as it was. The second load, into this registry, finds every mesh and
    // texture in that cache already, so nothing is decoded twice; the new cache's id makes the renderer drop
    // the old scene's GPU copies.
    content::AssetCache fresh;
    fresh.setAllowOutsideContentRoot(assets_.allowsOutsideContentRoot());
    {
        ecs::Registry scratch;
        if (auto checked = loadInto(sceneOrFile, scratch, fresh); !checked) return checked;
    }
    registry_.clear();
    frameWarnings_.reset();
    auto loaded = loadInto(sceneOrFile, registry_, fresh);
    assets_ = std::move(fresh);
    // The file was read twice; should it have changed in between and no longer load, the scene is empty until
    // the next good save (which reloads again), and the error says why.
    return loaded;
}

core::JobSystem& Engine::jobs() {
    if (!jobs_) jobs_ = std::make_unique<core::JobSystem>(settings_.threads);
    return *jobs_;
}

}  // namespace facet::runtime
