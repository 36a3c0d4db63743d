#include <algorithm>
#include <cmath>

#include <facet/render/GpuLayouts.hpp>
#include "DepthOfFieldPass.hpp"

namespace facet::render {

void DepthOfFieldPass::declare(graph::FrameGraph& graph, Frame& frame) {
    // The lit frame is copied aside, then gathered from the copy back into the HDR target, which tonemapping and
    // readHdr() read as before.
    // The handles each pass's setup makes, for its execution.
    struct Handles {
        graph::TextureId lit, copy, depth;
    };
    auto h = std::make_shared<Handles>();
    graph.addPass("dof copy",
                  [&, h](graph::PassBuilder& b) {
                      h->lit = b.read(graph.blackboard().get<SceneTargets>().hdr);
                      h->copy = b.write(b.createTexture("dof source", {frame.ctx.targets.width, frame.ctx.targets.height, gl::Format::Rgba16F}));
                  },
                  [h](const graph::PassResources& r) -> core::Expected<void> {
                      gl::copyTexture(r.texture(h->lit), r.texture(h->copy));
                      return {};
                  });
    graph.addPass("dof gather",
                  [&, h](graph::PassBuilder& b) {
                      auto t = graph.blackboard().get<SceneTargets>();
                      b.read(h->copy);
                      h->depth = b.read(t.depth);
                      t.hdr = b.writeColor(t.hdr);
                      graph.blackboard().put(t);
                  },
                  [this, &frame, h](const graph::PassResources& r) { return execute(frame, r.texture(h->copy), r.texture(h->depth)); });
}

core::Expected<void> DepthOfFieldPass::execute(const Frame& frame, const gl::Texture2D& source, const gl::Texture2D& depth) {
    static constexpr std::string_view kFiles[] = {"fullscreen.vert", "dof_gather.frag"};
    auto program = frame.ctx.shaders.program(kFiles, {});
    if (!program) return std::unexpected(program.error());
    if (!empty_.name()) empty_ = gl::VertexArray::createEmpty();
    const int height = frame.ctx.targets.height;
    const CircleOfConfusion coc = CircleOfConfusion::of(frame.world.camera, height);
    const float maxRadius = std::max(1.0f, frame.settings.dofMaxRadius * float(height));
    gl::applyState({});
    (*program)->use();
    (*program)->set(0, vec4(coc.scale, coc.inverseFocus, frame.world.camera.nearPlane, maxRadius));
    (*program)->set(1, std::clamp(frame.settings.dofSamples, 1, 1024));
    gl::bindTexture(unit::DofColor, source);
    gl::bindTexture(unit::SceneDepth, depth);
    empty_.bind();
    gl::drawFullscreenTriangle();
    return {};
}

}  // namespace facet::render
