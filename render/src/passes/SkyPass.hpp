#pragma once
// SkyPass: the environment as the background, into the HDR target where no geometry is (runs only when the
// scene has an Environment).
#include "Frame.hpp"

namespace facet::render {

class SkyPass {
public:
    // The feature's pass (scenes with an environment): behind everything on the HDR target.
    void declare(graph::FrameGraph& graph, Frame& frame);
    // Expects the HDR framebuffer bound with this frame's depth, and the environment bound (unit::SourceEnvironment).
    core::Expected<void> execute(PassContext& ctx);

private:
    gl::VertexArray empty_;
};

}  // namespace facet::render
