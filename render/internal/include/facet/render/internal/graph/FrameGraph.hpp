#pragma once
// Frame graph: each frame the renderer's features declare their passes with the textures and buffers they read
// and write; compile() culls every pass whose results nobody needs (walking back from the outputs and from
// passes with side effects), allocates transient textures from a pool (reused across frames and between passes
// whose lifetimes do not overlap), and execute() runs the live passes in declaration order, timing each on the
// CPU and the GPU, and stops at the first pass that fails.
//
// Resources are referred to by typed, versioned handles (TextureId, BufferId): a write returns the next version
// of the resource, and a pass that names an older version than the current one (it would see what a later
// write replaced) is an error when the graph is built, reported by compile(). Liveness follows versions: a pass
// lives when a version it writes is read by a live pass or is an output.
//
// Passes that a scene does not need are not declared at all (no transparent draws: no transparent pass), so
// culling is for outputs that are declared but unread (debug and optional targets). Design after Filament's
// FrameGraph (typed handles, per-pass setup and execute, a blackboard of the handles passes share); our own code.
#include <any>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <typeindex>
#include <unordered_map>
#include <vector>

#include <facet/core/Assert.hpp>
#include <facet/core/Error.hpp>
#include <facet/render/gl/Gl.hpp>
#include <facet/render/internal/graph/PassTimers.hpp>
#include <facet/render/internal/graph/TexturePool.hpp>

namespace facet::render::graph {

// A versioned reference to a frame-graph resource of type T (gl::Texture2D or gl::Buffer).
template <class T>
struct Id {
    static constexpr std::uint32_t kNone = UINT32_MAX;
    std::uint32_t index = kNone;
    std::uint32_t version = 0;
    bool valid() const { return index != kNone; }
    explicit operator bool() const { return valid(); }
    bool operator==(const Id&) const = default;
};
using TextureId = Id<gl::Texture2D>;
using BufferId = Id<gl::Buffer>;

// Handles that features share within a frame, one entry per type (e.g. the G-buffer's three textures).
class Blackboard {
public:
    template <class T>
    void put(T value) { entries_[typeid(T)] = std::move(value); }
    template <class T>
    const T* find() const {
        const auto it = entries_.find(typeid(T));
        return it == entries_.end() ? nullptr : std::any_cast<T>(&it->second);
    }
    template <class T>
    const T& get() const {
        const T* v = find<T>();
        FACET_ASSERT(v != nullptr);
        return *v;
    }

private:
    std::unordered_map<std::type_index, std::any> entries_;
};

class FrameGraph;

// What a pass declares while it is being set up. Every call takes the handle the caller holds; writes return
// the new version, which later passes must use.
class PassBuilder {
public:
    TextureId createTexture(const std::string& name, const TextureDesc& desc);
    TextureId read(TextureId texture);
    BufferId read(BufferId buffer);
    // Render-target writes, in attachment order; the pass's framebuffer is made from them.
    [[nodiscard]] TextureId writeColor(TextureId texture);
    [[nodiscard]] TextureId writeDepth(TextureId texture);
    // Writes the pass makes itself, outside the graph's framebuffer (layers of an array texture, image stores).
    [[nodiscard]] TextureId write(TextureId texture);
    [[nodiscard]] BufferId write(BufferId buffer);
    // Writes that leave the graph (readback, presentation): the pass is never culled.
    void sideEffect();

private:
    friend class FrameGraph;
    PassBuilder(FrameGraph& graph, std::size_t pass) : graph_(graph), pass_(pass) {}
    FrameGraph& graph_;
    std::size_t pass_;
};

// What a pass gets while it executes.
class PassResources {
public:
    const gl::Texture2D& texture(TextureId texture) const;
    const gl::Buffer& buffer(BufferId buffer) const;
    // A persistent texture's contents are undefined this frame (just made, or remade at a new size or format):
    // history must be rebuilt rather than read.
    bool isNew(TextureId texture) const;
    // The framebuffer of the pass's colour and depth writes, bound with its viewport set (null if none).
    const gl::Framebuffer* framebuffer() const { return framebuffer_; }

private:
    friend class FrameGraph;
    const FrameGraph* graph_ = nullptr;
    const gl::Framebuffer* framebuffer_ = nullptr;
};

struct PassRecord {
    std::string name;
    bool culled = false;
    double cpuMs = 0.0;
};

class FrameGraph {
public:
    using Setup = std::function<void(PassBuilder&)>;
    using Execute = std::function<core::Expected<void>(const PassResources&)>;

    FrameGraph(TexturePool& pool, PassTimers& timers) : pool_(pool), timers_(timers) {}

    // A texture or buffer that lives outside the graph (the renderer's targets, a feature's own buffers). Its
    // contents at import are version 0.
    TextureId importTexture(const std::string& name, const gl::Texture2D& texture);
    BufferId importBuffer(const std::string& name, const gl::Buffer& buffer);
    // A texture that keeps its contents from frame to frame (history): the pool keeps it under `key` while
    // frames declare it, remakes it when `desc` changes, and frees it after TexturePool::endFrame's idle frames
    // without a declaration (or at TexturePool::releasePersistent). Version 0 is last frame's contents.
    TextureId persistentTexture(const std::string& key, const TextureDesc& desc);
    void addPass(const std::string& name, const Setup& setup, Execute execute);
    // A resource whose contents must exist when the frame ends (what the frame is for): this version of it.
    void markOutput(TextureId texture);

    Blackboard& blackboard() { return blackboard_; }
    const Blackboard& blackboard() const { return blackboard_; }

    // Reports the first error made while declaring (a stale or unknown handle), then culls, allocates transient
    // textures and builds framebuffers (an incomplete framebuffer is an error too).
    core::Expected<void> compile();
    // Runs the live passes; the records cover every declared pass, culled ones included. Stops at a pass that
    // fails and returns its error, naming the pass.
    core::Expected<std::vector<PassRecord>> execute();

private:
    friend class PassBuilder;
    friend class PassResources;
    enum class Kind { Texture, Buffer };
    struct Resource {
        std::string name;
        Kind kind = Kind::Texture;
        TextureDesc desc;
        const gl::Texture2D* texture = nullptr;  // imported or persistent, or assigned by compile()
        const gl::Buffer* buffer = nullptr;
        bool imported = false;   // owned outside the graph (imported or persistent): never returned to the pool
        bool isNew = false;      // persistent, and made this frame
        std::uint32_t version = 0;  // the current version
        std::vector<std::uint32_t> outputVersions;
        int firstUse = -1, lastUse = -1;
    };
    struct Access {
        std::uint32_t resource = 0;
        std::uint32_t version = 0;
    };
    struct Pass {
        std::string name;
        Execute execute;
        std::vector<Access> reads, writes;  // every write (colour, depth, other) with the version it makes
        std::vector<std::uint32_t> colorTargets;
        std::uint32_t depthTarget = UINT32_MAX;
        bool sideEffect = false;
        bool live = false;
        const gl::Framebuffer* framebuffer = nullptr;
    };
    std::uint32_t addResource(Resource resource);
    // Checks that `pass` may use this handle (it exists, is of the kind, is the current version); the first
    // failure is kept for compile().
    bool check(std::size_t pass, std::uint32_t index, std::uint32_t version, Kind kind);
    std::uint32_t readAccess(std::size_t pass, std::uint32_t index, std::uint32_t version, Kind kind);
    std::uint32_t writeAccess(std::size_t pass, std::uint32_t index, std::uint32_t version, Kind kind);
    void cull();
    core::Expected<void> allocate();

    TexturePool& pool_;
    PassTimers& timers_;
    std::vector<Resource> resources_;
    std::vector<Pass> passes_;
    Blackboard blackboard_;
    std::optional<core::Error> declarationError_;
};

}  // namespace facet::render::graph
