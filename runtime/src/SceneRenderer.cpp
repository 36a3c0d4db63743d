#include <chrono>

#include <facet/render/extract/ExtractRenderWorld.hpp>
#include <facet/runtime/SceneRenderer.hpp>

namespace facet::runtime {

core::Expected<SceneRenderResult> renderFrames(Engine& engine, render::Renderer& renderer,
                                               const SceneRenderOptions& options) {
    SceneRenderResult result;
    const int frames = std::max(options.frames, 1);
    for (int i = 0; i < frames; ++i) {
        if (options.presentTo) {
            options.presentTo->pollEvents();
            if (options.presentTo->shouldClose()) break;
        }
        using Clock = std::chrono::steady_clock;
        auto ms = [](Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
        const auto t0 = Clock::now();
        engine.update(options.frameSeconds);
        const auto t1 = Clock::now();
        render::ExtractSettings extract;
        extract.aspect = float(renderer.width()) / float(renderer.height());
        extract.ev100Override = options.ev100Override;
        extract.warnings = &engine.frameWarnings();
        render::RenderWorld world = render::extractRenderWorld(engine.registry(), extract);
        world.deltaSeconds = float(options.frameSeconds);
        result.updateMs.push_back(ms(t0, t1));
        result.extractMs.push_back(ms(t1, Clock::now()));
        auto stats = renderer.render(world, engine.assets());
        if (!stats) return std::unexpected(stats.error());
        result.frames.push_back(*stats);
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
