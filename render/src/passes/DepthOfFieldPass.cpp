#include <algorithm>
#include <cmath>

#include <facet/render/GpuLayouts.hpp>
#include "BlurPyramid.hpp"
#include "DepthOfFieldPass.hpp"

namespace facet::render {

void DepthOfFieldPass::declare(graph::FrameGraph& graph, Frame& frame) {
    if (frame.settings.dofMode == RendererSettings::DepthOfFieldMode::Pyramid) {
        declarePyramid(graph, frame);
        return;
    }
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

void DepthOfFieldPass::declarePyramid(graph::FrameGraph& graph, Frame& frame) {
    // The lit frame is copied into level 0 of a mip chain deep enough for the largest circle (level log2(r)) and
    // blurred down it, then read back into the HDR target.
    struct Handles {
        graph::TextureId lit, pyramid, depth;
    };
    auto h = std::make_shared<Handles>();
    const int w = frame.ctx.targets.width, height = frame.ctx.targets.height;
    const float maxRadius = std::max(1.0f, frame.settings.dofMaxRadius * float(height));
    const int levels = pyramidLevelCount(w, height, int(std::ceil(std::log2(maxRadius))) + 1);
    graph.addPass("dof pyramid",
                  [&, h](graph::PassBuilder& b) {
                      h->lit = b.read(graph.blackboard().get<SceneTargets>().hdr);
                      h->pyramid = b.write(b.createTexture("dof pyramid", {w, height, gl::Format::Rgba16F, levels}));
                  },
                  [&frame, h](const graph::PassResources& r) -> core::Expected<void> {
                      gl::copyTexture(r.texture(h->lit), r.texture(h->pyramid));
                      return buildBlurPyramid(frame.ctx.shaders, r.texture(h->pyramid));
                  });
    graph.addPass("dof blend",
                  [&, h](graph::PassBuilder& b) {
                      auto t = graph.blackboard().get<SceneTargets>();
                      b.read(h->pyramid);
                      h->depth = b.read(t.depth);
                      t.hdr = b.writeColor(t.hdr);
                      graph.blackboard().put(t);
                  },
                  [this, &frame, h](const graph::PassResources& r) { return execute(frame, r.texture(h->pyramid), r.texture(h->depth)); });
}

core::Expected<void> DepthOfFieldPass::execute(const Frame& frame, const gl::Texture2D& source, const gl::Texture2D& depth) {
    const bool pyramid = frame.settings.dofMode == RendererSettings::DepthOfFieldMode::Pyramid;
    static constexpr std::string_view kGather[] = {"fullscreen.vert", "dof_gather.frag"};
    static constexpr std::string_view kPyramid[] = {"fullscreen.vert", "dof_pyramid.frag"};
    auto program = frame.ctx.shaders.program(pyramid ? std::span(kPyramid) : std::span(kGather), {});
    if (!program) return std::unexpected(program.error());
    if (!empty_.name()) empty_ = gl::VertexArray::createEmpty();
    const int height = frame.ctx.targets.height;
    const CircleOfConfusion coc = CircleOfConfusion::of(frame.world.camera, height);
    const float maxRadius = std::max(1.0f, frame.settings.dofMaxRadius * float(height));
    gl::applyState({});
    (*program)->use();
    (*program)->set(0, vec4(coc.scale, coc.inverseFocus, frame.world.camera.nearPlane, maxRadius));
    if (!pyramid) (*program)->set(1, std::clamp(frame.settings.dofSamples, 1, 1024));
    gl::bindTexture(unit::DofColor, source);
    gl::bindTexture(unit::SceneDepth, depth);
    empty_.bind();
    gl::drawFullscreenTriangle();
    return {};
}

}  // namespace facet::render
