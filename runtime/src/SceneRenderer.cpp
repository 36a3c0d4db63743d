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
        engine.update(options.frameSeconds);
        render::ExtractSettings extract;
        extract.aspect = float(renderer.width()) / float(renderer.height());
        extract.ev100Override = options.ev100Override;
        const render::RenderWorld world = render::extractRenderWorld(engine.registry(), extract);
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
