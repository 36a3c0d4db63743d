#pragma once
// ForwardPass: clears the HDR target and depth (reversed-Z: depth cleared to 0, test GREATER), draws opaque and
// alpha-masked geometry front-to-back in instanced batches (DrawBatches.hpp), then alpha-blended geometry back-to-front without
// depth writes. Every fragment loops over every light (the reference path that later paths must match).
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>
#include <unordered_map>

#include <facet/render/RenderWorld.hpp>

#include "DrawBatches.hpp"
#include "Frame.hpp"

namespace facet::render {

// Variant bits of the forward shader that depend on the frame (light kinds present) rather than the material.
inline constexpr std::uint32_t kPointLights = 1u << 8, kSpotLights = 1u << 9, kDirectionalLights = 1u << 10,
                               kClustered = 1u << 11;
// The HAS_*_LIGHTS defines (lighting.glsl) for the light-kind bits in `bits`, shared by every lit pass.
void appendLightKindDefines(std::uint32_t bits, std::vector<std::string>& defines);

class ForwardPass {
public:
    // Sorts the frame's draws into opaque (near to far) and blended (far to near) lists, and notes which light
    // kinds exist so that only their code is compiled into the shader variants.
    void prepare(const RenderWorld& world);
    bool hasBlended() const { return !blended_.empty(); }

    // The geometry feature's passes. Each reads SceneTargets (and what else it needs) from the graph's blackboard
    // and puts back the versions it wrote; the deferred G-buffer pass also puts GBuffer.
    void declareDepthPrepass(graph::FrameGraph& graph, Frame& frame);
    void declareOpaque(graph::FrameGraph& graph, Frame& frame);
    void declareGBuffer(graph::FrameGraph& graph, Frame& frame);
    void declareTransparent(graph::FrameGraph& graph, Frame& frame);
    // Clears `target`'s depth and writes the depth of the opaque and alpha-masked draws (masked ones discard by
    // their alpha, as in the main pass).
    void drawDepthOnly(const RenderWorld& world, PassContext& ctx, const gl::Framebuffer& target);
    // Clears `target` (colour black; depth to the reversed-Z far value 0 unless `afterPrepass`) and draws opaque
    // and masked geometry. After a depth prepass every draw tests EQUAL without writing depth, so each pixel is
    // shaded once.
    void drawOpaque(const RenderWorld& world, PassContext& ctx, const gl::Framebuffer& target, bool afterPrepass = false);
    // Deferred geometry pass: clears `target` (the three G-buffer targets, the HDR target, depth) and writes the
    // opaque and masked geometry's material inputs and emission (gbuffer.frag).
    void drawGBuffer(const RenderWorld& world, PassContext& ctx, const gl::Framebuffer& target);
    // Alpha-blended geometry, without depth writes.
    void drawBlended(const RenderWorld& world, PassContext& ctx);
    // Draws skipped this frame (missing mesh or shader variant).
    std::size_t skipped() const { return skipped_; }
    std::size_t drawCalls() const { return drawCalls_; }  // this frame's, over every pass
    // This frame's CPU time in the mesh passes outside the draw calls (prepare() included), and inside them.
    double submitMs() const { return passMs_ - drawCallMs_; }
    double drawCallMs() const { return drawCallMs_; }
    std::uint32_t lightBits() const { return lightBits_; }

    std::size_t gpuBytes() const { return batches_.gpuBytes(); }  // the draw and material records

private:
    enum class Shading { Opaque, GBuffer, Blended };
    std::uint32_t shadedVariant(const RenderMaterial& m, const MaterialTextures& tex, const PassContext& ctx, Shading shading) const;
    // Batches `order`'s draws by their key under `shading` and submits each batch as one instanced draw.
    void drawShaded(const RenderWorld& world, PassContext& ctx, std::span<const std::size_t> order, Shading shading, bool depthEqual);
    void submit(const gl::Program& program, const DrawBatch& batch, const gl::PipelineState& state);
    DrawBatches batches_;
    std::vector<BatchKey> keys_;  // scratch: one key per draw of the pass
    // Program per variant bit set (null: failed to build); programs are owned by the ShaderLibrary, which
    // outlives the pass.
    std::unordered_map<std::uint32_t, const gl::Program*> programs_;
    std::unordered_map<std::uint32_t, const gl::Program*> depthPrograms_;  // depth prepass, by alpha-mask variant
    std::vector<std::size_t> opaque_, blended_;
    std::uint32_t lightBits_ = 0;
    std::size_t skipped_ = 0;
    std::size_t drawCalls_ = 0;
    double passMs_ = 0.0, drawCallMs_ = 0.0;
};

}  // namespace facet::render
