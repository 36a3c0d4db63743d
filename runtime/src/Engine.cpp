#include <algorithm>
#include <cmath>

#include <facet/content/BuiltinScenes.hpp>
#include <facet/content/SceneFormat.hpp>
#include <facet/ecs/Hierarchy.hpp>
#include <facet/runtime/Engine.hpp>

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
    int steps = 0;
    while (accumulator_ >= settings_.fixedTimestep && steps < settings_.maxFixedStepsPerFrame) {
        if (scheduler_.size()) {
            if (!jobs_) jobs_ = std::make_unique<core::JobSystem>(settings_.threads);
            scheduler_.run(registry_, *jobs_);
        }
        registry_.advanceTick();
        accumulator_ -= settings_.fixedTimestep;
        ++fixedSteps_;
        ++steps;
    }
    if (steps == settings_.maxFixedStepsPerFrame) accumulator_ = std::min(accumulator_, settings_.fixedTimestep);
    for (auto& s : frameSystems_) s.run(registry_, frameSeconds);
    ecs::updateWorldTransforms(registry_);
}

core::Expected<void> Engine::loadScene(std::string_view sceneOrFile) {
    auto loaded = content::isBuiltinScene(sceneOrFile) ? content::loadBuiltinScene(sceneOrFile, registry_, assets_)
                                                       : content::loadScene(std::string(sceneOrFile), registry_, assets_);
    if (!loaded) return std::unexpected(loaded.error());
    ecs::updateWorldTransforms(registry_);
    return {};
}

}  // namespace facet::runtime
