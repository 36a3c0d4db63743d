#include <chrono>
#include <set>

#include <facet/core/Assert.hpp>

#include "FrameGraph.hpp"

namespace facet::render::graph {

ResourceId PassBuilder::createTexture(const std::string& name, const TextureDesc& desc) {
    graph_.resources_.push_back({name, desc, nullptr, false, false, -1, -1});
    const auto id = ResourceId(graph_.resources_.size() - 1);
    graph_.passes_[pass_].creates.push_back(id);
    return id;
}
void PassBuilder::read(ResourceId r) { graph_.passes_[pass_].reads.push_back(r); }
void PassBuilder::writeColor(ResourceId r) { graph_.passes_[pass_].colorWrites.push_back(r); }
void PassBuilder::writeDepth(ResourceId r) { graph_.passes_[pass_].depthWrite = r; }
void PassBuilder::write(ResourceId r) { graph_.passes_[pass_].otherWrites.push_back(r); }
void PassBuilder::sideEffect() { graph_.passes_[pass_].sideEffect = true; }

const gl::Texture2D& PassResources::texture(ResourceId r) const {
    FACET_ASSERT(r < graph_->resources_.size() && graph_->resources_[r].texture);
    return *graph_->resources_[r].texture;
}

ResourceId FrameGraph::importTexture(const std::string& name, const gl::Texture2D& texture) {
    resources_.push_back({name, {texture.width(), texture.height(), texture.format()}, &texture, true, false, -1, -1});
    return ResourceId(resources_.size() - 1);
}

void FrameGraph::addPass(const std::string& name, const std::function<void(PassBuilder&)>& setup,
                         std::function<void(const PassResources&)> execute) {
    passes_.push_back({name, std::move(execute), {}, {}, {}, {}, UINT32_MAX, false, false, nullptr});
    PassBuilder builder(*this, passes_.size() - 1);
    setup(builder);
}

void FrameGraph::markOutput(ResourceId r) { resources_[r].output = true; }

core::Expected<void> FrameGraph::compile() {
    // Liveness, back to front: a pass lives if it has a side effect or writes something still needed; what a
    // live pass reads (or draws over) is then needed from the passes before it.
    std::set<ResourceId> needed;
    for (ResourceId r = 0; r < resources_.size(); ++r)
        if (resources_[r].output) needed.insert(r);
    for (std::size_t i = passes_.size(); i-- > 0;) {
        Pass& p = passes_[i];
        bool live = p.sideEffect;
        for (ResourceId w : p.colorWrites) live |= needed.count(w) > 0;
        for (ResourceId w : p.otherWrites) live |= needed.count(w) > 0;
        if (p.depthWrite != UINT32_MAX) live |= needed.count(p.depthWrite) > 0;
        p.live = live;
        if (live) needed.insert(p.reads.begin(), p.reads.end());
    }
    // Lifetimes of transient textures over the live passes, then allocation in pass order so that a texture
    // whose last use has passed returns to the pool for later passes.
    for (std::size_t i = 0; i < passes_.size(); ++i) {
        if (!passes_[i].live) continue;
        auto touch = [&](ResourceId r) {
            Resource& res = resources_[r];
            if (res.firstUse < 0) res.firstUse = int(i);
            res.lastUse = int(i);
        };
        for (ResourceId r : passes_[i].reads) touch(r);
        for (ResourceId r : passes_[i].colorWrites) touch(r);
        for (ResourceId r : passes_[i].otherWrites) touch(r);
        if (passes_[i].depthWrite != UINT32_MAX) touch(passes_[i].depthWrite);
    }
    for (std::size_t i = 0; i < passes_.size(); ++i) {
        Pass& p = passes_[i];
        if (!p.live) continue;
        for (Resource& res : resources_)
            if (!res.imported && res.firstUse == int(i) && !res.texture) res.texture = pool_.acquire(res.desc);
        std::vector<const gl::Texture2D*> colors;
        for (ResourceId w : p.colorWrites) colors.push_back(resources_[w].texture);
        const gl::Texture2D* depth = p.depthWrite != UINT32_MAX ? resources_[p.depthWrite].texture : nullptr;
        if (!colors.empty() || depth) {
            auto fb = pool_.framebuffer(colors, depth);
            if (!fb) return core::fail("", "pass " + p.name, fb.error().message);
            p.framebuffer = *fb;
        }
        for (Resource& res : resources_)
            if (!res.imported && res.lastUse == int(i) && !res.output && res.texture) pool_.release(res.texture);
    }
    return {};
}

std::vector<PassRecord> FrameGraph::execute() {
    std::vector<PassRecord> records;
    for (const Pass& p : passes_) {
        PassRecord record{p.name, !p.live, 0.0};
        if (p.live) {
            const auto start = std::chrono::steady_clock::now();
            PassResources resources;
            resources.graph_ = this;
            resources.framebuffer_ = p.framebuffer;
            if (p.framebuffer) {
                p.framebuffer->bind();
                const Resource& first = resources_[p.colorWrites.empty() ? p.depthWrite : p.colorWrites[0]];
                gl::setViewport(0, 0, first.desc.width, first.desc.height);
            }
            timers_.begin(p.name);
            p.execute(resources);
            timers_.end();
            record.cpuMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        }
        records.push_back(std::move(record));
    }
    return records;
}

}  // namespace facet::render::graph
