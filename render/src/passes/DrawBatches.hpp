#pragma once
// Mesh draw submission that grows with the number of batches, not of entities. Once per frame every draw's
// transform and material go to storage buffers (GpuDraw, GpuMaterial: facet/render/GpuLayouts.hpp). A pass
// then groups its draws by everything that must stay constant across one GL draw call (shader variant, pipeline
// state, mesh, bound textures and their UV transforms) and submits each group as one instanced draw; the vertex
// shader finds its draw through the instance order buffer (forward.vert). The depth prepass, the opaque and
// G-buffer passes and the blended pass share the records and differ only in their keys.
#include <array>
#include <cstdint>
#include <functional>
#include <span>
#include <unordered_map>
#include <vector>

#include <facet/render/GpuLayouts.hpp>
#include <facet/render/RenderWorld.hpp>
#include <facet/render/gl/Gl.hpp>
#include <facet/render/internal/GpuAssets.hpp>

namespace facet::render {

// The textures a draw's material samples (null: the map is absent, or not sampled by this pass's variant).
struct MaterialTextures {
    const gl::Texture2D* baseColor = nullptr;
    const gl::Texture2D* metallicRoughness = nullptr;
    const gl::Texture2D* normal = nullptr;
    const gl::Texture2D* occlusion = nullptr;
    const gl::Texture2D* emissive = nullptr;
    bool any() const { return baseColor || metallicRoughness || normal || occlusion || emissive; }
    bool operator==(const MaterialTextures&) const = default;
};

// Everything one GL draw call holds constant.
struct BatchKey {
    std::uint32_t variant = 0;  // the pass's shader variant bits
    const GpuMesh* mesh = nullptr;
    MaterialTextures textures;
    const std::array<vec4, 10>* uvTransforms = nullptr;  // the material's, when it samples a map (compared by value)
    bool doubleSided = false;
    bool mirrored = false;
    bool operator==(const BatchKey& o) const {
        return variant == o.variant && mesh == o.mesh && textures == o.textures && doubleSided == o.doubleSided &&
               mirrored == o.mirrored &&
               (uvTransforms == o.uvTransforms || (uvTransforms && o.uvTransforms && *uvTransforms == *o.uvTransforms));
    }
};

struct BatchKeyHash {
    std::size_t operator()(const BatchKey& k) const;
};

struct DrawBatch {
    BatchKey key;
    std::uint32_t first = 0;  // into the instance order buffer (uDrawBase)
    std::uint32_t count = 0;  // instances
};

class DrawBatches {
public:
    // Packs every draw's GpuDraw and GpuMaterial record and uploads them; starts the frame's instance order.
    void upload(const RenderWorld& world);
    // Binds the draw, order and material buffers for the mesh passes.
    void bind() const;
    // How a pass merges: every draw of a key into one batch (opaque and masked: the depth test makes order
    // irrelevant, and batches keep the order of their nearest draw), or only consecutive draws of a key
    // (blended: back-to-front order is the result).
    enum class Merge { AllOfKey, Consecutive };
    // Groups `draws` (indices into the world's draws, in submission order) by `keys` (one per draw; a null mesh
    // drops the draw) and uploads their instance order. The batches keep the order of each key's first draw,
    // and within a batch the draws keep theirs. The span lives until the next build().
    std::span<const DrawBatch> build(std::span<const std::size_t> draws, std::span<const BatchKey> keys, Merge merge);
    std::size_t gpuBytes() const { return draws_.size() + materials_.size() + order_.size(); }

private:
    gl::Buffer draws_, materials_, order_;
    std::vector<GpuDraw> drawRecords_;
    std::vector<GpuMaterial> materialRecords_;
    std::vector<std::uint32_t> orderScratch_;  // scratch: one pass's instance order
    std::size_t orderUsed_ = 0;                 // entries of order_ written this frame
    std::vector<DrawBatch> batches_;
    std::vector<std::uint32_t> batchOf_;  // per input draw, its batch (scratch)
    std::vector<std::uint32_t> cursor_;   // per batch, the next free slot of its range (scratch)
    std::unordered_map<BatchKey, std::uint32_t, BatchKeyHash> byKey_;  // scratch
};

}  // namespace facet::render
