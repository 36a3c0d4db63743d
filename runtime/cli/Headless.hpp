#pragma once
// What the bench commands share: the headless GL context they run in, and rendering a scene's frames with a
// fresh renderer. Both print the reason and return nothing when they fail.
#include <memory>
#include <optional>

#include <facet/runtime/GlContext.hpp>
#include <facet/runtime/SceneRenderer.hpp>

#include "OptionTable.hpp"

namespace facet::cli {

inline std::unique_ptr<runtime::GlContext> headlessContextOrReport() {
    runtime::ContextOptions options;
    options.kind = runtime::ContextKind::Headless;
    auto context = runtime::createGlContext(options);
    if (!context) {
        printError(context.error());
        return nullptr;
    }
    return std::move(*context);
}

// The renderer stays with the frames, for read-backs after them.
struct BenchRun {
    std::unique_ptr<render::Renderer> renderer;
    runtime::SceneRenderResult frames;
};

inline std::optional<BenchRun> benchFrames(runtime::Engine& engine, const render::RendererSettings& settings, int frames, bool readHdr = false) {
    auto renderer = render::Renderer::create(settings);
    if (!renderer) {
        printError(renderer.error());
        return std::nullopt;
    }
    runtime::SceneRenderOptions options;
    options.frames = frames;
    options.readHdr = readHdr;
    auto result = runtime::renderFrames(engine, **renderer, options);
    if (!result) {
        printError(result.error());
        return std::nullopt;
    }
    return BenchRun{std::move(*renderer), std::move(*result)};
}

}  // namespace facet::cli
