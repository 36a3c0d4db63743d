#pragma once
// GPU copies of content assets, made on first use and kept while the renderer draws from the same AssetCache:
// keyed by the handle (index and generation); a frame from another cache (a new scene, whose handles start at
// 0 again) releases every copy first, so one scene's mesh is never drawn for another's (the editor, which keeps
// its renderer across loads, drew the old meshes before; found by the soak test). A mesh or texture that cannot
// be uploaded is remembered as failed so it is reported once.
#include <cstdint>
#include <unordered_map>

#include <facet/content/AssetCache.hpp>
#include <facet/content/Image.hpp>
#include <facet/render/gl/Gl.hpp>

namespace facet::render {

struct GpuMesh {
    gl::Buffer vertices;  // interleaved: position (3f), normal (3f), tangent (4f), uv0 (2f), uv1 (2f) = 56 bytes
    gl::Buffer indices;   // uint32
    gl::VertexArray vertexArray;
    std::uint32_t indexCount = 0;
};

class GpuAssets {
public:
    // nullptr when the handle is stale or the mesh invalid.
    const GpuMesh* mesh(MeshHandle handle, const content::AssetCache& assets);
    const gl::Texture2D* texture(TextureHandle handle, const content::AssetCache& assets);
    std::size_t bytesAllocated() const { return bytes_; }

private:
    // Releases everything when `assets` is not the cache the copies came from.
    void follow(const content::AssetCache& assets);

    std::uint64_t cacheId_ = 0;
    std::unordered_map<std::uint64_t, GpuMesh> meshes_;
    std::unordered_map<std::uint64_t, gl::Texture2D> textures_;
    std::unordered_map<std::uint64_t, bool> failedMeshes_, failedTextures_;
    std::size_t bytes_ = 0;
};

}  // namespace facet::render
