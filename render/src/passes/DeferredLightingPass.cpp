#include "DeferredLightingPass.hpp"

#include <facet/render/GpuLayouts.hpp>
#include "ForwardPass.hpp"

namespace facet::render {

void DeferredLightingPass::declare(graph::FrameGraph& graph, Frame& frame) {
    const GBuffer g = graph.blackboard().get<GBuffer>();
    graph.addPass("deferred lighting",
                  [&](graph::PassBuilder& b) {
                      graph::Blackboard& board = graph.blackboard();
                      auto t = board.get<SceneTargets>();
                      b.read(g.baseColor);
                      b.read(g.normal);
                      b.read(g.material);
                      b.read(t.depth);
                      if (const auto* m = board.find<ShadowMask>()) b.read(m->mask);
                      const auto& lists = board.get<LightLists>();
                      b.read(lists.froxels);
                      if (lists.surfaces) b.read(lists.surfaces);
                      if (const auto* reflections = board.find<Reflections>()) b.read(reflections->texture);
                      t.hdr = b.writeColor(b.read(t.hdr));
                      board.put(t);
                      if (frame.ctx.reflectionsThisFrame)
                          writeReflectionSplit(graph, b, frame.ctx.targets.width, frame.ctx.targets.height, true);
                  },
                  [this, &frame, &graph, g](const graph::PassResources& r) {
                      if (const auto* reflections = graph.blackboard().find<Reflections>())
                          gl::bindTexture(unit::Reflections, r.texture(reflections->texture));
                      if (frame.ctx.reflectionsThisFrame)  // lighting adds onto them (its blending is additive)
                          for (int attachment : {1, 2}) gl::clearColor(*r.framebuffer(), attachment, vec4(0.0f));
                      const GBufferTextures textures{&r.texture(g.baseColor), &r.texture(g.normal), &r.texture(g.material), &frame.ctx.targets.depth};
                      return execute(frame.ctx, textures, frame.lightBits);
                  });
}

core::Expected<void> DeferredLightingPass::execute(PassContext& ctx, const GBufferTextures& g, std::uint32_t lightBits) {
    constexpr std::uint32_t kIblBit = 1u << 0, kLambertBit = 1u << 1, kShadowBit = 1u << 2, kSdfShadowBit = 1u << 3,
                            kIrradianceCubeBit = 1u << 4, kSurfaceListsBit = 1u << 5,
                            kReflectionsBit = 1u << 6, kReflectionSplitBit = 1u << 7;
    const std::uint32_t key = lightBits | (ctx.environment ? kIblBit : 0u) | (ctx.debugView == DebugView::Lambert ? kLambertBit : 0u) |
                              (ctx.shadowMask ? kShadowBit : 0u) | (ctx.sdfShadows ? kSdfShadowBit : 0u) |
                              (ctx.environment && ctx.irradianceCube ? kIrradianceCubeBit : 0u) |
                              (ctx.surfaceLists ? kSurfaceListsBit : 0u) | (ctx.reflections ? (ctx.reflectionsThisFrame ? kReflectionSplitBit : kReflectionsBit) : 0u);
    auto cached = programs_.find(key);
    if (cached == programs_.end()) {
        std::vector<std::string> defines;
        appendLightKindDefines(lightBits, defines);
        if (key & kIblBit) defines.emplace_back("HAS_IBL");
        if (key & kLambertBit) defines.emplace_back("DEBUG_LAMBERT");
        if (key & kShadowBit) defines.emplace_back("HAS_SHADOW_MASK");
        if (key & kSdfShadowBit) defines.emplace_back("HAS_SDF_SHADOWS");
        if (key & kIrradianceCubeBit) defines.emplace_back("HAS_IRRADIANCE_CUBE");
        if (key & kSurfaceListsBit) defines.emplace_back("SURFACE_LISTS");
        if (key & kReflectionsBit) defines.emplace_back("HAS_SSR");
        if (key & kReflectionSplitBit) defines.emplace_back("SSR_SPLIT");
        defines.emplace_back("CLUSTERED");
        static constexpr std::string_view kFiles[] = {"fullscreen.vert", "deferred_lighting.frag"};
        auto program = ctx.shaders.program(kFiles, defines);
        if (!program) return std::unexpected(program.error());
        cached = programs_.emplace(key, *program).first;
    }
    if (!empty_.name()) empty_ = gl::VertexArray::createEmpty();
    gl::applyState({gl::DepthTest::Off, false, gl::Cull::None, gl::Blend::Additive, false});
    cached->second->use();
    gl::bindTexture(unit::GBufferBaseColor, *g.baseColor);
    gl::bindTexture(unit::GBufferNormal, *g.normal);
    gl::bindTexture(unit::GBufferMaterial, *g.material);
    gl::bindTexture(unit::SceneDepth, *g.depth);
    empty_.bind();
    gl::drawFullscreenTriangle();
    return {};
}

}  // namespace facet::render
