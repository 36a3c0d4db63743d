#include <algorithm>

#include <facet/render/GpuLayouts.hpp>
#include <facet/render/internal/GpuAssets.hpp>
#include "TemporalPass.hpp"

namespace facet::render {

namespace {
float radicalInverse(std::uint32_t i, std::uint32_t base) {
    float inverse = 1.0f / float(base), f = inverse, result = 0.0f;
    for (; i > 0; i /= base, f *= inverse) result += f * float(i % base);
    return result;
}

// The Halton (2, 3) point i of the sequence (i >= 1), each coordinate in [0, 1).
vec2 halton(std::uint32_t i) { return vec2(radicalInverse(i, 2), radicalInverse(i, 3)); }

// Records `matrix` as `entity`'s world matrix this frame; the previous frame's when it differed, else null.
using Matrices = std::unordered_map<std::uint64_t, mat4>;
const mat4* recordMatrix(Matrices& now, const Matrices& previous, std::uint64_t entity, const mat4& matrix) {
    now[entity] = matrix;
    const auto it = previous.find(entity);
    return it != previous.end() && it->second != matrix ? &it->second : nullptr;
}
}  // namespace

bool TemporalPass::wanted(const RenderWorld& world, const RendererSettings& settings) {
    using AA = RendererSettings::AntiAliasing;
    return settings.debugView == DebugView::None &&
           (settings.antiAliasing == AA::Taa || (settings.antiAliasing == AA::Camera && world.camera.taa));
}

void TemporalPass::invalidate() {
    valid_ = false;
    accumulated_ = 0;
    sequenceIndex_ = 0;
    previousModels_.clear();
    previousRoots_.clear();
}

mat4 TemporalPass::beginFrame(const RenderWorld& world, const RendererSettings& settings, int width, int height, bool cut) {
    if (cut || width != width_ || height != height_) invalidate();
    width_ = width;
    height_ = height;
    const std::uint32_t length = std::uint32_t(std::clamp(settings.taa.sequenceLength, 1, 1 << 16));
    // Halton points from index 1 (index 0 is the pixel's corner), centred on the pixel.
    const vec2 jitter = length == 1 ? vec2(0.0f) : halton(sequenceIndex_ % length + 1) - 0.5f;
    ++sequenceIndex_;

    // An off-centre projection: ndc.x = -P00 x / z - P20, so P20 -= 2 jx / width moves the image by jx pixels.
    mat4 p = world.camera.projection;
    p[2][0] -= 2.0f * jitter.x / float(width);
    p[2][1] -= 2.0f * jitter.y / float(height);
    return p;
}

void TemporalPass::declare(graph::FrameGraph& graph, Frame& frame) {
    const RenderWorld& world = frame.world;
    const int w = frame.ctx.targets.width, h = frame.ctx.targets.height;
    // This frame's render space -> the previous frame's (unjittered) clip space.
    const mat4 reproject = previousViewProjection_ * glm::translate(mat4(1.0f), world.origin - previousOrigin_);
    // The history is pre-exposed with the previous frame's exposure (taken now: the state moves on below).
    const float exposureRatio = previousExposure_ > 0.0f ? frame.exposure / previousExposure_ : 1.0f;
    // Meshes whose matrix changed since the previous frame, by entity.
    moving_.clear();
    models_.clear();
    const mat4 toRender = glm::translate(mat4(1.0f), -world.origin);
    for (std::size_t i = 0; i < world.draws.size(); ++i) {
        const std::uint64_t entity = world.draws.entity[i];
        if (entity == 0) continue;
        mat4 worldMatrix = world.draws.model[i];
        worldMatrix[3] += vec4(world.origin, 0.0f);
        const mat4* previous = recordMatrix(models_, previousModels_, entity, worldMatrix);
        if (valid_ && previous) moving_.push_back({i, toRender * *previous});
    }
    // SDF roots whose matrix changed, by entity: this frame's render space -> world -> the root's local space ->
    // the previous frame's placement -> this frame's render space.
    movingRoots_.clear();
    roots_.clear();
    const mat4 fromRender = glm::translate(mat4(1.0f), world.origin);
    for (std::size_t i = 0; i < world.sdf.rootEntities.size() && i < world.sdf.rootWorld.size(); ++i) {
        const mat4* previous = recordMatrix(roots_, previousRoots_, world.sdf.rootEntities[i], world.sdf.rootWorld[i]);
        if (valid_ && previous) movingRoots_.push_back({std::uint32_t(i), toRender * *previous * glm::inverse(world.sdf.rootWorld[i]) * fromRender});
    }
    const SdfSurfaces* sdfSurfaces = graph.blackboard().find<SdfSurfaces>();
    if (!sdfSurfaces) movingRoots_.clear();
    const std::vector<std::string> sdfDefines = sdfSurfaces ? sdfSurfaces->defines : std::vector<std::string>{};
    const std::string write = std::to_string(parity_), read = std::to_string(parity_ ^ 1u);
    const graph::TextureId history = graph.persistentTexture("taa history " + read, {w, h, gl::Format::Rgba16F});
    const graph::TextureId historyDepth = graph.persistentTexture("taa depth " + read, {w, h, gl::Format::R32F});
    const graph::TextureId next = graph.persistentTexture("taa history " + write, {w, h, gl::Format::Rgba16F});
    const graph::TextureId nextDepth = graph.persistentTexture("taa depth " + write, {w, h, gl::Format::R32F});
    struct Handles {
        graph::TextureId motion, current, depth, resolved, output;
        bool clearMotion = false;
    };
    auto handles = std::make_shared<Handles>();
    if (!moving_.empty()) {
        graph.addPass("taa motion",
                      [&, handles](graph::PassBuilder& b) {
                          auto t = graph.blackboard().get<SceneTargets>();
                          handles->motion = b.writeColor(b.createTexture("taa motion", {w, h, gl::Format::Rgba16F}));
                          t.depth = b.writeDepth(b.read(t.depth));  // tested against, not written
                          graph.blackboard().put(t);
                      },
                      [this, &frame, reproject](const graph::PassResources& r) -> core::Expected<void> {
                          gl::clearColor(*r.framebuffer(), 0, vec4(0.0f));  // alpha 0: the camera's motion
                          return drawMotion(frame, reproject);
                      });
    }
    if (!movingRoots_.empty()) {
        // The SDF surfaces' motion, over the meshes' (or a cleared target): the depth is read, not attached.
        graph.addPass("taa sdf motion",
                      [&, handles](graph::PassBuilder& b) {
                          const auto& t = graph.blackboard().get<SceneTargets>();
                          handles->depth = b.read(t.depth);
                          const bool first = !handles->motion;
                          handles->motion = b.writeColor(first ? b.createTexture("taa motion", {w, h, gl::Format::Rgba16F}) : b.read(handles->motion));
                          handles->clearMotion = first;
                      },
                      [this, &frame, reproject, handles, sdfDefines](const graph::PassResources& r) -> core::Expected<void> {
                          if (handles->clearMotion) gl::clearColor(*r.framebuffer(), 0, vec4(0.0f));
                          return drawSdfMotion(frame, reproject, sdfDefines, r.texture(handles->depth));
                      });
    }
    graph.addPass("taa resolve",
                  [&, handles, history, historyDepth, next, nextDepth](graph::PassBuilder& b) {
                      const auto& t = graph.blackboard().get<SceneTargets>();
                      handles->current = b.read(t.hdr);
                      handles->depth = b.read(t.depth);
                      if (handles->motion) b.read(handles->motion);
                      b.read(history);
                      b.read(historyDepth);
                      handles->resolved = b.writeColor(next);
                      graph.markOutput(handles->resolved);
                      graph.markOutput(b.writeColor(nextDepth));
                  },
                  [this, &frame, handles, history, historyDepth, reproject, exposureRatio](const graph::PassResources& r) {
                      return resolve(frame, r, handles->current, handles->depth, handles->motion, history, historyDepth, reproject,
                                     exposureRatio);
                  });
    graph.addPass("taa output",
                  [&, handles](graph::PassBuilder& b) {
                      auto t = graph.blackboard().get<SceneTargets>();
                      b.read(handles->resolved);
                      t.hdr = b.write(t.hdr);
                      graph.blackboard().put(t);
                      handles->output = t.hdr;
                  },
                  [handles](const graph::PassResources& r) -> core::Expected<void> {
                      gl::copyTexture(r.texture(handles->resolved), r.texture(handles->output));
                      return {};
                  });
    // The state the next frame reprojects into.
    previousViewProjection_ = world.camera.projection * world.camera.view;
    previousOrigin_ = world.origin;
    previousExposure_ = frame.exposure;
    std::swap(previousModels_, models_);
    std::swap(previousRoots_, roots_);
    parity_ ^= 1u;
}

core::Expected<void> TemporalPass::drawMotion(const Frame& frame, const mat4& reproject) {
    static constexpr std::string_view kFiles[] = {"taa/motion.vert", "taa/motion.frag"};
    auto program = frame.ctx.shaders.program(kFiles, {});
    if (!program) return std::unexpected(program.error());
    gl::applyState({gl::DepthTest::GreaterEqual, false, gl::Cull::None, gl::Blend::Off, false});
    const gl::Program& p = **program;
    p.use();
    p.set(2, reproject);
    p.set(3, frame.world.camera.projection * frame.world.camera.view);
    for (const Moving& m : moving_) {
        const GpuMesh* mesh = frame.ctx.gpu.mesh(frame.world.draws.mesh[m.draw], frame.ctx.assets);
        if (!mesh) continue;
        p.set(0, frame.world.draws.model[m.draw]);
        p.set(1, m.previous);
        mesh->vertexArray.bind();
        gl::drawIndexed(mesh->indexCount);
    }
    return {};
}

core::Expected<void> TemporalPass::drawSdfMotion(const Frame& frame, const mat4& reproject, const std::vector<std::string>& defines,
                                                const gl::Texture2D& depth) {
    static constexpr std::string_view kFiles[] = {"fullscreen.vert", "taa/sdf_motion.frag"};
    auto program = frame.ctx.shaders.program(kFiles, defines);
    if (!program) return std::unexpected(program.error());
    if (!empty_.name()) empty_ = gl::VertexArray::createEmpty();
    gl::applyState({gl::DepthTest::Off, false, gl::Cull::None, gl::Blend::Off, false});
    const gl::Program& p = **program;
    p.use();
    p.set(0, reproject);
    p.set(1, frame.world.camera.projection * frame.world.camera.view);
    // Half a pixel's angle at the image centre: how far off the surface a depth-reconstructed point may lie.
    p.set(4, vec4(1.0f / (frame.world.camera.projection[1][1] * float(frame.ctx.targets.height)), 0.0f, 0.0f, 0.0f));
    gl::bindTexture(unit::SceneDepth, depth);
    empty_.bind();
    for (const MovingRoot& m : movingRoots_) {
        p.set(2, m.toPrevious);
        p.set(3, float(m.root));
        gl::drawFullscreenTriangle();
    }
    return {};
}

core::Expected<void> TemporalPass::resolve(const Frame& frame, const graph::PassResources& r, graph::TextureId current, graph::TextureId depth,
                                           graph::TextureId motion, graph::TextureId history, graph::TextureId historyDepth,
                                           const mat4& reproject, float exposureRatio) {
    static constexpr std::string_view kFiles[] = {"fullscreen.vert", "taa/resolve.frag"};
    auto program = frame.ctx.shaders.program(kFiles, {});
    if (!program) return std::unexpected(program.error());
    const TaaSettings& s = frame.settings.taa;
    const bool historyValid = valid_ && !r.isNew(history);
    gl::applyState({});
    const gl::Program& p = **program;
    p.use();
    p.set(0, reproject);
    p.set(1, vec4(std::clamp(s.blend, 0.0f, 1.0f), exposureRatio, historyValid ? 1.0f : 0.0f, std::max(s.varianceGamma, 0.0f)));
    p.set(2, vec4(float(historyValid ? accumulated_ : 0u), motion ? 1.0f : 0.0f, std::max(s.disocclusionThreshold, 0.0f), std::max(s.clipFloor, 0.0f)));
    p.set(3, frame.world.camera.projection * frame.world.camera.view);
    gl::bindTexture(unit::TaaCurrent, r.texture(current));
    gl::bindTexture(unit::SceneDepth, r.texture(depth));
    if (motion) gl::bindTexture(unit::TaaMotion, r.texture(motion));
    gl::bindTexture(unit::TaaHistory, r.texture(history));
    gl::bindTexture(unit::TaaHistoryDepth, r.texture(historyDepth));
    if (!empty_.name()) empty_ = gl::VertexArray::createEmpty();
    empty_.bind();
    gl::drawFullscreenTriangle();
    accumulated_ = historyValid ? std::min(accumulated_ + 1u, 1u << 20) : 1u;
    valid_ = true;
    return {};
}

}  // namespace facet::render
