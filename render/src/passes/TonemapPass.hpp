#pragma once
// TonemapPass: pre-exposed HDR -> the selected tone curve -> sRGB encoding, into the display target.
#include "Frame.hpp"

namespace facet::render {

class TonemapPass {
public:
    // The feature's pass: the HDR target into the display target (the frame's output).
    void declare(graph::FrameGraph& graph, Frame& frame);
    core::Expected<void> execute(PassContext& ctx);

private:
    gl::VertexArray empty_;
};

}  // namespace facet::render
