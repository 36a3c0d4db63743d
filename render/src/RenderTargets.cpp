#include "RenderTargets.hpp"

namespace facet::render {

core::Expected<RenderTargets> RenderTargets::create(int width, int height, bool stencil) {
    RenderTargets t;
    t.width = width;
    t.height = height;
    const gl::SamplerDesc point{false, false, false, 1.0f};
    t.hdr = gl::Texture2D::create(width, height, gl::Format::Rgba16F, 1, point);
    t.depth = gl::Texture2D::create(width, height, stencil ? gl::Format::Depth32FStencil8 : gl::Format::Depth32F, 1, point);
    t.display = gl::Texture2D::create(width, height, gl::Format::Rgba8, 1, point);
    const gl::Texture2D* hdrColor[] = {&t.hdr};
    auto hdrFb = gl::Framebuffer::create(hdrColor, &t.depth);
    if (!hdrFb) return std::unexpected(hdrFb.error());
    t.hdrFramebuffer = std::move(*hdrFb);
    const gl::Texture2D* displayColor[] = {&t.display};
    auto displayFb = gl::Framebuffer::create(displayColor, nullptr);
    if (!displayFb) return std::unexpected(displayFb.error());
    t.displayFramebuffer = std::move(*displayFb);
    return t;
}

}  // namespace facet::render
