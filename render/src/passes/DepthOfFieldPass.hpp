#pragma once
// DepthOfFieldPass: the thin lens's blur on the lit HDR frame, by gathering at full or half resolution (or, in
// the fast mode, from a blur pyramid). Declared only for a camera with a
// lens (RenderCamera::lensRadius > 0) and depth of field on; a pinhole frame has no such pass and is unchanged.
#include "Frame.hpp"

namespace facet::render {

// The circle of confusion: render::CircleOfConfusion (RenderWorld.hpp), which the shader evaluates per pixel.
class DepthOfFieldPass {
public:
    void declare(graph::FrameGraph& graph, Frame& frame);

private:
    void declarePyramid(graph::FrameGraph& graph, Frame& frame);         // RendererSettings::DepthOfFieldMode::Pyramid
    void declareHalfResolution(graph::FrameGraph& graph, Frame& frame);  // the gather, RendererSettings::dofHalfResolution
    // The gather or the pyramid's blend from `source` at `scale` of the frame's resolution.
    core::Expected<void> execute(const Frame& frame, const gl::Texture2D& source, const gl::Texture2D& depth, float scale = 1.0f);
    void drawFullscreen();
    gl::VertexArray empty_;
};

}  // namespace facet::render
