#pragma once
// The frame's render targets: HDR colour (RGBA16F) + depth (32-bit float, reversed-Z; with 8 bits of stencil
// only while a scene has stencil-shadowed lights), and the display image (RGBA8, sRGB-encoded by the tonemap
// pass).
#include <facet/core/Error.hpp>
#include <facet/render/gl/Gl.hpp>

namespace facet::render {

struct RenderTargets {
    int width = 0;
    int height = 0;
    gl::Texture2D hdr;
    gl::Texture2D depth;
    gl::Texture2D display;
    gl::Framebuffer hdrFramebuffer;
    gl::Framebuffer displayFramebuffer;

    static core::Expected<RenderTargets> create(int width, int height, bool stencil = false);
    bool hasStencil() const { return depth.format() == gl::Format::Depth32FStencil8; }
    // Depth32FStencil8 is stored in 8 bytes per pixel (GL exposes no packed 5-byte form).
    std::size_t bytes() const { return std::size_t(width) * std::size_t(height) * (8 + (hasStencil() ? 8 : 4) + 4); }
};

}  // namespace facet::render
