// Mesh and texture upload. Vertex data is interleaved for the forward pass's single vertex binding.
#include <algorithm>
#include <bit>
#include <cmath>
#include <vector>

#include <facet/core/Log.hpp>
#include <facet/render/internal/GpuAssets.hpp>

namespace facet::render {

void GpuAssets::follow(const content::AssetCache& assets) {
    if (assets.id() == cacheId_) return;
    meshes_.clear();
    textures_.clear();
    failedMeshes_.clear();
    failedTextures_.clear();
    bytes_ = 0;
    cacheId_ = assets.id();
}

const GpuMesh* GpuAssets::mesh(MeshHandle handle, const content::AssetCache& assets) {
    follow(assets);
    if (auto it = meshes_.find(handle.key()); it != meshes_.end()) return &it->second;
    if (failedMeshes_.count(handle.key())) return nullptr;
    const content::MeshAsset* asset = assets.mesh(handle);
    auto valid = asset ? content::validateMesh(asset->data, "mesh") : core::Expected<void>{};
    if (!asset || !valid) {
        core::logWarning(asset ? "mesh not drawable: " + valid.error().toString() : "draw references a stale mesh handle");
        failedMeshes_[handle.key()] = true;
        return nullptr;
    }
    const content::MeshData& m = asset->data;
    std::vector<float> interleaved;
    interleaved.reserve(m.vertexCount() * 14);
    for (std::size_t i = 0; i < m.vertexCount(); ++i) {
        const vec3& p = m.positions[i];
        const vec3& n = m.normals[i];
        const vec4 t = m.tangents.empty() ? vec4(1.0f, 0.0f, 0.0f, 1.0f) : m.tangents[i];
        const vec2 uv = m.uvs.empty() ? vec2(0.0f) : m.uvs[i];
        const vec2 uv1 = m.uvs1.empty() ? uv : m.uvs1[i];  // a material asking for set 1 on a mesh without it gets set 0
        interleaved.insert(interleaved.end(), {p.x, p.y, p.z, n.x, n.y, n.z, t.x, t.y, t.z, t.w, uv.x, uv.y, uv1.x, uv1.y});
    }
    GpuMesh g;
    g.vertices = gl::Buffer::create(interleaved.size() * sizeof(float), interleaved.data(), false);
    g.indices = gl::Buffer::create(m.indices.size() * sizeof(std::uint32_t), m.indices.data(), false);
    const gl::VertexAttribute attributes[] = {{0, 3, 0}, {1, 3, 12}, {2, 4, 24}, {3, 2, 40}, {4, 2, 48}};
    g.vertexArray = gl::VertexArray::create(g.vertices, 56, attributes, &g.indices);
    g.indexCount = static_cast<std::uint32_t>(m.indices.size());
    bytes_ += g.vertices.size() + g.indices.size();
    return &meshes_.emplace(handle.key(), std::move(g)).first->second;
}

const gl::Texture2D* GpuAssets::texture(TextureHandle handle, const content::AssetCache& assets) {
    if (handle.isNull()) return nullptr;
    follow(assets);
    if (auto it = textures_.find(handle.key()); it != textures_.end()) return &it->second;
    if (failedTextures_.count(handle.key())) return nullptr;
    const content::TextureAsset* asset = assets.texture(handle);
    if (!asset || asset->image.width <= 0 || asset->image.height <= 0) {
        core::logWarning("material references a stale or empty texture");
        failedTextures_[handle.key()] = true;
        return nullptr;
    }
    const int w = asset->image.width, h = asset->image.height;
    const int levels = static_cast<int>(std::bit_width(static_cast<unsigned>(std::max(w, h))));
    const gl::SamplerDesc sampler{true, true, true, 8.0f};
    const bool srgb = asset->colorSpace == content::ColorSpace::Srgb;
    const std::size_t texels = std::size_t(w) * std::size_t(h);
    gl::Texture2D t;
    std::size_t bytesPerTexel = 4;
    if (!asset->pixelsFloat.empty()) {
        // Float sources are linear already, whatever the slot; half float keeps HDR emissive maps' range.
        t = gl::Texture2D::create(w, h, gl::Format::Rgba16F, levels, sampler);
        std::vector<float> clamped(asset->pixelsFloat);
        for (float& v : clamped) v = std::clamp(v, -65504.0f, 65504.0f);
        t.uploadRgbaF(clamped.data());
        bytesPerTexel = 8;
    } else if (!asset->pixels16.empty() && !srgb) {
        t = gl::Texture2D::create(w, h, gl::Format::Rgba16, levels, sampler);  // 16-bit data maps stay exact
        t.uploadRgba16(asset->pixels16.data());
        bytesPerTexel = 8;
    } else if (!asset->pixels16.empty()) {
        // GL has no 16-bit sRGB format: decode to linear on the CPU (IEC 61966-2-1) and keep it in half float,
        // whose 11-bit significand holds the linear values of a 16-bit sRGB ramp better than 8-bit sRGB storage.
        std::vector<float> linear(texels * 4);
        for (std::size_t i = 0; i < linear.size(); ++i) {
            const float c = float(asset->pixels16[i]) / 65535.0f;
            linear[i] = i % 4 == 3 ? c : content::srgbToLinear(c);
        }
        t = gl::Texture2D::create(w, h, gl::Format::Rgba16F, levels, sampler);
        t.uploadRgbaF(linear.data());
        bytesPerTexel = 8;
    } else {
        t = gl::Texture2D::create(w, h, srgb ? gl::Format::Srgb8Alpha8 : gl::Format::Rgba8, levels, sampler);
        t.uploadRgba8(asset->image.pixels.data());
    }
    t.generateMipmaps();
    const content::TextureSampler& s = asset->sampler;
    auto wrap = [](content::TextureSampler::Wrap mode) {
        return mode == content::TextureSampler::Wrap::Repeat        ? gl::Texture2D::Wrap::Repeat
               : mode == content::TextureSampler::Wrap::ClampToEdge ? gl::Texture2D::Wrap::ClampToEdge
                                                                    : gl::Texture2D::Wrap::MirroredRepeat;
    };
    if (!(s == content::TextureSampler{}))
        t.setSampling(wrap(s.wrapS), wrap(s.wrapT), s.magLinear, s.minLinear, s.mipmaps, s.mipLinear);
    bytes_ += texels * bytesPerTexel * 4 / 3;
    return &textures_.emplace(handle.key(), std::move(t)).first->second;
}

}  // namespace facet::render
