#pragma once
// The engine loop: a fixed-timestep simulation with a variable-rate render (Fiedler, "Fix Your Timestep!").
// update(frameSeconds) accumulates real time, runs the fixed systems once per whole timestep (at most
// maxFixedStepsPerFrame, dropping the rest so a stall cannot spiral), then the per-frame systems, then
// transform propagation, so that render extraction sees current world matrices. Each fixed step sees the input
// edges collected since the previous one (Input.hpp), and entities with ecs::InterpolateTransform are shown
// blended between their last two stepped poses by interpolationAlpha() (TransformInterpolation.hpp).
#include <algorithm>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <facet/content/AssetCache.hpp>
#include <facet/core/Error.hpp>
#include <facet/core/JobSystem.hpp>
#include <facet/core/OnceLog.hpp>
#include <facet/ecs/Registry.hpp>
#include <facet/ecs/Scheduler.hpp>

namespace facet::runtime {

struct EngineSettings {
    double fixedTimestep = 1.0 / 60.0;  // seconds
    int maxFixedStepsPerFrame = 8;
    unsigned threads = 0;  // job system size for parallel systems; 0: one per hardware thread
};

// The engine's clock as an ECS resource: registry.context<Time>(), written by Engine::update before any system
// runs (alpha and steps once the frame's fixed steps are done).
struct Time {
    double frameSeconds = 0.0;            // this frame's time (real, clamped, or the App's fixed frame time)
    double fixedTimestep = 1.0 / 60.0;    // seconds per fixed step
    double elapsed = 0.0;                 // simulated seconds: at the step's start in a fixed system, else after the frame's steps
    double alpha = 0.0;                   // interpolation alpha (Engine::interpolationAlpha) after this frame's steps
    std::uint64_t frame = 0;              // updates so far, this one included
    int stepsThisFrame = 0;
};

class Engine {
public:
    using System = std::function<void(ecs::Registry&, double dtSeconds)>;

    explicit Engine(EngineSettings settings = {});

    // Fixed-step systems go through ecs::Scheduler. addFixedSystem registers an `exclusive` system (it may do
    // anything, so it runs alone, in registration order); addParallelSystem returns the builder on which the
    // system declares what it reads and writes, so that non-conflicting systems run concurrently. The step's
    // dt is fixedTimestep. The builder is valid until the next add call.
    void addFixedSystem(std::string name, System system);
    ecs::Scheduler::SystemBuilder addParallelSystem(std::string name, System system);
    // Once per update, after the fixed steps, with the frame's real dt; in registration order.
    void addFrameSystem(std::string name, System system);
    const ecs::Scheduler& scheduler() const { return scheduler_; }
    void update(double frameSeconds);

    // Loads a built-in scene by name, or a scene file, adding its entities to the registry.
    core::Expected<void> loadScene(std::string_view sceneOrFile);
    // Replaces the scene (hot reload, level restart): the new one is loaded into a scratch engine first, and
    // only when that succeeds are the entities and assets replaced. Systems and registry resources (Input, the
    // game's own) stay. On failure the current scene is untouched.
    core::Expected<void> replaceScene(std::string_view sceneOrFile);

    ecs::Registry& registry() { return registry_; }
    const ecs::Registry& registry() const { return registry_; }
    content::AssetCache& assets() { return assets_; }
    const content::AssetCache& assets() const { return assets_; }
    // The engine's worker pool (EngineSettings::threads), created on first use; the renderer can share it
    // (RendererSettings::jobs) for CPU work that splits, such as shadow volume extraction.
    core::JobSystem& jobs();
    // The causes of per-frame warnings (render extraction's) already reported for this scene: each is reported
    // once, and again after the next loadScene.
    core::OnceLog& frameWarnings() { return frameWarnings_; }
    std::uint64_t fixedStepCount() const { return fixedSteps_; }
    double simulatedSeconds() const { return double(fixedSteps_) * settings_.fixedTimestep; }
    // How far real time has run past the last fixed step, in steps: 0..1 (1 only after a dropped backlog).
    double interpolationAlpha() const { return std::min(accumulator_ / settings_.fixedTimestep, 1.0); }
    const EngineSettings& settings() const { return settings_; }

private:
    struct NamedSystem {
        std::string name;
        System run;
    };
    EngineSettings settings_;
    ecs::Registry registry_;
    content::AssetCache assets_;
    ecs::Scheduler scheduler_;
    std::unique_ptr<core::JobSystem> jobs_;  // created on the first fixed step or jobs() call
    std::vector<NamedSystem> frameSystems_;
    core::OnceLog frameWarnings_;
    double accumulator_ = 0.0;
    std::uint64_t fixedSteps_ = 0;
};

}  // namespace facet::runtime
