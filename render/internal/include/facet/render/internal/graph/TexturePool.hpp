#pragma once
// Render targets for the frame graph. Transient ones are reused across frames: a texture returned in one frame is
// handed out again for the same description in the next. Persistent ones (history that a feature reads back the
// next frame) are kept by name. Either kind is freed after a few frames nobody asked for it. Framebuffers are
// cached by their attachments.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <facet/core/Error.hpp>
#include <facet/render/gl/Gl.hpp>

namespace facet::render::graph {

struct TextureDesc {
    int width = 0;
    int height = 0;
    gl::Format format = gl::Format::Rgba16F;
    // More than one: a mip chain, sampled trilinearly (the SSR colour pyramid); one level is point sampled.
    int levels = 1;
    auto operator<=>(const TextureDesc&) const = default;
};

std::size_t bytesOf(const TextureDesc& desc);

struct PersistentTexture {
    const gl::Texture2D* texture = nullptr;
    bool isNew = false;  // made by this call: its contents are undefined
};

class TexturePool {
public:
    const gl::Texture2D* acquire(const TextureDesc& desc);
    void release(const gl::Texture2D* texture);
    // The texture kept under `key`, made (or remade, when `desc` differs from what it was made with) on demand.
    PersistentTexture persistent(const std::string& key, const TextureDesc& desc);
    // Frees it now (a feature that knows its history is no longer wanted, e.g. the effect was switched off).
    void releasePersistent(const std::string& key);
    // A framebuffer over these attachments (made once, kept while the textures live).
    core::Expected<const gl::Framebuffer*> framebuffer(const std::vector<const gl::Texture2D*>& colors,
                                                       const gl::Texture2D* depth);
    // Drops every cached framebuffer (after imported textures were recreated, whose GL names may be reused).
    void invalidateFramebuffers() { framebuffers_.clear(); }
    // Frees textures, transient or persistent, not asked for during the last `keepFrames` frames. Call once per
    // frame.
    void endFrame(int keepFrames = 3);
    std::size_t bytes() const;
    std::size_t textureCount() const { return entries_.size() + persistent_.size(); }
    std::size_t persistentCount() const { return persistent_.size(); }

private:
    struct Entry {
        TextureDesc desc;
        std::unique_ptr<gl::Texture2D> texture;
        bool inUse = false;
        std::uint64_t lastFrame = 0;
    };
    void forgetFramebuffers(std::uint32_t textureName);
    std::vector<Entry> entries_;
    std::map<std::string, Entry> persistent_;
    std::map<std::vector<std::uint32_t>, gl::Framebuffer> framebuffers_;
    std::uint64_t frame_ = 0;
};

}  // namespace facet::render::graph
