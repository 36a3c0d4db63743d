#include <facet/bench/AntiAliasingMeasure.hpp>
#include <facet/bench/BenchScenes.hpp>
#include <facet/render/extract/ExtractRenderWorld.hpp>
#include <facet/runtime/SceneRenderer.hpp>

namespace facet::bench {

namespace {
// The scene of motion frame `f` (0: at rest).
AntiAliasingScene sceneAt(const AntiAliasingCase& which, int f, float step) {
    AntiAliasingScene scene;
    scene.subpixelLights = which.subpixelLights;
    scene.sdfSquare = which.sdfSquare;
    if (which.panCamera)
        scene.cameraYaw = 0.5f * step * float(f);
    else
        scene.squareX = step * float(f);
    return scene;
}
}  // namespace

AntiAliasingReferences antiAliasingReferences(int width, int height, int motionFrames, float step, const AntiAliasingCase& which) {
    auto supersampled = [&](int f) -> std::vector<double> {
        runtime::Engine engine;
        buildAntiAliasingScene(engine, ecs::AntiAliasing::None, sceneAt(which, f, step));
        render::RendererSettings s;
        s.width = 4 * width;
        s.height = 4 * height;
        auto renderer = render::Renderer::create(s);
        if (!renderer) return {};
        auto r = runtime::renderFrames(engine, **renderer, {});
        return r ? boxFilterDisplay(r->color, 4) : std::vector<double>{};
    };
    AntiAliasingReferences refs;
    refs.atRest = supersampled(0);
    for (int f = 1; f <= motionFrames; ++f) refs.inMotion.push_back(supersampled(f));
    return refs;
}

AntiAliasingRun measureAntiAliasing(const render::RendererSettings& settings, ecs::AntiAliasing cameraAntiAliasing,
                                    const AntiAliasingReferences& references, int restFrames, float step, const AntiAliasingCase& which) {
    AntiAliasingRun run;
    runtime::Engine engine;
    const ecs::Entity square = buildAntiAliasingScene(engine, cameraAntiAliasing, sceneAt(which, 0, step));
    ecs::Entity camera{};
    engine.registry().each<ecs::Camera>([&](ecs::Entity e, ecs::Camera&) { camera = e; });
    auto renderer = render::Renderer::create(settings);
    if (!renderer) return run;
    auto frame = [&](render::FrameStats* stats) -> content::ImageRgba8 {
        engine.update(1.0 / 60.0);
        render::ExtractSettings es;
        es.aspect = float(settings.width) / float(settings.height);
        const auto s = (*renderer)->render(render::extractRenderWorld(engine.registry(), es), engine.assets());
        if (!s) return {};
        if (stats) *stats = *s;
        return (*renderer)->readColor();
    };
    double ms = 0.0;
    int timed = 0;
    for (int f = 1; f <= restFrames; ++f) {
        render::FrameStats stats;
        run.atRest.push_back(meanDisplayError(frame(&stats), references.atRest));
        if (f < 2) continue;
        double frameMs = 0.0;
        bool any = false;
        for (const auto& p : stats.passes)
            if ((p.name == "fxaa" || p.name.starts_with("taa")) && p.gpuMs >= 0.0) frameMs += p.gpuMs, any = true;
        if (any) ms += frameMs, ++timed;
    }
    run.gpuMs = timed ? ms / timed : (cameraAntiAliasing == ecs::AntiAliasing::None ? 0.0 : -1.0);
    for (std::size_t f = 0; f < references.inMotion.size(); ++f) {
        const AntiAliasingScene scene = sceneAt(which, int(f) + 1, step);
        engine.registry().patch<ecs::Transform>(square, [&](ecs::Transform& t) { t.translation.x = scene.squareX; });
        engine.registry().patch<ecs::Transform>(camera, [&](ecs::Transform& t) { t.rotation = glm::angleAxis(scene.cameraYaw, vec3(0, 1, 0)); });
        run.inMotion.push_back(meanDisplayError(frame(nullptr), references.inMotion[f]));
    }
    return run;
}

std::vector<double> supersampledStill(const std::function<bool(runtime::Engine&)>& load, const render::RendererSettings& settings) {
    runtime::Engine engine;
    if (!load(engine)) return {};
    render::RendererSettings big = settings;
    big.width = 4 * settings.width;
    big.height = 4 * settings.height;
    big.antiAliasing = render::RendererSettings::AntiAliasing::None;
    auto renderer = render::Renderer::create(big);
    if (!renderer) return {};
    auto r = runtime::renderFrames(engine, **renderer, {});
    return r ? boxFilterDisplay(r->color, 4) : std::vector<double>{};
}

double stillFrameError(const std::function<bool(runtime::Engine&)>& load, const render::RendererSettings& settings,
                       const std::vector<double>& reference) {
    runtime::Engine engine;
    if (!load(engine) || reference.empty()) return -1.0;
    auto renderer = render::Renderer::create(settings);
    if (!renderer) return -1.0;
    auto r = runtime::renderFrames(engine, **renderer, {});
    return r ? meanDisplayError(r->color, reference) : -1.0;
}

}  // namespace facet::bench
