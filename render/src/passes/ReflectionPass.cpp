#include <algorithm>
#include <cmath>

#include <facet/render/GpuLayouts.hpp>
#include "BlurPyramid.hpp"
#include "ReflectionPass.hpp"

namespace facet::render {

namespace {
// The hierarchical-Z pyramid's top cells are 2^6 = 64 pixels wide: a ray in empty space crosses a 320-pixel
// screen in a handful of steps, and more levels would pad the base further for little gain.
constexpr int kMaxHiZLevels = 7;

std::uint32_t groups(int size) { return std::uint32_t((size + 7) / 8); }
}  // namespace

bool ReflectionPass::wanted(const RenderWorld& world, const RendererSettings& settings) {
    return settings.reflections.enabled && world.camera.reflections && settings.debugView == DebugView::None &&
           (world.draws.size() > 0 || !world.sdf.empty());
}

void writeReflectionSplit(graph::FrameGraph& graph, graph::PassBuilder& b, int width, int height, bool create) {
    graph::Blackboard& board = graph.blackboard();
    ReflectionSplit split;
    if (create) {
        split.specularAlbedo = b.createTexture("ssr specular albedo", {width, height, gl::Format::Rgba16F});
        split.environmentSpecular = b.createTexture("ssr environment specular", {width, height, gl::Format::Rgba16F});
    } else {
        split = board.get<ReflectionSplit>();
        b.read(split.specularAlbedo);
        b.read(split.environmentSpecular);
    }
    split.specularAlbedo = b.writeColor(split.specularAlbedo);
    split.environmentSpecular = b.writeColor(split.environmentSpecular);
    board.put(split);
}

void ReflectionPass::declareTrace(graph::FrameGraph& graph, Frame& frame) {
    const int w = frame.ctx.targets.width, h = frame.ctx.targets.height;
    const int colourLevels = pyramidLevelCount(w, h, frame.settings.reflections.pyramidLevels);
    historyId_ = graph.persistentTexture("ssr history", {w, h, gl::Format::Rgba16F, colourLevels});
    declareHiZAndTrace(graph, frame, historyId_, false);
}

void ReflectionPass::declareThisFrame(graph::FrameGraph& graph, Frame& frame) {
    // This frame's lit opaque colour (before the sky and transparent surfaces) into a transient pyramid, the rays
    // read from it unreprojected, and the composite swaps each pixel's environment specular light for them.
    const int w = frame.ctx.targets.width, h = frame.ctx.targets.height;
    const int colourLevels = pyramidLevelCount(w, h, frame.settings.reflections.pyramidLevels);
    struct Colour {
        graph::TextureId hdr, pyramid;
    };
    auto colour = std::make_shared<Colour>();
    graph.addPass("ssr colour",
                  [&, colour](graph::PassBuilder& b) {
                      colour->hdr = b.read(graph.blackboard().get<SceneTargets>().hdr);
                      colour->pyramid = b.write(b.createTexture("ssr colour", {w, h, gl::Format::Rgba16F, colourLevels}));
                  },
                  [&frame, colour](const graph::PassResources& r) -> core::Expected<void> {
                      gl::copyTexture(r.texture(colour->hdr), r.texture(colour->pyramid));
                      return buildBlurPyramid(frame.ctx.shaders, r.texture(colour->pyramid));
                  });
    declareHiZAndTrace(graph, frame, colour->pyramid, true);
    struct Handles {
        graph::TextureId reflections, specularAlbedo, environmentSpecular;
    };
    auto handles = std::make_shared<Handles>();
    graph.addPass("ssr composite",
                  [&, handles](graph::PassBuilder& b) {
                      graph::Blackboard& board = graph.blackboard();
                      const ReflectionSplit& split = board.get<ReflectionSplit>();
                      handles->reflections = b.read(board.get<Reflections>().texture);
                      handles->specularAlbedo = b.read(split.specularAlbedo);
                      handles->environmentSpecular = b.read(split.environmentSpecular);
                      auto t = board.get<SceneTargets>();
                      t.hdr = b.writeColor(b.read(t.hdr));
                      board.put(t);
                  },
                  [this, &frame, handles](const graph::PassResources& r) -> core::Expected<void> {
                      static constexpr std::string_view kFiles[] = {"fullscreen.vert", "ssr/composite.frag"};
                      auto program = frame.ctx.shaders.program(kFiles, {});
                      if (!program) return std::unexpected(program.error());
                      gl::applyState({.blend = gl::Blend::Additive});
                      (*program)->use();
                      gl::bindTexture(unit::Reflections, r.texture(handles->reflections));
                      gl::bindTexture(unit::SsrSpecularAlbedo, r.texture(handles->specularAlbedo));
                      gl::bindTexture(unit::SsrEnvironmentSpecular, r.texture(handles->environmentSpecular));
                      drawFullscreen();
                      return {};
                  });
}

void ReflectionPass::declareHiZAndTrace(graph::FrameGraph& graph, Frame& frame, graph::TextureId colour, bool thisFrame) {
    const int w = frame.ctx.targets.width, h = frame.ctx.targets.height;
    const int hizLevels = pyramidLevelCount(w, h, kMaxHiZLevels);
    const int pad = 1 << (hizLevels - 1);  // level 0 padded so that every level halves exactly (hiz.comp)
    struct Handles {
        graph::TextureId depth, hiz, surface, history;
    };
    auto handles = std::make_shared<Handles>();
    graph.addPass("ssr hi-z",
                  [&, handles](graph::PassBuilder& b) {
                      handles->depth = b.read(graph.blackboard().get<SceneTargets>().depth);
                      handles->hiz = b.write(b.createTexture("ssr hi-z", {(w + pad - 1) / pad * pad, (h + pad - 1) / pad * pad,
                                                                          gl::Format::R32F, hizLevels}));
                  },
                  [this, &frame, handles](const graph::PassResources& r) {
                      return buildHiZ(frame, r.texture(handles->depth), r.texture(handles->hiz));
                  });
    graph.addPass("ssr trace",
                  [&, handles](graph::PassBuilder& b) {
                      graph::Blackboard& board = graph.blackboard();
                      b.read(handles->hiz);
                      if (frame.setup.deferred) {
                          const GBuffer& g = board.get<GBuffer>();
                          b.read(g.normal);
                          handles->surface = b.read(g.material);
                      } else {
                          handles->surface = b.read(board.get<ReflectionSurfaces>().surface);
                      }
                      handles->history = b.read(colour);
                      const int shift = frame.settings.reflections.halfResolution ? 1 : 0;
                      board.put(Reflections{b.writeColor(b.createTexture(
                          "ssr reflections", {(w + shift) >> shift, (h + shift) >> shift, gl::Format::Rgba16F}))});
                  },
                  [this, &frame, &graph, handles, thisFrame](const graph::PassResources& r) {
                      if (frame.setup.deferred) gl::bindTexture(unit::GBufferNormal, r.texture(graph.blackboard().get<GBuffer>().normal));
                      return trace(frame, r, handles->hiz, handles->surface, handles->history, thisFrame);
                  });
    if (!frame.settings.reflections.resolve) return;
    auto traced = std::make_shared<graph::TextureId>();
    graph.addPass("ssr resolve",
                  [&, handles, traced](graph::PassBuilder& b) {
                      graph::Blackboard& board = graph.blackboard();
                      b.read(handles->hiz);
                      b.read(handles->surface);
                      if (frame.setup.deferred) b.read(board.get<GBuffer>().normal);
                      *traced = b.read(board.get<Reflections>().texture);
                      board.put(Reflections{b.writeColor(b.createTexture("ssr resolved", {w, h, gl::Format::Rgba16F}))});
                  },
                  [this, &frame, &graph, handles, traced](const graph::PassResources& r) -> core::Expected<void> {
                      static constexpr std::string_view kFiles[] = {"fullscreen.vert", "ssr/resolve.frag"};
                      std::vector<std::string> defines;
                      if (frame.setup.deferred) defines.emplace_back("SSR_GBUFFER");
                      auto program = frame.ctx.shaders.program(kFiles, defines);
                      if (!program) return std::unexpected(program.error());
                      const ReflectionSettings& s = frame.settings.reflections;
                      gl::applyState({});
                      (*program)->use();
                      (*program)->set(0, vec4(float(frame.ctx.targets.width), float(frame.ctx.targets.height), 0.0f, 0.0f));
                      (*program)->set(4, s.halfResolution ? 1 : 0);
                      (*program)->set(5, s.jitter ? 1 : 0);
                      gl::bindTexture(unit::SsrHiZ, r.texture(handles->hiz));
                      if (frame.setup.deferred) gl::bindTexture(unit::GBufferNormal, r.texture(graph.blackboard().get<GBuffer>().normal));
                      gl::bindTexture(frame.setup.deferred ? unit::GBufferMaterial : unit::SsrSurface, r.texture(handles->surface));
                      gl::bindTexture(unit::SsrTraced, r.texture(*traced));
                      drawFullscreen();
                      return {};
                  });
}

void ReflectionPass::declareHistory(graph::FrameGraph& graph, Frame& frame) {
    struct Handles {
        graph::TextureId hdr, history;
    };
    auto handles = std::make_shared<Handles>();
    graph.addPass("ssr history",
                  [&, handles](graph::PassBuilder& b) {
                      handles->hdr = b.read(graph.blackboard().get<SceneTargets>().hdr);
                      handles->history = b.write(historyId_);
                  },
                  [this, &frame, handles](const graph::PassResources& r) {
                      return capture(frame, r.texture(handles->hdr), r.texture(handles->history));
                  });
    graph.markOutput(handles->history);  // read by the next frame
}

core::Expected<void> ReflectionPass::buildHiZ(const Frame& frame, const gl::Texture2D& depth, const gl::Texture2D& hiz) {
    static constexpr std::string_view kFiles[] = {"ssr/hiz.comp"};
    static const std::vector<std::string> kFromDepth = {"HIZ_FROM_DEPTH"};
    auto fromDepth = frame.ctx.shaders.program(kFiles, kFromDepth);
    if (!fromDepth) return std::unexpected(fromDepth.error());
    auto reduce = frame.ctx.shaders.program(kFiles, {});
    if (!reduce) return std::unexpected(reduce.error());
    (*fromDepth)->use();
    gl::bindTexture(unit::SceneDepth, depth);
    gl::bindImage(unit::PyramidOutput, hiz, 0, gl::ImageAccess::Write);
    gl::dispatchCompute(groups(hiz.width()), groups(hiz.height()), 1);
    gl::imageBarrier();
    (*reduce)->use();
    for (int level = 1, w = hiz.width() / 2, h = hiz.height() / 2; level < hiz.levels(); ++level, w /= 2, h /= 2) {
        gl::bindImage(unit::PyramidFiner, hiz, level - 1, gl::ImageAccess::Read);
        gl::bindImage(unit::PyramidOutput, hiz, level, gl::ImageAccess::Write);
        gl::dispatchCompute(groups(w), groups(h), 1);
        gl::imageBarrier();
    }
    return {};
}

core::Expected<void> ReflectionPass::trace(const Frame& frame, const graph::PassResources& r, graph::TextureId hiz, graph::TextureId surface,
                                           graph::TextureId history, bool thisFrame) {
    static constexpr std::string_view kFiles[] = {"fullscreen.vert", "ssr/trace.frag"};
    std::vector<std::string> defines;
    if (frame.setup.deferred) defines.emplace_back("SSR_GBUFFER");
    auto program = frame.ctx.shaders.program(kFiles, defines);
    if (!program) return std::unexpected(program.error());
    const ReflectionSettings& s = frame.settings.reflections;
    const RenderCamera& camera = frame.world.camera;
    const int w = frame.ctx.targets.width, h = frame.ctx.targets.height;
    const gl::Texture2D& historyTexture = r.texture(history);
    // Current render space -> the colour source's clip space (the previous frame's: back to world by this
    // frame's origin, into the previous render space by its own; this frame's: its own view-projection).
    const bool valid = thisFrame || (!r.isNew(history) && !needsHistory(w, h));
    const mat4 reproject = thisFrame ? frame.projection * camera.view
                                     : history_.viewProjection * glm::translate(mat4(1.0f), frame.world.origin - history_.origin);
    const float exposureRatio = thisFrame ? 1.0f : history_.exposure > 0.0f ? frame.exposure / history_.exposure : 0.0f;
    gl::applyState({});
    const gl::Program& p = **program;
    p.use();
    p.set(0, reproject);
    p.set(1, vec4(float(std::clamp(s.maxSteps, 1, 4096)), std::max(s.thickness, 0.0f), std::clamp(s.roughnessCutoff, 0.0f, 1.0f),
                  std::max(s.maxDistance, 0.0f)));
    p.set(2, vec4(std::clamp(s.edgeFade, 0.0f, 0.5f), float(historyTexture.levels() - 1), exposureRatio, valid ? 1.0f : 0.0f));
    p.set(3, vec4(float(w), float(h), float(r.texture(hiz).levels() - 1), 0.0f));
    p.set(4, s.halfResolution ? 1 : 0);
    p.set(5, s.jitter ? 1 : 0);
    gl::bindTexture(unit::SsrHiZ, r.texture(hiz));
    gl::bindTexture(frame.setup.deferred ? unit::GBufferMaterial : unit::SsrSurface, r.texture(surface));
    gl::bindTexture(unit::SsrHistory, historyTexture);
    drawFullscreen();
    return {};
}

void ReflectionPass::drawFullscreen() {
    if (!empty_.name()) empty_ = gl::VertexArray::createEmpty();
    empty_.bind();
    gl::drawFullscreenTriangle();
}

core::Expected<void> ReflectionPass::capture(const Frame& frame, const gl::Texture2D& hdr, const gl::Texture2D& history) {
    gl::copyTexture(hdr, history);
    if (auto blurred = buildBlurPyramid(frame.ctx.shaders, history); !blurred) return blurred;
    const RenderCamera& camera = frame.world.camera;
    history_ = {true, history.width(), history.height(), camera.projection * camera.view, frame.world.origin, frame.exposure};
    return {};
}

}  // namespace facet::render
