#include <algorithm>
#include <cmath>

#include <facet/render/GpuLayouts.hpp>
#include "DepthOfFieldPass.hpp"

namespace facet::render {

CircleOfConfusion CircleOfConfusion::of(const RenderCamera& camera, int height) {
    // projection[1][1] = 1 / tan(fov / 2) for the reversed-Z perspective.
    CircleOfConfusion c;
    c.scale = camera.lensRadius * camera.projection[1][1] * 0.5f * float(height);
    c.inverseFocus = 1.0f / std::max(camera.focusDistance, 1e-6f);
    return c;
}

void DepthOfFieldPass::declare(graph::FrameGraph& graph, Frame& frame) {
    // The lit frame is copied aside, then gathered from the copy back into the HDR target, which tonemapping and
    // readHdr() read as before.
    auto copy = std::make_shared<graph::TextureId>();
    graph.addPass("dof copy",
                  [&, copy](graph::PassBuilder& b) {
                      const auto t = graph.blackboard().get<SceneTargets>();
                      b.read(t.hdr);
                      *copy = b.write(b.createTexture("dof source", {frame.ctx.targets.width, frame.ctx.targets.height, gl::Format::Rgba16F}));
                  },
                  [&frame, copy](const graph::PassResources& r) -> core::Expected<void> {
                      gl::copyTexture(frame.ctx.targets.hdr, r.texture(*copy));
                      return {};
                  });
    graph.addPass("dof gather",
                  [&, copy](graph::PassBuilder& b) {
                      auto t = graph.blackboard().get<SceneTargets>();
                      b.read(*copy);
                      b.read(t.depth);
                      t.hdr = b.writeColor(t.hdr);
                      graph.blackboard().put(t);
                  },
                  [this, &frame, copy](const graph::PassResources& r) { return execute(frame, r.texture(*copy), frame.ctx.targets.depth); });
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
