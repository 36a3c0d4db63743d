#pragma once
// Frame graph: each frame the renderer declares its passes with the textures they read and write; compile()
// culls every pass whose results nobody needs (walking back from the outputs and from passes with side effects),
// allocates transient textures from a pool (reused across frames and between passes whose lifetimes do not
// overlap), and execute() runs the live passes in declaration order, timing each on the CPU and the GPU.
// Passes that a scene does not need are not declared at all (no transparent draws: no transparent pass), so
// culling is for outputs that are declared but unread (debug and optional targets).
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <facet/render/gl/Gl.hpp>

#include "PassTimers.hpp"
#include "TexturePool.hpp"

namespace facet::render::graph {

using ResourceId = std::uint32_t;

class FrameGraph;

// What a pass declares while it is being set up.
class PassBuilder {
public:
    ResourceId createTexture(const std::string& name, const TextureDesc& desc);
    void read(ResourceId resource);
    // Render-target writes, in attachment order; the pass's framebuffer is made from them.
    void writeColor(ResourceId resource);
    void writeDepth(ResourceId resource);
    // A write the pass makes itself, outside the graph's framebuffer (layers of an array texture).
    void write(ResourceId resource);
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
    const gl::Texture2D& texture(ResourceId resource) const;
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
    FrameGraph(TexturePool& pool, PassTimers& timers) : pool_(pool), timers_(timers) {}

    // A texture that lives outside the graph (the renderer's persistent targets).
    ResourceId importTexture(const std::string& name, const gl::Texture2D& texture);
    void addPass(const std::string& name, const std::function<void(PassBuilder&)>& setup,
                 std::function<void(const PassResources&)> execute);
    // Resources whose contents must exist when the frame ends (what the frame is for).
    void markOutput(ResourceId resource);

    // Culls, allocates transient textures and builds framebuffers. Fails only if a framebuffer is incomplete.
    core::Expected<void> compile();
    // Runs the live passes; the records cover every declared pass, culled ones included.
    std::vector<PassRecord> execute();

private:
    friend class PassBuilder;
    friend class PassResources;
    struct Resource {
        std::string name;
        TextureDesc desc;
        const gl::Texture2D* texture = nullptr;  // imported, or assigned by compile()
        bool imported = false;
        bool output = false;
        int firstUse = -1, lastUse = -1;
    };
    struct Pass {
        std::string name;
        std::function<void(const PassResources&)> execute;
        std::vector<ResourceId> reads, colorWrites, otherWrites, creates;
        ResourceId depthWrite = UINT32_MAX;
        bool sideEffect = false;
        bool live = false;
        const gl::Framebuffer* framebuffer = nullptr;
    };
    TexturePool& pool_;
    PassTimers& timers_;
    std::vector<Resource> resources_;
    std::vector<Pass> passes_;
};

}  // namespace facet::render::graph
