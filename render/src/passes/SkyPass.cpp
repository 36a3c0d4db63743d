#include "SkyPass.hpp"

namespace facet::render {

void SkyPass::declare(graph::FrameGraph& graph, Frame& frame) {
    graph.addPass("sky",
                  [&](graph::PassBuilder& b) {
                      auto t = graph.blackboard().get<SceneTargets>();
                      t.hdr = b.writeColor(b.read(t.hdr));
                      t.depth = b.writeDepth(b.read(t.depth));
                      graph.blackboard().put(t);
                  },
                  [this, &frame](const graph::PassResources&) { return execute(frame.ctx); });
}

core::Expected<void> SkyPass::execute(PassContext& ctx) {
    static constexpr std::string_view kFiles[] = {"fullscreen.vert", "sky.frag"};
    auto program = ctx.shaders.program(kFiles);
    if (!program) return std::unexpected(program.error());
    if (!empty_.name()) empty_ = gl::VertexArray::createEmpty();
    // The triangle sits at depth 0, the cleared (infinitely far) value: EQUAL keeps it behind everything drawn.
    gl::applyState({gl::DepthTest::Equal, false, gl::Cull::None, gl::Blend::Off, false});
    (*program)->use();
    empty_.bind();
    gl::drawFullscreenTriangle();
    return {};
}

}  // namespace facet::render
