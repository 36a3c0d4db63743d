#pragma once
// TonemapPass: pre-exposed HDR -> the selected tone curve -> sRGB encoding, into the display target; with FXAA
// (a camera's antiAliasing) into a transient target that declareFxaa's pass anti-aliases into the display
// target, since FXAA works on the display-encoded values the eye sees.
#include "Frame.hpp"

namespace facet::render {

class TonemapPass {
public:
    // The feature's pass: the HDR target into the display target (the frame's output), or into the transient
    // target FXAA reads.
    void declare(graph::FrameGraph& graph, Frame& frame);
    void declareFxaa(graph::FrameGraph& graph, Frame& frame);
    core::Expected<void> execute(PassContext& ctx);

private:
    graph::TextureId tonemapped_;  // this frame's FXAA input
    gl::VertexArray empty_;
};

}  // namespace facet::render
