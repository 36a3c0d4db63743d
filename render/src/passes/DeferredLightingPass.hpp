#pragma once
// DeferredLightingPass: one full-screen pass that shades every G-buffer pixel with its cluster's lights and the
// environment (deferred_lighting.frag), adding onto the emission the geometry pass wrote into the HDR target.
#include <cstdint>
#include <unordered_map>

#include "Frame.hpp"

namespace facet::render {

struct GBufferTextures {
    const gl::Texture2D* baseColor = nullptr;
    const gl::Texture2D* normal = nullptr;
    const gl::Texture2D* material = nullptr;
    const gl::Texture2D* depth = nullptr;
};

class DeferredLightingPass {
public:
    // The feature's pass: reads GBuffer, SceneTargets' depth, the light lists and the shadow mask when there is
    // one, and adds the lighting onto the HDR target.
    void declare(graph::FrameGraph& graph, Frame& frame);
    // `lightBits` are ForwardPass's light-kind variant bits for this frame.
    core::Expected<void> execute(PassContext& ctx, const GBufferTextures& gbuffer, std::uint32_t lightBits);

private:
    gl::VertexArray empty_;
    std::unordered_map<std::uint32_t, const gl::Program*> programs_;
};

}  // namespace facet::render
