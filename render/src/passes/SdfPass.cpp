#include <algorithm>

#include <facet/render/GpuLayouts.hpp>
#include "../sdf/SdfCodegen.hpp"
#include "ForwardPass.hpp"
#include "SdfPass.hpp"

namespace facet::render {
using graph::Blackboard;
namespace {


template <class T>
void upload(gl::Buffer& buffer, const std::vector<T>& data) {
    const std::size_t bytes = std::max<std::size_t>(data.size(), 1) * sizeof(T);
    if (buffer.size() < bytes) buffer = gl::Buffer::create(bytes + bytes / 2, nullptr, true);
    buffer.update(0, data.size() * sizeof(T), data.data());
}

}  // namespace

void SdfPass::prepare(const RenderWorld& world, const SdfSettings& settings) {
    const SdfScene& s = world.sdf;
    roots_ = std::uint32_t(s.roots.size());
    castsShadows_ = std::any_of(s.roots.begin(), s.roots.end(), [](const GpuSdfRoot& r) { return r.program.z != 0u; });
    if (!roots_) {
        // No SDF shapes: no SDF memory.
        nodes_ = {};
        program_ = {};
        roots_buffer_ = {};
        materials_ = {};
        return;
    }
    upload(nodes_, s.nodes);
    upload(program_, s.program);
    upload(roots_buffer_, s.roots);
    upload(materials_, s.materials);
    stackDepth_ = std::max<std::size_t>(s.maxStackDepth, 1);
    std::size_t depth = 1;
    pointDepth_ = 1;
    for (const glm::uvec2& ins : s.program) {
        if (ins.x == kSdfPushPoint) pointDepth_ = std::max(pointDepth_, ++depth);
        if (ins.x == kSdfPopPoint) --depth;
    }
    generated_ = settings.generatedShader ? sdf::generateDistanceFunction(s) : std::string();
    gl::bindStorageBuffer(ssbo::SdfNodes, nodes_);
    gl::bindStorageBuffer(ssbo::SdfProgram, program_);
    gl::bindStorageBuffer(ssbo::SdfRoots, roots_buffer_);
    gl::bindStorageBuffer(ssbo::SdfMaterials, materials_);
}

std::vector<std::string> SdfPass::defines(bool gbuffer) const {
    // Stack sizes rounded up to powers of two, so that scenes of similar depth share one variant.
    auto pow2 = [](std::size_t n) {
        std::size_t p = 1;
        while (p < n) p *= 2;
        return p;
    };
    std::vector<std::string> d{"SDF_STACK " + std::to_string(pow2(stackDepth_)), "SDF_POINTS " + std::to_string(pow2(pointDepth_))};
    if (gbuffer) d.emplace_back("SDF_GBUFFER");
    if (!generated_.empty()) {
        d.emplace_back("SDF_GENERATED");
        d.emplace_back("SDF_GENERATED_CODE " + generated_);
    }
    return d;
}

vec4 SdfPass::marchUniform(const RenderWorld& world, const SdfSettings& settings, int height) const {
    // Half the angle a pixel subtends at the centre of the image, times the epsilon in pixels.
    const float pixelAngle = settings.pixelEpsilon / (world.camera.projection[1][1] * float(height));
    return vec4(float(std::clamp(settings.maxSteps, 1, 4096)), pixelAngle, std::max(settings.relaxation, 1.0f), float(roots_));
}

void SdfPass::declareMarch(graph::FrameGraph& graph, Frame& frame) {
    const bool gbuffer = frame.setup.deferred;
    graph.addPass("sdf march",
                  [&, gbuffer](graph::PassBuilder& b) {
                      Blackboard& board = graph.blackboard();
                      auto t = board.get<SceneTargets>();
                      SdfSurfaces surfaces;
                      surfaces.inGBuffer = gbuffer;
                      surfaces.defines = defines(false);
                      if (gbuffer) {
                          // Into the same G-buffer and depth as the meshes, before shadows so that they receive them.
                          auto g = board.get<GBuffer>();
                          g.baseColor = b.writeColor(b.read(g.baseColor));
                          g.normal = b.writeColor(b.read(g.normal));
                          g.material = b.writeColor(b.read(g.material));
                          t.hdr = b.writeColor(b.read(t.hdr));
                          board.put(g);
                          surfaces.ids = g.material;
                          surfaces.normals = g.normal;
                      } else {
                          const int w = frame.ctx.targets.width, h = frame.ctx.targets.height;
                          surfaces.ids = b.writeColor(b.createTexture("sdf ids", {w, h, gl::Format::R32UI}));
                          surfaces.normals = b.writeColor(b.createTexture("sdf normals", {w, h, gl::Format::Rg16}));
                          // The reflection rays start from SDF surfaces too (after the prepass wrote the meshes').
                          if (const auto* start = board.find<ReflectionSurfaces>())
                              board.put(ReflectionSurfaces{b.writeColor(b.read(start->surface))});
                      }
                      t.depth = b.writeDepth(b.read(t.depth));
                      board.put(t);
                      board.put(surfaces);
                      if (castsShadows_)
                          board.put(SdfShadowCasting{defines(false), marchUniform(frame.world, frame.settings.sdf, frame.ctx.targets.height)});
                  },
                  [this, &frame, gbuffer](const graph::PassResources& r) {
                      return march(frame.ctx, frame.world, frame.settings.sdf, gbuffer, frame.ctx.reflections && !gbuffer, *r.framebuffer());
                  });
}

void SdfPass::declareShading(graph::FrameGraph& graph, Frame& frame) {
    const SdfSurfaces surfaces = graph.blackboard().get<SdfSurfaces>();
    graph.addPass("sdf shading",
                  [&](graph::PassBuilder& b) {
                      Blackboard& board = graph.blackboard();
                      auto t = board.get<SceneTargets>();
                      b.read(surfaces.ids);
                      b.read(surfaces.normals);
                      b.read(t.depth);
                      if (const auto* m = board.find<ShadowMask>()) b.read(m->mask);
                      if (const auto* l = board.find<LightLists>()) b.read(l->froxels);
                      if (const auto* reflections = board.find<Reflections>()) b.read(reflections->texture);
                      t.hdr = b.writeColor(b.read(t.hdr));
                      board.put(t);
                      if (frame.ctx.reflectionsThisFrame)
                          writeReflectionSplit(graph, b, frame.ctx.targets.width, frame.ctx.targets.height, false);
                  },
                  [this, &frame, &graph, surfaces](const graph::PassResources& r) {
                      if (const auto* reflections = graph.blackboard().find<Reflections>())
                          gl::bindTexture(unit::Reflections, r.texture(reflections->texture));
                      return shade(frame.ctx, frame.world, frame.settings.sdf, frame.ctx.targets.depth, r.texture(surfaces.ids),
                                   r.texture(surfaces.normals), frame.lightBits);
                  });
}

core::Expected<void> SdfPass::march(PassContext& ctx, const RenderWorld& world, const SdfSettings& settings, bool gbuffer,
                                    bool reflectionSurfaces, const gl::Framebuffer& target) {
    static constexpr std::string_view kFiles[] = {"fullscreen.vert", "sdf_march.frag"};
    std::vector<std::string> d = defines(gbuffer);
    if (reflectionSurfaces) d.emplace_back("SSR_SURFACE");
    auto program = ctx.shaders.program(kFiles, d);
    if (!program) return std::unexpected(program.error());
    if (!gbuffer) gl::clearColorUint(target, 0, 0u);
    if (!empty_.name()) empty_ = gl::VertexArray::createEmpty();
    gl::applyState({gl::DepthTest::Greater, true, gl::Cull::None, gl::Blend::Off, false});
    if (gbuffer) gl::setFramebufferSrgb(true);
    const gl::Program& p = **program;
    p.use();
    p.set(0, marchUniform(world, settings, ctx.targets.height));
    p.set(1, vec4(float(ctx.targets.width), float(ctx.targets.height), settings.maxDistance, 0.0f));
    empty_.bind();
    gl::drawFullscreenTriangle();
    if (gbuffer) gl::setFramebufferSrgb(false);
    return {};
}

core::Expected<void> SdfPass::shade(PassContext& ctx, const RenderWorld& world, const SdfSettings& settings,
                                    const gl::Texture2D& depth, const gl::Texture2D& ids, const gl::Texture2D& normals,
                                    std::uint32_t lightBits) {
    std::vector<std::string> d = defines(false);
    appendLightKindDefines(lightBits, d);
    if (ctx.environment) d.emplace_back("HAS_IBL");
    if (ctx.environment && ctx.irradianceCube) d.emplace_back("HAS_IRRADIANCE_CUBE");
    if (ctx.clustered) d.emplace_back("CLUSTERED");
    if (ctx.shadowMask) d.emplace_back("HAS_SHADOW_MASK");
    if (ctx.sdfShadows) d.emplace_back("HAS_SDF_SHADOWS");
    if (ctx.debugView == DebugView::Lambert) d.emplace_back("DEBUG_LAMBERT");
    if (ctx.reflections) d.emplace_back(ctx.reflectionsThisFrame ? "SSR_SPLIT" : "HAS_SSR");
    static constexpr std::string_view kFiles[] = {"fullscreen.vert", "sdf_shade.frag"};
    auto program = ctx.shaders.program(kFiles, d);
    if (!program) return std::unexpected(program.error());
    gl::applyState({gl::DepthTest::Off, false, gl::Cull::None, gl::Blend::Off, false});
    const gl::Program& p = **program;
    p.use();
    p.set(0, marchUniform(world, settings, ctx.targets.height));
    gl::bindTexture(unit::SceneDepth, depth);
    gl::bindTexture(unit::SdfIds, ids);
    gl::bindTexture(unit::SdfNormals, normals);
    empty_.bind();
    gl::drawFullscreenTriangle();
    return {};
}

}  // namespace facet::render
