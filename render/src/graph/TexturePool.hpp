#pragma once
// Transient render targets for the frame graph, reused across frames: a texture returned in one frame is handed
// out again for the same description in the next, and textures unused for a few frames are freed. Framebuffers
// are cached by their attachments.
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include <facet/core/Error.hpp>
#include <facet/render/gl/Gl.hpp>

namespace facet::render::graph {

struct TextureDesc {
    int width = 0;
    int height = 0;
    gl::Format format = gl::Format::Rgba16F;
    auto operator<=>(const TextureDesc&) const = default;
};

std::size_t bytesOf(const TextureDesc& desc);

class TexturePool {
public:
    const gl::Texture2D* acquire(const TextureDesc& desc);
    void release(const gl::Texture2D* texture);
    // A framebuffer over these attachments (made once, kept while the textures live).
    core::Expected<const gl::Framebuffer*> framebuffer(const std::vector<const gl::Texture2D*>& colors,
                                                       const gl::Texture2D* depth);
    // Drops every cached framebuffer (after imported textures were recreated, whose GL names may be reused).
    void invalidateFramebuffers() { framebuffers_.clear(); }
    // Frees textures not acquired during the last `keepFrames` frames. Call once per frame.
    void endFrame(int keepFrames = 3);
    std::size_t bytes() const;
    std::size_t textureCount() const { return entries_.size(); }

private:
    struct Entry {
        TextureDesc desc;
        std::unique_ptr<gl::Texture2D> texture;
        bool inUse = false;
        std::uint64_t lastFrame = 0;
    };
    std::vector<Entry> entries_;
    std::map<std::vector<std::uint32_t>, gl::Framebuffer> framebuffers_;
    std::uint64_t frame_ = 0;
};

}  // namespace facet::render::graph
