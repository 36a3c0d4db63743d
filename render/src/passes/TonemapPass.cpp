#include <facet/render/GpuLayouts.hpp>
#include "TonemapPass.hpp"

namespace facet::render {

void TonemapPass::declare(graph::FrameGraph& graph, Frame& frame) {
    graph.addPass("tonemap",
                  [&](graph::PassBuilder& b) {
                      auto t = graph.blackboard().get<SceneTargets>();
                      b.read(t.hdr);
                      t.display = b.writeColor(t.display);
                      graph.blackboard().put(t);
                  },
                  [this, &frame](const graph::PassResources&) { return execute(frame.ctx); });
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
    RenderTargets& t = ctx.targets;
    t.displayFramebuffer.bind();
    gl::setViewport(0, 0, t.width, t.height);
    gl::applyState({});
    (*program)->use();
    gl::bindTexture(unit::TonemapInput, t.hdr);
    empty_.bind();
    gl::drawFullscreenTriangle();
    return {};
}

}  // namespace facet::render
