#pragma once
// Renders an engine's scene headlessly with a fresh Renderer (the GL tests' common path); a failure to create the
// renderer or to render fails the calling test.
#include <gtest/gtest.h>

#include <string>

#include <facet/runtime/SceneRenderer.hpp>

namespace facet::test {

inline runtime::SceneRenderResult renderScene(runtime::Engine& engine, const render::RendererSettings& settings,
                                              const runtime::SceneRenderOptions& options = {}) {
    auto renderer = render::Renderer::create(settings);
    EXPECT_TRUE(renderer) << renderer.error().toString();
    if (!renderer) return {};
    auto result = runtime::renderFrames(engine, **renderer, options);
    EXPECT_TRUE(result) << result.error().toString();
    return result ? std::move(*result) : runtime::SceneRenderResult{};
}

// Settings with a size and a path, the rest default.
inline render::RendererSettings sized(int width, int height, render::RenderPath path = render::RenderPath::Forward) {
    render::RendererSettings s;
    s.width = width;
    s.height = height;
    s.path = path;
    return s;
}

// Whether a frame ran the pass of that name.
inline bool hasPass(const render::FrameStats& stats, const std::string& name) {
    for (const auto& p : stats.passes)
        if (p.name == name) return true;
    return false;
}

}  // namespace facet::test
