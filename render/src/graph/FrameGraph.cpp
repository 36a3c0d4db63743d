#include <algorithm>
#include <chrono>
#include <set>

#include <facet/render/internal/graph/FrameGraph.hpp>

namespace facet::render::graph {

namespace {
const char* kindName(bool texture) { return texture ? "texture" : "buffer"; }
}  // namespace

TextureId PassBuilder::createTexture(const std::string& name, const TextureDesc& desc) {
    FrameGraph::Resource r;
    r.name = name;
    r.desc = desc;
    return {graph_.addResource(std::move(r)), 0};
}
TextureId PassBuilder::read(TextureId t) { return {graph_.readAccess(pass_, t.index, t.version, FrameGraph::Kind::Texture), t.version}; }
BufferId PassBuilder::read(BufferId b) { return {graph_.readAccess(pass_, b.index, b.version, FrameGraph::Kind::Buffer), b.version}; }
TextureId PassBuilder::writeColor(TextureId t) {
    const std::uint32_t version = graph_.writeAccess(pass_, t.index, t.version, FrameGraph::Kind::Texture);
    graph_.passes_[pass_].colorTargets.push_back(t.index);
    return {t.index, version};
}
TextureId PassBuilder::writeDepth(TextureId t) {
    const std::uint32_t version = graph_.writeAccess(pass_, t.index, t.version, FrameGraph::Kind::Texture);
    graph_.passes_[pass_].depthTarget = t.index;
    return {t.index, version};
}
TextureId PassBuilder::write(TextureId t) { return {t.index, graph_.writeAccess(pass_, t.index, t.version, FrameGraph::Kind::Texture)}; }
BufferId PassBuilder::write(BufferId b) { return {b.index, graph_.writeAccess(pass_, b.index, b.version, FrameGraph::Kind::Buffer)}; }
void PassBuilder::sideEffect() { graph_.passes_[pass_].sideEffect = true; }

const gl::Texture2D& PassResources::texture(TextureId t) const {
    FACET_ASSERT(t.index < graph_->resources_.size() && graph_->resources_[t.index].texture);
    return *graph_->resources_[t.index].texture;
}
const gl::Buffer& PassResources::buffer(BufferId b) const {
    FACET_ASSERT(b.index < graph_->resources_.size() && graph_->resources_[b.index].buffer);
    return *graph_->resources_[b.index].buffer;
}
bool PassResources::isNew(TextureId t) const {
    FACET_ASSERT(t.index < graph_->resources_.size());
    return graph_->resources_[t.index].isNew;
}

std::uint32_t FrameGraph::addResource(Resource resource) {
    resources_.push_back(std::move(resource));
    return std::uint32_t(resources_.size() - 1);
}

TextureId FrameGraph::importTexture(const std::string& name, const gl::Texture2D& texture) {
    Resource r;
    r.name = name;
    r.desc = {texture.width(), texture.height(), texture.format()};
    r.texture = &texture;
    r.imported = true;
    return {addResource(std::move(r)), 0};
}

BufferId FrameGraph::importBuffer(const std::string& name, const gl::Buffer& buffer) {
    Resource r;
    r.name = name;
    r.kind = Kind::Buffer;
    r.buffer = &buffer;
    r.imported = true;
    return {addResource(std::move(r)), 0};
}

TextureId FrameGraph::persistentTexture(const std::string& key, const TextureDesc& desc) {
    const PersistentTexture p = pool_.persistent(key, desc);
    Resource r;
    r.name = key;
    r.desc = desc;
    r.texture = p.texture;
    r.imported = true;
    r.isNew = p.isNew;
    return {addResource(std::move(r)), 0};
}

void FrameGraph::addPass(const std::string& name, const Setup& setup, Execute execute) {
    Pass p;
    p.name = name;
    p.execute = std::move(execute);
    passes_.push_back(std::move(p));
    PassBuilder builder(*this, passes_.size() - 1);
    setup(builder);
}

void FrameGraph::markOutput(TextureId t) {
    if (check(SIZE_MAX, t.index, t.version, Kind::Texture)) resources_[t.index].outputVersions.push_back(t.version);
}

bool FrameGraph::check(std::size_t pass, std::uint32_t index, std::uint32_t version, Kind kind) {
    const std::string who = pass == SIZE_MAX ? std::string("the frame's outputs") : "pass '" + passes_[pass].name + "'";
    auto fail = [&](const std::string& message) {
        if (!declarationError_) declarationError_ = core::Error{"", "frame graph", who + " " + message};
        return false;
    };
    if (index >= resources_.size()) return fail("names a " + std::string(kindName(kind == Kind::Texture)) + " the graph does not have");
    const Resource& r = resources_[index];
    if (r.kind != kind) return fail("uses " + std::string(kindName(r.kind == Kind::Texture)) + " '" + r.name + "' as a " + kindName(kind == Kind::Texture));
    if (version != r.version)
        return fail("uses version " + std::to_string(version) + " of '" + r.name + "', which version " + std::to_string(r.version) +
                    " has replaced (use the handle the last write returned)");
    return true;
}

std::uint32_t FrameGraph::readAccess(std::size_t pass, std::uint32_t index, std::uint32_t version, Kind kind) {
    if (!check(pass, index, version, kind)) return index;
    const Resource& r = resources_[index];
    if (!r.imported && version == 0) {
        // A created texture before any pass wrote it has no contents to read.
        if (!declarationError_)
            declarationError_ = core::Error{"", "frame graph", "pass '" + passes_[pass].name + "' reads '" + r.name + "' before any pass wrote it"};
        return index;
    }
    passes_[pass].reads.push_back({index, version});
    return index;
}

std::uint32_t FrameGraph::writeAccess(std::size_t pass, std::uint32_t index, std::uint32_t version, Kind kind) {
    if (!check(pass, index, version, kind)) return version;
    const std::uint32_t next = ++resources_[index].version;
    passes_[pass].writes.push_back({index, next});
    return next;
}

void FrameGraph::cull() {
    // Back to front: a pass lives if it has a side effect or writes a version still needed; the versions a live
    // pass reads are then needed from the passes before it.
    std::set<std::pair<std::uint32_t, std::uint32_t>> needed;
    for (std::uint32_t r = 0; r < resources_.size(); ++r)
        for (std::uint32_t v : resources_[r].outputVersions) needed.insert({r, v});
    for (std::size_t i = passes_.size(); i-- > 0;) {
        Pass& p = passes_[i];
        p.live = p.sideEffect || std::any_of(p.writes.begin(), p.writes.end(),
                                             [&](const Access& w) { return needed.count({w.resource, w.version}) > 0; });
        if (p.live)
            for (const Access& a : p.reads) needed.insert({a.resource, a.version});
    }
}

core::Expected<void> FrameGraph::allocate() {
    // Lifetimes of transient textures over the live passes, then allocation in pass order so that a texture
    // whose last use has passed returns to the pool for later passes.
    for (std::size_t i = 0; i < passes_.size(); ++i) {
        if (!passes_[i].live) continue;
        auto touch = [&](const Access& a) {
            Resource& res = resources_[a.resource];
            if (res.firstUse < 0) res.firstUse = int(i);
            res.lastUse = int(i);
        };
        std::for_each(passes_[i].reads.begin(), passes_[i].reads.end(), touch);
        std::for_each(passes_[i].writes.begin(), passes_[i].writes.end(), touch);
    }
    for (std::size_t i = 0; i < passes_.size(); ++i) {
        Pass& p = passes_[i];
        if (!p.live) continue;
        for (Resource& res : resources_)
            if (!res.imported && res.kind == Kind::Texture && res.firstUse == int(i) && !res.texture) res.texture = pool_.acquire(res.desc);
        std::vector<const gl::Texture2D*> colors;
        for (std::uint32_t c : p.colorTargets) colors.push_back(resources_[c].texture);
        const gl::Texture2D* depth = p.depthTarget != UINT32_MAX ? resources_[p.depthTarget].texture : nullptr;
        if (!colors.empty() || depth) {
            auto fb = pool_.framebuffer(colors, depth);
            if (!fb) return core::fail("", "pass " + p.name, fb.error().message);
            p.framebuffer = *fb;
        }
        for (Resource& res : resources_)
            if (!res.imported && res.lastUse == int(i) && res.outputVersions.empty() && res.texture) pool_.release(res.texture);
    }
    return {};
}

core::Expected<void> FrameGraph::compile() {
    if (declarationError_) return std::unexpected(*declarationError_);
    cull();
    return allocate();
}

core::Expected<std::vector<PassRecord>> FrameGraph::execute() {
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
                const Resource& first = resources_[p.colorTargets.empty() ? p.depthTarget : p.colorTargets[0]];
                gl::setViewport(0, 0, first.desc.width, first.desc.height);
            }
            timers_.begin(p.name);
            core::Expected<void> ran = p.execute(resources);
            timers_.end();
            if (!ran) {
                core::Error e = ran.error();
                if (e.field.empty()) e.field = "pass " + p.name;
                return std::unexpected(std::move(e));
            }
            record.cpuMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        }
        records.push_back(std::move(record));
    }
    return records;
}

}  // namespace facet::render::graph
