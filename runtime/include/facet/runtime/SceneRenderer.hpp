#pragma once
// The headless render path shared by `facet render` and the frame-capture tests: run the engine for N frames,
// extract, render, and read the result back.
#include <optional>

#include <facet/content/Image.hpp>
#include <facet/core/Error.hpp>
#include <facet/render/Renderer.hpp>
#include <facet/runtime/Engine.hpp>
#include <facet/runtime/GlContext.hpp>

namespace facet::runtime {

struct SceneRenderOptions {
    int frames = 1;
    double frameSeconds = 1.0 / 60.0;    // simulated time per frame (deterministic, not wall-clock)
    std::optional<float> ev100Override;  // --exposure
    bool readHdr = false;
    GlContext* presentTo = nullptr;      // a window to show frames in, or null
};

struct SceneRenderResult {
    content::ImageRgba8 color;
    content::ImageRgbaF hdr;  // filled when readHdr
    std::vector<render::FrameStats> frames;
    std::vector<double> updateMs, extractMs;  // per frame: engine update (simulation), render extraction
};

// One frame of the engine's current state, without an update: extract the render world and render it.
// `frameSeconds` is the time since the previous frame (automatic exposure adapts by it).
struct FrameTimings {
    render::FrameStats stats;
    double extractMs = 0.0;
};
core::Expected<FrameTimings> renderScene(Engine& engine, render::Renderer& renderer, double frameSeconds,
                                         std::optional<float> ev100Override = std::nullopt);

core::Expected<SceneRenderResult> renderFrames(Engine& engine, render::Renderer& renderer,
                                               const SceneRenderOptions& options);

}  // namespace facet::runtime
