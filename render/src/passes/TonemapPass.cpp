#include <facet/render/GpuLayouts.hpp>
#include "TonemapPass.hpp"

namespace facet::render {

void TonemapPass::declare(graph::FrameGraph& graph, Frame& frame) {
    graph.addPass("tonemap",
                  [&](graph::PassBuilder& b) {
                      auto t = graph.blackboard().get<SceneTargets>();
                      b.read(t.hdr);
                      if (frame.setup.fxaa)
                          tonemapped_ = b.writeColor(b.createTexture("tonemapped", {frame.ctx.targets.width, frame.ctx.targets.height, gl::Format::Rgba8}));
                      else
                          t.display = b.writeColor(t.display);
                      graph.blackboard().put(t);
                  },
                  [this, &frame](const graph::PassResources&) -> core::Expected<void> {
                      if (!frame.setup.fxaa) {  // with FXAA: into the transient target the graph has bound
                          frame.ctx.targets.displayFramebuffer.bind();
                          gl::setViewport(0, 0, frame.ctx.targets.width, frame.ctx.targets.height);
                      }
                      return execute(frame.ctx);
                  });
}

void TonemapPass::declareFxaa(graph::FrameGraph& graph, Frame& frame) {
    graph.addPass("fxaa",
                  [&](graph::PassBuilder& b) {
                      auto t = graph.blackboard().get<SceneTargets>();
                      b.read(tonemapped_);
                      t.display = b.writeColor(t.display);
                      graph.blackboard().put(t);
                  },
                  [this, &frame](const graph::PassResources& r) -> core::Expected<void> {
                      static constexpr std::string_view kFiles[] = {"fullscreen.vert", "fxaa.frag"};
                      auto program = frame.ctx.shaders.program(kFiles, {});
                      if (!program) return std::unexpected(program.error());
                      if (!empty_.name()) empty_ = gl::VertexArray::createEmpty();
                      gl::applyState({});
                      (*program)->use();
                      gl::bindTexture(unit::TonemapInput, r.texture(tonemapped_));
                      empty_.bind();
                      gl::drawFullscreenTriangle();
                      return {};
                  });
}

core::Expected<void> TonemapPass::execute(PassContext& ctx) {
    static constexpr std::string_view kFiles[] = {"fullscreen.vert", "tonemap.frag"};
    static const std::vector<std::string> kAces, kNeutral{"TONEMAP_NEUTRAL"}, kAgx{"TONEMAP_AGX"};
    const std::vector<std::string>& defines = ctx.tonemapper == Tonemapper::PbrNeutral ? kNeutral
                                              : ctx.tonemapper == Tonemapper::AgX      ? kAgx
                                                                                       : kAces;
    auto program = ctx.shaders.program(kFiles, defines);
    if (!program) return std::unexpected(program.error());
    if (!empty_.name()) empty_ = gl::VertexArray::createEmpty();
    gl::applyState({});
    (*program)->use();
    gl::bindTexture(unit::TonemapInput, ctx.targets.hdr);
    empty_.bind();
    gl::drawFullscreenTriangle();
    return {};
}

}  // namespace facet::render
