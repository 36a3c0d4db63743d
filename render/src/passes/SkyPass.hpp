#pragma once
// SkyPass: the environment as the background, into the HDR target where no geometry is (runs only when the
// scene has an Environment).
#include "PassContext.hpp"

namespace facet::render {

class SkyPass {
public:
    // Expects the HDR framebuffer bound with this frame's depth, and the environment bound (kSourceEnvironmentUnit).
    core::Expected<void> execute(PassContext& ctx);

private:
    gl::VertexArray empty_;
};

}  // namespace facet::render
