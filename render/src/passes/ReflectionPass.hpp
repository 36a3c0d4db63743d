#pragma once
// ReflectionPass: screen-space reflections (RendererSettings::reflections, docs/architecture.md "Screen-space
// reflections"). Declared only for a camera with screenSpaceReflections; a frame without them has none of its
// passes, targets or shader variants. Two halves:
//   declareTrace, once depth and the rays' start surfaces exist and before opaque shading: the hierarchical-Z
//     pyramid of the frame's depth, then one ray per opaque pixel into the Reflections target that shading
//     blends into its image-based specular light (HAS_SSR);
//   declareHistory, once the lit HDR frame is complete (before depth of field and tonemapping): the frame's
//     colour copied into a persistent texture and pre-filtered into its pyramid, which the next frame's rays
//     read, reprojected with the camera's motion.
// The default colour source is the previous frame because shading needs the reflections while it runs (they
// replace part of the IBL inside the split sum); a frame with no usable history (the first, a resize, the first
// after frames without reflections) reflects nothing, so the renderer renders a priming frame first
// (needsHistory). With ReflectionSettings::Source::ThisFrame, declareThisFrame replaces both halves.
#include "Frame.hpp"

namespace facet::render {

class ReflectionPass {
public:
    static bool wanted(const RenderWorld& world, const RendererSettings& settings);
    // True when this frame would trace without a previous frame of this size to read.
    bool needsHistory(int width, int height) const { return !history_.valid || history_.width != width || history_.height != height; }
    void invalidate() { history_.valid = false; }
    void declareTrace(graph::FrameGraph& graph, Frame& frame);
    void declareHistory(graph::FrameGraph& graph, Frame& frame);
    // ReflectionSettings::Source::ThisFrame, once opaque shading (SSR_SPLIT) is done and before the sky and
    // transparent surfaces: this frame's colour pre-filtered, the pyramid, the rays, and the composite.
    void declareThisFrame(graph::FrameGraph& graph, Frame& frame);

private:
    struct History {
        bool valid = false;
        int width = 0, height = 0;
        mat4 viewProjection{1.0f};  // of the frame it holds, in that frame's render space
        vec3 origin{0.0f};          // that frame's render-space origin (world)
        float exposure = 1.0f;      // its pre-exposure
    };
    core::Expected<void> buildHiZ(const Frame& frame, const gl::Texture2D& depth, const gl::Texture2D& hiz);
    // The hierarchical-Z pyramid and the rays, reading reflected radiance from `colour` (the history, or this
    // frame's pyramid when `thisFrame`).
    void declareHiZAndTrace(graph::FrameGraph& graph, Frame& frame, graph::TextureId colour, bool thisFrame);
    core::Expected<void> trace(const Frame& frame, const graph::PassResources& r, graph::TextureId hiz, graph::TextureId surface,
                               graph::TextureId history, bool thisFrame);
    void drawFullscreen();
    core::Expected<void> capture(const Frame& frame, const gl::Texture2D& hdr, const gl::Texture2D& history);
    History history_;
    graph::TextureId historyId_;  // this frame's persistent history (version 0: the previous frame)
    gl::VertexArray empty_;
};

}  // namespace facet::render
