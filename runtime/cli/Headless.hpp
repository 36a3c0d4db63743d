#pragma once
// What the bench commands share: the headless GL context they run in, and rendering a scene's frames with a
// fresh renderer. Both print the reason and return nothing when they fail.
#include <memory>
#include <optional>
#include <string_view>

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

// GPU ms per frame of the passes whose names start with `prefix` (one feature's passes), the mean over frames
// 2..N (the first compiles shaders); -1 with fewer than two frames.
inline double passGpuMs(const runtime::SceneRenderResult& result, std::string_view prefix) {
    if (result.frames.size() < 2) return -1.0;
    double ms = 0.0;
    for (std::size_t f = 1; f < result.frames.size(); ++f)
        for (const render::PassTiming& p : result.frames[f].passes)
            if (p.name.starts_with(prefix) && p.gpuMs >= 0.0) ms += p.gpuMs;
    return ms / double(result.frames.size() - 1);
}

}  // namespace facet::cli
