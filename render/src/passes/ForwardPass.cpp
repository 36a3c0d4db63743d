// Forward pass. Shader variants come from the material's features (which texture maps it has, alpha mask), so a
// scene compiles only the variants its materials use.
#include <algorithm>
#include <numeric>

#include <facet/core/Log.hpp>

#include "ForwardPass.hpp"

namespace facet::render {
namespace {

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
    kReflections = 1u << 17,    // HAS_SSR: opaque shading reads the screen-space reflections
    kSsrSurface = 1u << 18,     // the depth prepass writes the reflection rays' start
    kReflectionSplit = 1u << 19,  // SSR_SPLIT: opaque shading writes the this-frame reflections' composite inputs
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
        {kIrradianceCube, "HAS_IRRADIANCE_CUBE"}, {kSurfaceLists, "SURFACE_LISTS"},
        {kReflections, "HAS_SSR"},        {kSsrSurface, "SSR_SURFACE"},
        {kReflectionSplit, "SSR_SPLIT"}};
    std::vector<std::string> d;
    for (const auto& [bit, name] : kNames)
        if (bits & bit) d.emplace_back(name);
    appendLightKindDefines(bits, d);
    return d;
}

}  // namespace

namespace {
// Milliseconds since `start` (the mesh passes' CPU split: ForwardPass::submitMs, drawCallMs).
double msSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}
}  // namespace

void ForwardPass::prepare(const RenderWorld& world) {
    const auto start = std::chrono::steady_clock::now();
    batches_.upload(world);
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
    drawCallMs_ = 0.0;
    passMs_ = msSince(start);
}

void ForwardPass::declareDepthPrepass(graph::FrameGraph& graph, Frame& frame) {
    graph.addPass("depth prepass",
                  [&](graph::PassBuilder& b) {
                      auto t = graph.blackboard().get<SceneTargets>();
                      if (frame.setup.reflections) {
                          const int w = frame.ctx.targets.width, h = frame.ctx.targets.height;
                          graph.blackboard().put(ReflectionSurfaces{b.writeColor(b.createTexture("ssr surface", {w, h, gl::Format::Rgba16}))});
                      }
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
                      if (const auto* reflections = graph.blackboard().find<Reflections>()) b.read(reflections->texture);
                      t.hdr = b.writeColor(t.hdr);
                      t.depth = b.writeDepth(t.depth);
                      graph.blackboard().put(t);
                      if (frame.ctx.reflectionsThisFrame)
                          writeReflectionSplit(graph, b, frame.ctx.targets.width, frame.ctx.targets.height, true);
                  },
                  [this, &frame, &graph](const graph::PassResources& r) -> core::Expected<void> {
                      if (const auto* reflections = graph.blackboard().find<Reflections>())
                          gl::bindTexture(unit::Reflections, r.texture(reflections->texture));
                      if (frame.ctx.reflectionsThisFrame)
                          for (int attachment : {1, 2}) gl::clearColor(*r.framebuffer(), attachment, vec4(0.0f));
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

namespace {

// Looks meshes up once per run of equal handles (draws of one mesh tend to be neighbours).
class MeshLookup {
public:
    explicit MeshLookup(PassContext& ctx) : ctx_(ctx) {}
    const GpuMesh* operator()(MeshHandle h) {
        if (h != last_ || first_) {
            mesh_ = ctx_.gpu.mesh(h, ctx_.assets);
            last_ = h;
            first_ = false;
        }
        return mesh_;
    }

private:
    PassContext& ctx_;
    MeshHandle last_;
    const GpuMesh* mesh_ = nullptr;
    bool first_ = true;
};

// One batch key per draw of `order`: the mesh and state here, the material's part from `materialKey`. A draw
// whose mesh cannot be drawn keeps a null mesh, which drops it from the batches.
template <class MaterialKey>
void fillKeys(const RenderWorld& world, PassContext& ctx, std::span<const std::size_t> order, std::vector<BatchKey>& keys,
              MaterialKey&& materialKey) {
    const DrawList& draws = world.draws;
    MeshLookup meshOf(ctx);
    keys.resize(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
        const std::size_t i = order[k];
        const RenderMaterial& m = world.materials[draws.material[i]];
        BatchKey& key = keys[k];
        key = {};
        key.mesh = meshOf(draws.mesh[i]);
        if (!key.mesh) continue;
        materialKey(m, key);
        key.doubleSided = m.doubleSided;
        key.mirrored = draws.mirrored[i] != 0;
    }
}

}  // namespace

void ForwardPass::drawDepthOnly(const RenderWorld& world, PassContext& ctx, const gl::Framebuffer& target) {
    const auto start = std::chrono::steady_clock::now();
    gl::clearDepth(target, 0.0f);
    if (ctx.reflections) gl::clearColor(target, 0, vec4(0.0f));  // alpha 0: no surface to start a reflection ray from
    // Masked materials discard by their base colour's alpha, so their variant samples it; others write depth with
    // an empty fragment shader, and batch regardless of their material. With reflections every material writes
    // its shading normal and roughness, so it samples the maps those come from.
    fillKeys(world, ctx, opaque_, keys_, [&](const RenderMaterial& m, BatchKey& key) {
        const bool masked = m.alphaMode == RenderAlphaMode::Mask;
        key.textures.baseColor = masked ? ctx.gpu.texture(m.baseColorTexture, ctx.assets) : nullptr;
        key.variant = masked ? (kAlphaMask | (key.textures.baseColor ? kBaseColorMap : 0u)) : 0u;
        if (ctx.reflections) {
            key.textures.metallicRoughness = ctx.gpu.texture(m.metallicRoughnessTexture, ctx.assets);
            key.textures.normal = ctx.gpu.texture(m.normalTexture, ctx.assets);
            key.variant |= kSsrSurface | (key.textures.metallicRoughness ? kMetallicRoughnessMap : 0u) |
                           (key.textures.normal ? kNormalMap : 0u) | (ctx.specularAntiAliasing ? kSpecularAa : 0u);
        }
        key.uvTransforms = key.textures.any() ? &m.uvTransforms : nullptr;
    });
    batches_.bind();
    static constexpr std::string_view kFiles[] = {"forward.vert", "depth_only.frag"};
    for (const DrawBatch& batch : batches_.build(opaque_, keys_, DrawBatches::Merge::AllOfKey)) {
        auto cached = depthPrograms_.find(batch.key.variant);
        if (cached == depthPrograms_.end()) {
            auto program = ctx.shaders.program(kFiles, variantDefines(batch.key.variant));
            if (!program) core::logError(program.error().toString());
            cached = depthPrograms_.emplace(batch.key.variant, program ? *program : nullptr).first;
        }
        if (!cached->second) continue;
        if (batch.key.textures.baseColor) gl::bindTexture(unit::BaseColorMap, *batch.key.textures.baseColor);
        if (batch.key.textures.metallicRoughness) gl::bindTexture(unit::MetallicRoughnessMap, *batch.key.textures.metallicRoughness);
        if (batch.key.textures.normal) gl::bindTexture(unit::NormalMap, *batch.key.textures.normal);
        submit(*cached->second, batch, {gl::DepthTest::Greater, true, batch.key.doubleSided ? gl::Cull::None : gl::Cull::Back,
                                        gl::Blend::Off, batch.key.mirrored});
    }
    passMs_ += msSince(start);
}

void ForwardPass::drawOpaque(const RenderWorld& world, PassContext& ctx, const gl::Framebuffer& target, bool afterPrepass) {
    const auto start = std::chrono::steady_clock::now();
    gl::clearColor(target, 0, vec4(0.0f, 0.0f, 0.0f, 1.0f));
    if (!afterPrepass) gl::clearDepth(target, 0.0f);  // reversed-Z: 0 is infinitely far
    drawShaded(world, ctx, opaque_, Shading::Opaque, afterPrepass);
    passMs_ += msSince(start);
}

void ForwardPass::drawGBuffer(const RenderWorld& world, PassContext& ctx, const gl::Framebuffer& target) {
    const auto start = std::chrono::steady_clock::now();
    for (int attachment = 0; attachment < 4; ++attachment) gl::clearColor(target, attachment, vec4(0.0f, 0.0f, 0.0f, 1.0f));
    gl::clearDepth(target, 0.0f);
    gl::setFramebufferSrgb(true);  // base colour is stored sRGB-encoded (8 bits where the eye needs them)
    drawShaded(world, ctx, opaque_, Shading::GBuffer, false);
    gl::setFramebufferSrgb(false);
    passMs_ += msSince(start);
}

void ForwardPass::drawBlended(const RenderWorld& world, PassContext& ctx) {
    const auto start = std::chrono::steady_clock::now();
    drawShaded(world, ctx, blended_, Shading::Blended, false);
    passMs_ += msSince(start);
}

std::uint32_t ForwardPass::shadedVariant(const RenderMaterial& m, const MaterialTextures& tex, const PassContext& ctx, Shading shading) const {
    // The G-buffer variant has only material features; lighting features belong to the lighting pass.
    const std::uint32_t aa = ctx.specularAntiAliasing ? kSpecularAa : 0u;
    const std::uint32_t material = variantBits(m, tex, ctx.debugView, ctx.environment);
    if (shading == Shading::GBuffer) return (material & ~kIbl) | kGBufferVariant | aa;
    const bool opaque = shading == Shading::Opaque;
    return material | lightBits_ | (ctx.environment && ctx.irradianceCube ? kIrradianceCube : 0u) |
           (ctx.clustered ? kClustered : 0u) | aa | (ctx.shadowMask && opaque ? kShadowMask : 0u) |
           (ctx.clustered && ctx.surfaceLists && opaque ? kSurfaceLists : 0u) | (ctx.sdfShadows && opaque ? kSdfShadows : 0u) |
           (ctx.reflections && opaque ? (ctx.reflectionsThisFrame ? kReflectionSplit : kReflections) : 0u);
}

void ForwardPass::drawShaded(const RenderWorld& world, PassContext& ctx, std::span<const std::size_t> order, Shading shading,
                             bool depthEqual) {
    fillKeys(world, ctx, order, keys_, [&](const RenderMaterial& m, BatchKey& key) {
        key.textures = {ctx.gpu.texture(m.baseColorTexture, ctx.assets), ctx.gpu.texture(m.metallicRoughnessTexture, ctx.assets),
                        ctx.gpu.texture(m.normalTexture, ctx.assets),
                        ctx.environment ? ctx.gpu.texture(m.occlusionTexture, ctx.assets) : nullptr,  // occludes image-based light only
                        ctx.gpu.texture(m.emissiveTexture, ctx.assets)};
        key.variant = shadedVariant(m, key.textures, ctx, shading);
        key.uvTransforms = key.textures.any() ? &m.uvTransforms : nullptr;
    });
    skipped_ += std::size_t(std::count_if(keys_.begin(), keys_.end(), [](const BatchKey& k) { return !k.mesh; }));
    static constexpr std::string_view kForward[] = {"forward.vert", "forward.frag"};
    static constexpr std::string_view kGBuffer[] = {"forward.vert", "gbuffer.frag"};
    const bool blend = shading == Shading::Blended;
    batches_.bind();
    for (const DrawBatch& batch : batches_.build(order, keys_, blend ? DrawBatches::Merge::Consecutive : DrawBatches::Merge::AllOfKey)) {
        const std::uint32_t bits = batch.key.variant;
        auto cached = programs_.find(bits);
        if (cached == programs_.end()) {
            auto program = ctx.shaders.program(bits & kGBufferVariant ? std::span(kGBuffer) : std::span(kForward),
                                               variantDefines(bits & ~kGBufferVariant));
            if (!program) core::logError(program.error().toString());  // once per variant: the failure is cached
            cached = programs_.emplace(bits, program ? *program : nullptr).first;
        }
        if (!cached->second) {
            skipped_ += batch.count;
            continue;
        }
        const MaterialTextures& tex = batch.key.textures;
        if (tex.baseColor) gl::bindTexture(unit::BaseColorMap, *tex.baseColor);
        if (tex.metallicRoughness) gl::bindTexture(unit::MetallicRoughnessMap, *tex.metallicRoughness);
        if (tex.normal) gl::bindTexture(unit::NormalMap, *tex.normal);
        if (tex.occlusion) gl::bindTexture(unit::OcclusionMap, *tex.occlusion);
        if (tex.emissive) gl::bindTexture(unit::EmissiveMap, *tex.emissive);
        submit(*cached->second, batch,
               {depthEqual ? gl::DepthTest::Equal : gl::DepthTest::Greater, !blend && !depthEqual,
                batch.key.doubleSided ? gl::Cull::None : gl::Cull::Back, blend ? gl::Blend::Alpha : gl::Blend::Off, batch.key.mirrored});
    }
}

void ForwardPass::submit(const gl::Program& p, const DrawBatch& batch, const gl::PipelineState& state) {
    gl::applyState(state);
    p.use();
    p.set(0, batch.first);
    if (batch.key.uvTransforms) p.set(7, std::span<const vec4>(*batch.key.uvTransforms));
    batch.key.mesh->vertexArray.bind();
    const auto start = std::chrono::steady_clock::now();
    gl::drawIndexedInstanced(batch.key.mesh->indexCount, batch.count);
    drawCallMs_ += msSince(start);
    ++drawCalls_;
}

}  // namespace facet::render
