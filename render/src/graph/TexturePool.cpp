#include <algorithm>

#include <facet/render/internal/graph/TexturePool.hpp>

namespace facet::render::graph {

std::size_t bytesOf(const TextureDesc& d) {
    std::size_t texel = 4;
    switch (d.format) {
        case gl::Format::R8: texel = 1; break;
        case gl::Format::Rgba8:
        case gl::Format::Srgb8Alpha8:
        case gl::Format::Rg16:
        case gl::Format::Depth32F:
        case gl::Format::R32F:
        case gl::Format::R32UI: texel = 4; break;
        case gl::Format::Rgba16:
        case gl::Format::Rgba16F:
        case gl::Format::Depth32FStencil8: texel = 8; break;
        case gl::Format::Rgba32F: texel = 16; break;
    }
    std::size_t texels = 0;
    for (int level = 0, w = d.width, h = d.height; level < std::max(d.levels, 1); ++level, w = std::max(w / 2, 1), h = std::max(h / 2, 1))
        texels += std::size_t(w) * std::size_t(h);
    return texels * texel;
}

namespace {
std::unique_ptr<gl::Texture2D> makeTexture(const TextureDesc& desc) {
    const bool chain = desc.levels > 1;
    return std::make_unique<gl::Texture2D>(
        gl::Texture2D::create(desc.width, desc.height, desc.format, std::max(desc.levels, 1), {chain, chain, false, 1.0f}));
}
}  // namespace

const gl::Texture2D* TexturePool::acquire(const TextureDesc& desc) {
    for (Entry& e : entries_)
        if (!e.inUse && e.desc == desc) {
            e.inUse = true;
            e.lastFrame = frame_;
            return e.texture.get();
        }
    entries_.push_back(Entry{desc, makeTexture(desc), true, frame_});
    return entries_.back().texture.get();
}

void TexturePool::release(const gl::Texture2D* texture) {
    for (Entry& e : entries_)
        if (e.texture.get() == texture) e.inUse = false;
}

PersistentTexture TexturePool::persistent(const std::string& key, const TextureDesc& desc) {
    auto it = persistent_.find(key);
    const bool remake = it == persistent_.end() || !(it->second.desc == desc);
    if (remake) {
        if (it != persistent_.end()) forgetFramebuffers(it->second.texture->name());
        it = persistent_.insert_or_assign(key, Entry{desc, makeTexture(desc), true, frame_}).first;
    }
    it->second.lastFrame = frame_;
    return {it->second.texture.get(), remake};
}

void TexturePool::releasePersistent(const std::string& key) {
    if (auto it = persistent_.find(key); it != persistent_.end()) {
        forgetFramebuffers(it->second.texture->name());
        persistent_.erase(it);
    }
}

void TexturePool::forgetFramebuffers(std::uint32_t name) {
    std::erase_if(framebuffers_, [&](const auto& f) { return std::find(f.first.begin(), f.first.end(), name) != f.first.end(); });
}

core::Expected<const gl::Framebuffer*> TexturePool::framebuffer(const std::vector<const gl::Texture2D*>& colors,
                                                                const gl::Texture2D* depth) {
    std::vector<std::uint32_t> key;
    for (const gl::Texture2D* c : colors) key.push_back(c->name());
    key.push_back(depth ? depth->name() : 0u);
    if (auto it = framebuffers_.find(key); it != framebuffers_.end()) return &it->second;
    auto fb = gl::Framebuffer::create(colors, depth);
    if (!fb) return std::unexpected(fb.error());
    return &framebuffers_.emplace(std::move(key), std::move(*fb)).first->second;
}

void TexturePool::endFrame(int keepFrames) {
    ++frame_;
    for (auto it = entries_.begin(); it != entries_.end();) {
        if (!it->inUse && frame_ - it->lastFrame > std::uint64_t(keepFrames)) {
            forgetFramebuffers(it->texture->name());
            it = entries_.erase(it);
        } else {
            ++it;
        }
    }
    for (Entry& e : entries_) e.inUse = false;
    std::erase_if(persistent_, [&](const auto& p) {
        const bool idle = frame_ - p.second.lastFrame > std::uint64_t(keepFrames);
        if (idle) forgetFramebuffers(p.second.texture->name());
        return idle;
    });
}

std::size_t TexturePool::bytes() const {
    std::size_t b = 0;
    for (const Entry& e : entries_) b += bytesOf(e.desc);
    for (const auto& [key, e] : persistent_) b += bytesOf(e.desc);
    return b;
}

}  // namespace facet::render::graph
