// Forward pass. Shader variants come from the material's features (which texture maps it has, alpha mask), so a
// scene compiles only the variants its materials use.
#include <algorithm>
#include <numeric>

#include <facet/core/Log.hpp>

#include "../FrameUniforms.hpp"
#include "ForwardPass.hpp"

namespace facet::render {
namespace {

struct MaterialTextures {
    const gl::Texture2D* baseColor = nullptr;
    const gl::Texture2D* metallicRoughness = nullptr;
    const gl::Texture2D* normal = nullptr;
    const gl::Texture2D* occlusion = nullptr;  // only looked up when the scene has image-based light to occlude
    const gl::Texture2D* emissive = nullptr;
};

// Variant features as bits, so the per-draw lookup is an integer key rather than a list of strings.
enum VariantBit : std::uint32_t {
    kBaseColorMap = 1u << 0,
    kMetallicRoughnessMap = 1u << 1,
    kNormalMap = 1u << 2,
    kEmissiveMap = 1u << 3,
    kAlphaMask = 1u << 4,
    kDebugLambert = 1u << 5,
    kIbl = 1u << 6,
    kOcclusionMap = 1u << 7,
    kSpecularAa = 1u << 12,
    kShadowMask = 1u << 13,
    kSdfShadows = 1u << 14,
    kIrradianceCube = 1u << 15,
    kSurfaceLists = 1u << 16,
    kGBufferVariant = 1u << 20,  // cache key only: the G-buffer program
};

}  // namespace

void appendLightKindDefines(std::uint32_t bits, std::vector<std::string>& defines) {
    if (bits & kPointLights) defines.emplace_back("HAS_POINT_LIGHTS");
    if (bits & kSpotLights) defines.emplace_back("HAS_SPOT_LIGHTS");
    if (bits & kDirectionalLights) defines.emplace_back("HAS_DIRECTIONAL_LIGHTS");
}

namespace {

std::uint32_t variantBits(const RenderMaterial& m, const MaterialTextures& t, DebugView debug, bool ibl) {
    return (t.baseColor ? kBaseColorMap : 0u) | (t.metallicRoughness ? kMetallicRoughnessMap : 0u) |
           (t.normal ? kNormalMap : 0u) | (t.emissive ? kEmissiveMap : 0u) |
           (m.alphaMode == RenderAlphaMode::Mask ? kAlphaMask : 0u) | (debug == DebugView::Lambert ? kDebugLambert : 0u) |
           (ibl ? kIbl : 0u) | (t.occlusion ? kOcclusionMap : 0u);
}

std::vector<std::string> variantDefines(std::uint32_t bits) {
    static constexpr std::pair<std::uint32_t, const char*> kNames[] = {
        {kBaseColorMap, "HAS_BASE_COLOR_MAP"}, {kMetallicRoughnessMap, "HAS_METALLIC_ROUGHNESS_MAP"},
        {kNormalMap, "HAS_NORMAL_MAP"},        {kEmissiveMap, "HAS_EMISSIVE_MAP"},
        {kAlphaMask, "ALPHA_MASK"},            {kDebugLambert, "DEBUG_LAMBERT"},
        {kIbl, "HAS_IBL"},                     {kOcclusionMap, "HAS_OCCLUSION_MAP"},
        {kClustered, "CLUSTERED"},             {kSpecularAa, "SPECULAR_AA"},
        {kShadowMask, "HAS_SHADOW_MASK"}, {kSdfShadows, "HAS_SDF_SHADOWS"},
        {kIrradianceCube, "HAS_IRRADIANCE_CUBE"}, {kSurfaceLists, "SURFACE_LISTS"}};
    std::vector<std::string> d;
    for (const auto& [bit, name] : kNames)
        if (bits & bit) d.emplace_back(name);
    appendLightKindDefines(bits, d);
    return d;
}

}  // namespace

void ForwardPass::prepare(const RenderWorld& world) {
    // Order: opaque/mask near-to-far (early depth rejection); blend far-to-near.
    const DrawList& draws = world.draws;
    std::vector<float> viewDepth(draws.size());
    for (std::size_t i = 0; i < draws.size(); ++i) viewDepth[i] = -(world.camera.view * draws.model[i][3]).z;
    opaque_.clear();
    blended_.clear();
    for (std::size_t i = 0; i < draws.size(); ++i)
        (world.materials[draws.material[i]].alphaMode == RenderAlphaMode::Blend ? blended_ : opaque_).push_back(i);
    std::stable_sort(opaque_.begin(), opaque_.end(), [&](std::size_t a, std::size_t b) { return viewDepth[a] < viewDepth[b]; });
    std::stable_sort(blended_.begin(), blended_.end(), [&](std::size_t a, std::size_t b) { return viewDepth[a] > viewDepth[b]; });
    lightBits_ = 0;
    for (const RenderLight& l : world.lights)
        lightBits_ |= l.kind == LightKind::Point ? kPointLights : l.kind == LightKind::Spot ? kSpotLights : kDirectionalLights;
    skipped_ = 0;
    drawCalls_ = 0;
}

void ForwardPass::declareDepthPrepass(graph::FrameGraph& graph, Frame& frame) {
    graph.addPass("depth prepass",
                  [&](graph::PassBuilder& b) {
                      auto t = graph.blackboard().get<SceneTargets>();
                      t.depth = b.writeDepth(t.depth);
                      graph.blackboard().put(t);
                  },
                  [this, &frame](const graph::PassResources& r) -> core::Expected<void> {
                      drawDepthOnly(frame.world, frame.ctx, *r.framebuffer());
                      return {};
                  });
}

void ForwardPass::declareOpaque(graph::FrameGraph& graph, Frame& frame) {
    graph.addPass("opaque",
                  [&](graph::PassBuilder& b) {
                      auto t = graph.blackboard().get<SceneTargets>();
                      if (frame.setup.prepass) b.read(t.depth);
                      if (const auto* m = graph.blackboard().find<ShadowMask>()) b.read(m->mask);
                      if (const auto* l = graph.blackboard().find<LightLists>()) {
                          b.read(l->froxels);
                          if (l->surfaces) b.read(l->surfaces);
                      }
                      t.hdr = b.writeColor(t.hdr);
                      t.depth = b.writeDepth(t.depth);
                      graph.blackboard().put(t);
                  },
                  [this, &frame](const graph::PassResources& r) -> core::Expected<void> {
                      drawOpaque(frame.world, frame.ctx, *r.framebuffer(), frame.setup.prepass);
                      return {};
                  });
}

void ForwardPass::declareGBuffer(graph::FrameGraph& graph, Frame& frame) {
    // 12 bytes per pixel of colour (docs/architecture.md): transient, pooled across frames.
    const int w = frame.ctx.targets.width, h = frame.ctx.targets.height;
    graph.addPass("gbuffer",
                  [&](graph::PassBuilder& b) {
                      auto t = graph.blackboard().get<SceneTargets>();
                      GBuffer g;
                      g.baseColor = b.writeColor(b.createTexture("gbuffer base colour", {w, h, gl::Format::Srgb8Alpha8}));
                      g.normal = b.writeColor(b.createTexture("gbuffer normal", {w, h, gl::Format::Rg16}));
                      g.material = b.writeColor(b.createTexture("gbuffer material", {w, h, gl::Format::Rgba8}));
                      t.hdr = b.writeColor(t.hdr);  // emission
                      t.depth = b.writeDepth(t.depth);
                      graph.blackboard().put(t);
                      graph.blackboard().put(g);
                  },
                  [this, &frame](const graph::PassResources& r) -> core::Expected<void> {
                      drawGBuffer(frame.world, frame.ctx, *r.framebuffer());
                      return {};
                  });
}

void ForwardPass::declareTransparent(graph::FrameGraph& graph, Frame& frame) {
    graph.addPass("transparent",
                  [&](graph::PassBuilder& b) {
                      auto t = graph.blackboard().get<SceneTargets>();
                      // Blended surfaces are not in the depth the shadow mask and surface lists were made from.
                      if (const auto* l = graph.blackboard().find<LightLists>()) b.read(l->froxels);
                      t.hdr = b.writeColor(b.read(t.hdr));
                      t.depth = b.writeDepth(b.read(t.depth));
                      graph.blackboard().put(t);
                  },
                  [this, &frame](const graph::PassResources&) -> core::Expected<void> {
                      drawBlended(frame.world, frame.ctx);
                      return {};
                  });
}

void ForwardPass::drawDepthOnly(const RenderWorld& world, PassContext& ctx, const gl::Framebuffer& target) {
    gl::clearDepth(target, 0.0f);
    static constexpr std::string_view kFiles[] = {"forward.vert", "depth_only.frag"};
    const DrawList& draws = world.draws;
    for (std::size_t i : opaque_) {
        const RenderMaterial& m = world.materials[draws.material[i]];
        const GpuMesh* mesh = ctx.gpu.mesh(draws.mesh[i], ctx.assets);
        if (!mesh) continue;
        // Masked materials discard by their base colour's alpha, so their variant samples it; others write
        // depth with an empty fragment shader.
        const bool masked = m.alphaMode == RenderAlphaMode::Mask;
        const gl::Texture2D* baseColor = masked ? ctx.gpu.texture(m.baseColorTexture, ctx.assets) : nullptr;
        const std::uint32_t key = masked ? (kAlphaMask | (baseColor ? kBaseColorMap : 0u)) : 0u;
        auto cached = depthPrograms_.find(key);
        if (cached == depthPrograms_.end()) {
            auto program = ctx.shaders.program(kFiles, variantDefines(key));
            if (!program) core::logError(program.error().toString());
            cached = depthPrograms_.emplace(key, program ? *program : nullptr).first;
        }
        if (!cached->second) continue;
        const gl::Program& p = *cached->second;
        gl::applyState({gl::DepthTest::Greater, true, m.doubleSided ? gl::Cull::None : gl::Cull::Back, gl::Blend::Off,
                        draws.mirrored[i] != 0});
        p.use();
        p.set(0, draws.model[i]);
        if (masked) {
            p.set(2, m.baseColor);
            p.set(5, m.alphaCutoff);
            p.set(7, std::span<const vec4>(m.uvTransforms));
            if (baseColor) gl::bindTexture(kBaseColorMapUnit, *baseColor);
        }
        mesh->vertexArray.bind();
        gl::drawIndexed(mesh->indexCount);
    ++drawCalls_;
    }
}

void ForwardPass::drawOpaque(const RenderWorld& world, PassContext& ctx, const gl::Framebuffer& target, bool afterPrepass) {
    gl::clearColor(target, 0, vec4(0.0f, 0.0f, 0.0f, 1.0f));
    if (!afterPrepass) gl::clearDepth(target, 0.0f);  // reversed-Z: 0 is infinitely far
    for (std::size_t i : opaque_) draw(world, ctx, i, false, false, afterPrepass);
}

void ForwardPass::drawGBuffer(const RenderWorld& world, PassContext& ctx, const gl::Framebuffer& target) {
    for (int attachment = 0; attachment < 4; ++attachment) gl::clearColor(target, attachment, vec4(0.0f, 0.0f, 0.0f, 1.0f));
    gl::clearDepth(target, 0.0f);
    gl::setFramebufferSrgb(true);  // base colour is stored sRGB-encoded (8 bits where the eye needs them)
    for (std::size_t i : opaque_) draw(world, ctx, i, false, true);
    gl::setFramebufferSrgb(false);
}

void ForwardPass::drawBlended(const RenderWorld& world, PassContext& ctx) {
    for (std::size_t i : blended_) draw(world, ctx, i, true);
}

void ForwardPass::draw(const RenderWorld& world, PassContext& ctx, std::size_t i, bool blend, bool gbuffer, bool depthEqual) {
    static constexpr std::string_view kForward[] = {"forward.vert", "forward.frag"};
    static constexpr std::string_view kGBuffer[] = {"forward.vert", "gbuffer.frag"};
    const DrawList& draws = world.draws;
    const RenderMaterial& m = world.materials[draws.material[i]];
    const GpuMesh* mesh = ctx.gpu.mesh(draws.mesh[i], ctx.assets);
    if (!mesh) {
        ++skipped_;
        return;
    }
    MaterialTextures tex{ctx.gpu.texture(m.baseColorTexture, ctx.assets),
                         ctx.gpu.texture(m.metallicRoughnessTexture, ctx.assets),
                         ctx.gpu.texture(m.normalTexture, ctx.assets),
                         ctx.environment ? ctx.gpu.texture(m.occlusionTexture, ctx.assets) : nullptr,
                         ctx.gpu.texture(m.emissiveTexture, ctx.assets)};
    // The G-buffer variant has only material features; lighting features belong to the lighting pass.
    const std::uint32_t aa = ctx.specularAntiAliasing ? kSpecularAa : 0u;
    const std::uint32_t bits = gbuffer ? (variantBits(m, tex, ctx.debugView, ctx.environment) & ~kIbl) | kGBufferVariant | aa
                                       : variantBits(m, tex, ctx.debugView, ctx.environment) | lightBits_ |
                                             (ctx.environment && ctx.irradianceCube ? kIrradianceCube : 0u) |
                                             (ctx.clustered ? kClustered : 0u) | aa |
                                             (ctx.shadowMask && !blend ? kShadowMask : 0u) |
                                             (ctx.clustered && ctx.surfaceLists && !blend ? kSurfaceLists : 0u) |
                                             (ctx.sdfShadows && !blend ? kSdfShadows : 0u);
    auto cached = programs_.find(bits);
    if (cached == programs_.end()) {
        auto program = ctx.shaders.program(gbuffer ? std::span(kGBuffer) : std::span(kForward), variantDefines(bits & ~kGBufferVariant));
        if (!program) core::logError(program.error().toString());  // once per variant: the failure is cached
        cached = programs_.emplace(bits, program ? *program : nullptr).first;
    }
    if (!cached->second) {
        ++skipped_;
        return;
    }
    const gl::Program& p = *cached->second;
    gl::applyState({depthEqual ? gl::DepthTest::Equal : gl::DepthTest::Greater, !blend && !depthEqual,
                    m.doubleSided ? gl::Cull::None : gl::Cull::Back,
                    blend ? gl::Blend::Alpha : gl::Blend::Off, draws.mirrored[i] != 0});
    p.use();
    p.set(0, draws.model[i]);
    p.set(1, draws.normalMatrix[i]);
    p.set(2, m.baseColor);
    p.set(3, vec4(m.emissive, 0.0f));
    p.set(4, vec4(m.metallic, m.roughness, m.normalScale, m.occlusionStrength));
    p.set(5, m.alphaCutoff);
    p.set(6, draws.mirrored[i] ? -1.0f : 1.0f);
    p.set(7, std::span<const vec4>(m.uvTransforms));
    if (tex.baseColor) gl::bindTexture(kBaseColorMapUnit, *tex.baseColor);
    if (tex.metallicRoughness) gl::bindTexture(kMetallicRoughnessMapUnit, *tex.metallicRoughness);
    if (tex.normal) gl::bindTexture(kNormalMapUnit, *tex.normal);
    if (tex.occlusion) gl::bindTexture(kOcclusionMapUnit, *tex.occlusion);
    if (tex.emissive) gl::bindTexture(kEmissiveMapUnit, *tex.emissive);
    mesh->vertexArray.bind();
    gl::drawIndexed(mesh->indexCount);
    ++drawCalls_;
}

}  // namespace facet::render
