#include <algorithm>
#include <functional>

#include "DrawBatches.hpp"

namespace facet::render {
namespace {

// A buffer of at least `bytes`, grown to twice the need when too small and given back when more than four times
// too large (a scene that shrinks keeps no memory it no longer uses).
void fit(gl::Buffer& buffer, std::size_t bytes) {
    if (bytes == 0) {
        buffer = {};
        return;
    }
    if (buffer.size() >= bytes && buffer.size() <= 4 * bytes) return;
    buffer = gl::Buffer::create(2 * bytes, nullptr, true);
}

}  // namespace

std::size_t BatchKeyHash::operator()(const BatchKey& k) const {
    std::size_t h = std::hash<std::uint64_t>{}(std::uint64_t(k.variant) << 2 | std::uint64_t(k.doubleSided) << 1 | k.mirrored);
    auto mix = [&h](std::size_t v) { h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2); };
    mix(std::hash<const void*>{}(k.mesh));
    for (const void* t : {static_cast<const void*>(k.textures.baseColor), static_cast<const void*>(k.textures.metallicRoughness),
                          static_cast<const void*>(k.textures.normal), static_cast<const void*>(k.textures.occlusion),
                          static_cast<const void*>(k.textures.emissive)})
        mix(std::hash<const void*>{}(t));
    if (k.uvTransforms)
        for (const vec4& row : *k.uvTransforms) mix(std::hash<float>{}(row.x + 3.0f * row.y + 7.0f * row.z + 11.0f * row.w));
    return h;
}

void DrawBatches::upload(const RenderWorld& world) {
    const DrawList& d = world.draws;
    drawRecords_.resize(d.size());
    for (std::size_t i = 0; i < d.size(); ++i) {
        GpuDraw& r = drawRecords_[i];
        r.model = d.model[i];
        const mat3& n = d.normalMatrix[i];
        r.normal0 = vec4(n[0], d.mirrored[i] ? -1.0f : 1.0f);
        r.normal1 = vec4(n[1], 0.0f);
        r.normal2 = vec4(n[2], 0.0f);
        r.info = glm::uvec4(d.material[i], 0u, 0u, 0u);
    }
    materialRecords_.resize(world.materials.size());
    for (std::size_t i = 0; i < world.materials.size(); ++i) {
        const RenderMaterial& m = world.materials[i];
        materialRecords_[i] = {m.baseColor, vec4(m.emissive, m.alphaCutoff),
                               vec4(m.metallic, m.roughness, m.normalScale, m.occlusionStrength)};
    }
    fit(draws_, drawRecords_.size() * sizeof(GpuDraw));
    fit(materials_, materialRecords_.size() * sizeof(GpuMaterial));
    // Instance order: the prepass and the opaque (or G-buffer) pass list every opaque draw, the blended pass the
    // rest, so two entries per draw hold a frame; build() grows it when a frame asks for more.
    fit(order_, 2 * d.size() * sizeof(std::uint32_t));
    orderUsed_ = 0;
    if (!drawRecords_.empty()) draws_.update(0, drawRecords_.size() * sizeof(GpuDraw), drawRecords_.data());
    if (!materialRecords_.empty()) materials_.update(0, materialRecords_.size() * sizeof(GpuMaterial), materialRecords_.data());
}

void DrawBatches::bind() const {
    if (draws_.size()) gl::bindStorageBuffer(ssbo::Draws, draws_);
    if (order_.size()) gl::bindStorageBuffer(ssbo::DrawOrder, order_);
    if (materials_.size()) gl::bindStorageBuffer(ssbo::Materials, materials_);
}

std::span<const DrawBatch> DrawBatches::build(std::span<const std::size_t> draws, std::span<const BatchKey> keys, Merge merge) {
    batches_.clear();
    batchOf_.assign(draws.size(), ~0u);
    byKey_.clear();  // keeps its buckets: steady frames allocate nothing here
    for (std::size_t k = 0; k < draws.size(); ++k) {
        const BatchKey& key = keys[k];
        if (!key.mesh) continue;
        std::uint32_t b;
        if (!batches_.empty() && batches_.back().key == key) {
            b = std::uint32_t(batches_.size() - 1);  // the common case: a run of one key
        } else if (merge == Merge::AllOfKey) {
            auto [it, added] = byKey_.try_emplace(key, std::uint32_t(batches_.size()));
            if (added) batches_.push_back({key, 0, 0});
            b = it->second;
        } else {
            b = std::uint32_t(batches_.size());
            batches_.push_back({key, 0, 0});
        }
        batchOf_[k] = b;
        ++batches_[b].count;
    }
    // Counting sort of the draws into their batches' ranges, after what earlier passes of the frame wrote.
    std::uint32_t next = std::uint32_t(orderUsed_);
    for (DrawBatch& b : batches_) {
        b.first = next;
        next += b.count;
    }
    const std::size_t total = next - orderUsed_;
    orderScratch_.resize(total);
    cursor_.resize(batches_.size());
    for (std::size_t b = 0; b < batches_.size(); ++b) cursor_[b] = batches_[b].first - std::uint32_t(orderUsed_);
    for (std::size_t k = 0; k < draws.size(); ++k)
        if (batchOf_[k] != ~0u) orderScratch_[cursor_[batchOf_[k]]++] = std::uint32_t(draws[k]);
    if (total == 0) return batches_;
    const std::size_t needed = (orderUsed_ + total) * sizeof(std::uint32_t);
    if (order_.size() < needed) {
        // A frame asked for more than upload() planned (diagnostics drawing again): start a larger buffer. Draws
        // already recorded keep reading the old one, which GL keeps alive until they are done.
        order_ = gl::Buffer::create(2 * needed, nullptr, true);
        for (DrawBatch& b : batches_) b.first -= std::uint32_t(orderUsed_);
        orderUsed_ = 0;
        gl::bindStorageBuffer(ssbo::DrawOrder, order_);
    }
    order_.update(orderUsed_ * sizeof(std::uint32_t), total * sizeof(std::uint32_t), orderScratch_.data());
    orderUsed_ += total;
    return batches_;
}

}  // namespace facet::render
