#include "TonemapPass.hpp"

namespace facet::render {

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
    gl::bindTexture(0, t.hdr);
    empty_.bind();
    gl::drawFullscreenTriangle();
    return {};
}

}  // namespace facet::render
