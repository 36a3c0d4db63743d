#include <chrono>

#include <facet/render/extract/ExtractRenderWorld.hpp>
#include <facet/runtime/SceneRenderer.hpp>

namespace facet::runtime {

namespace {
using Clock = std::chrono::steady_clock;
double msBetween(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }
}  // namespace

core::Expected<FrameTimings> renderScene(Engine& engine, render::Renderer& renderer, double frameSeconds,
                                         std::optional<float> ev100Override) {
    const auto t0 = Clock::now();
    render::ExtractSettings extract;
    extract.aspect = float(renderer.width()) / float(renderer.height());
    extract.ev100Override = ev100Override;
    extract.warnings = &engine.frameWarnings();
    render::RenderWorld world = render::extractRenderWorld(engine.registry(), extract);
    world.deltaSeconds = float(frameSeconds);
    FrameTimings timings;
    timings.extractMs = msBetween(t0, Clock::now());
    auto stats = renderer.render(world, engine.assets());
    if (!stats) return std::unexpected(stats.error());
    timings.stats = *stats;
    return timings;
}

core::Expected<SceneRenderResult> renderFrames(Engine& engine, render::Renderer& renderer,
                                               const SceneRenderOptions& options) {
    SceneRenderResult result;
    const int frames = std::max(options.frames, 1);
    for (int i = 0; i < frames; ++i) {
        if (options.presentTo) {
            options.presentTo->pollEvents();
            if (options.presentTo->shouldClose()) break;
        }
        const auto t0 = Clock::now();
        engine.update(options.frameSeconds);
        result.updateMs.push_back(msBetween(t0, Clock::now()));
        auto frame = renderScene(engine, renderer, options.frameSeconds, options.ev100Override);
        if (!frame) return std::unexpected(frame.error());
        result.extractMs.push_back(frame->extractMs);
        result.frames.push_back(frame->stats);
        if (options.presentTo) {
            renderer.presentToDefaultFramebuffer();
            options.presentTo->swapBuffers();
        }
    }
    result.color = renderer.readColor();
    if (options.readHdr) result.hdr = renderer.readHdr();
    return result;
}

}  // namespace facet::runtime
