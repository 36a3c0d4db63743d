#include <algorithm>
#include <cmath>

#include <facet/render/GpuLayouts.hpp>
#include "BlurPyramid.hpp"
#include "DepthOfFieldPass.hpp"

namespace facet::render {

void DepthOfFieldPass::declare(graph::FrameGraph& graph, Frame& frame) {
    if (frame.settings.dofMode == RendererSettings::DepthOfFieldMode::Pyramid) {
        declarePyramid(graph, frame);
        return;
    }
    if (frame.settings.dofHalfResolution) {
        declareHalfResolution(graph, frame);
        return;
    }
    // The lit frame is copied aside, then gathered from the copy back into the HDR target, which tonemapping and
    // readHdr() read as before.
    // The handles each pass's setup makes, for its execution.
    struct Handles {
        graph::TextureId lit, copy, depth;
    };
    auto h = std::make_shared<Handles>();
    graph.addPass("dof copy",
                  [&, h](graph::PassBuilder& b) {
                      h->lit = b.read(graph.blackboard().get<SceneTargets>().hdr);
                      h->copy = b.write(b.createTexture("dof source", {frame.ctx.targets.width, frame.ctx.targets.height, gl::Format::Rgba16F}));
                  },
                  [h](const graph::PassResources& r) -> core::Expected<void> {
                      gl::copyTexture(r.texture(h->lit), r.texture(h->copy));
                      return {};
                  });
    graph.addPass("dof gather",
                  [&, h](graph::PassBuilder& b) {
                      auto t = graph.blackboard().get<SceneTargets>();
                      b.read(h->copy);
                      h->depth = b.read(t.depth);
                      t.hdr = b.writeColor(t.hdr);
                      graph.blackboard().put(t);
                  },
                  [this, &frame, h](const graph::PassResources& r) { return execute(frame, r.texture(h->copy), r.texture(h->depth)); });
}

void DepthOfFieldPass::declarePyramid(graph::FrameGraph& graph, Frame& frame) {
    // The lit frame is copied into level 0 of a mip chain deep enough for the largest circle (level log2(r)) and
    // blurred down it, then read back into the HDR target.
    struct Handles {
        graph::TextureId lit, pyramid, depth;
    };
    auto h = std::make_shared<Handles>();
    const int w = frame.ctx.targets.width, height = frame.ctx.targets.height;
    const float maxRadius = std::max(1.0f, frame.settings.dofMaxRadius * float(height));
    const int levels = pyramidLevelCount(w, height, int(std::ceil(std::log2(maxRadius))) + 1);
    graph.addPass("dof pyramid",
                  [&, h](graph::PassBuilder& b) {
                      h->lit = b.read(graph.blackboard().get<SceneTargets>().hdr);
                      h->pyramid = b.write(b.createTexture("dof pyramid", {w, height, gl::Format::Rgba16F, levels}));
                  },
                  [&frame, h](const graph::PassResources& r) -> core::Expected<void> {
                      gl::copyTexture(r.texture(h->lit), r.texture(h->pyramid));
                      return buildBlurPyramid(frame.ctx.shaders, r.texture(h->pyramid));
                  });
    graph.addPass("dof blend",
                  [&, h](graph::PassBuilder& b) {
                      auto t = graph.blackboard().get<SceneTargets>();
                      b.read(h->pyramid);
                      h->depth = b.read(t.depth);
                      t.hdr = b.writeColor(t.hdr);
                      graph.blackboard().put(t);
                  },
                  [this, &frame, h](const graph::PassResources& r) { return execute(frame, r.texture(h->pyramid), r.texture(h->depth)); });
}

void DepthOfFieldPass::declareHalfResolution(graph::FrameGraph& graph, Frame& frame) {
    // The lit frame and its depth go down to half resolution (colour averaged, depth the nearest), the gather
    // runs there into separate near and far fields, and the upsample blends them over the sharp frame in place.
    struct Handles {
        graph::TextureId lit, depth, colour, halfDepth, nearField, farField;
    };
    auto h = std::make_shared<Handles>();
    const int w = (frame.ctx.targets.width + 1) / 2, height = (frame.ctx.targets.height + 1) / 2;
    graph.addPass("dof downsample",
                  [&, h](graph::PassBuilder& b) {
                      const auto& t = graph.blackboard().get<SceneTargets>();
                      h->lit = b.read(t.hdr);
                      h->depth = b.read(t.depth);
                      h->colour = b.writeColor(b.createTexture("dof half colour", {w, height, gl::Format::Rgba16F}));
                      h->halfDepth = b.writeColor(b.createTexture("dof half depth", {w, height, gl::Format::R32F}));
                  },
                  [this, &frame, h](const graph::PassResources& r) -> core::Expected<void> {
                      static constexpr std::string_view kFiles[] = {"fullscreen.vert", "dof_downsample.frag"};
                      auto program = frame.ctx.shaders.program(kFiles, {});
                      if (!program) return std::unexpected(program.error());
                      gl::applyState({});
                      (*program)->use();
                      gl::bindTexture(unit::DofColor, r.texture(h->lit));
                      gl::bindTexture(unit::SceneDepth, r.texture(h->depth));
                      drawFullscreen();
                      return {};
                  });
    graph.addPass("dof gather",
                  [&, h](graph::PassBuilder& b) {
                      b.read(h->colour);
                      b.read(h->halfDepth);
                      h->nearField = b.writeColor(b.createTexture("dof near field", {w, height, gl::Format::Rgba16F}));
                      h->farField = b.writeColor(b.createTexture("dof far field", {w, height, gl::Format::Rgba16F}));
                  },
                  [this, &frame, h](const graph::PassResources& r) { return execute(frame, r.texture(h->colour), r.texture(h->halfDepth), 0.5f); });
    graph.addPass("dof upsample",
                  [&, h](graph::PassBuilder& b) {
                      auto t = graph.blackboard().get<SceneTargets>();
                      b.read(h->nearField);
                      b.read(h->farField);
                      b.read(h->halfDepth);
                      h->depth = b.read(t.depth);
                      t.hdr = b.writeColor(b.read(t.hdr));  // blended over: the sharp pixels stay
                      graph.blackboard().put(t);
                  },
                  [this, &frame, h](const graph::PassResources& r) -> core::Expected<void> {
                      static constexpr std::string_view kFiles[] = {"fullscreen.vert", "dof_upsample.frag"};
                      auto program = frame.ctx.shaders.program(kFiles, {});
                      if (!program) return std::unexpected(program.error());
                      const int fullHeight = frame.ctx.targets.height;
                      const CircleOfConfusion coc = CircleOfConfusion::of(frame.world.camera, fullHeight);
                      gl::applyState({.blend = gl::Blend::Alpha});
                      (*program)->use();
                      (*program)->set(0, vec4(coc.scale, coc.inverseFocus, frame.world.camera.nearPlane,
                                              std::max(1.0f, frame.settings.dofMaxRadius * float(fullHeight))));
                      gl::bindTexture(unit::DofNear, r.texture(h->nearField));
                      gl::bindTexture(unit::DofFar, r.texture(h->farField));
                      gl::bindTexture(unit::DofHalfDepth, r.texture(h->halfDepth));
                      gl::bindTexture(unit::SceneDepth, r.texture(h->depth));
                      drawFullscreen();
                      return {};
                  });
}

void DepthOfFieldPass::drawFullscreen() {
    if (!empty_.name()) empty_ = gl::VertexArray::createEmpty();
    empty_.bind();
    gl::drawFullscreenTriangle();
}

core::Expected<void> DepthOfFieldPass::execute(const Frame& frame, const gl::Texture2D& source, const gl::Texture2D& depth, float scale) {
    const bool pyramid = frame.settings.dofMode == RendererSettings::DepthOfFieldMode::Pyramid;
    static constexpr std::string_view kGather[] = {"fullscreen.vert", "dof_gather.frag"};
    static constexpr std::string_view kPyramid[] = {"fullscreen.vert", "dof_pyramid.frag"};
    static const std::vector<std::string> kHalf = {"DOF_HALF"};
    auto program = frame.ctx.shaders.program(pyramid ? std::span(kPyramid) : std::span(kGather), scale < 1.0f ? kHalf : std::vector<std::string>{});
    if (!program) return std::unexpected(program.error());
    // Radii in the pixels of the target gathered from (half resolution: half as many).
    const int height = frame.ctx.targets.height;
    CircleOfConfusion coc = CircleOfConfusion::of(frame.world.camera, height);
    coc.scale *= scale;
    const float maxRadius = std::max(1.0f, frame.settings.dofMaxRadius * float(height)) * scale;
    gl::applyState({});
    (*program)->use();
    (*program)->set(0, vec4(coc.scale, coc.inverseFocus, frame.world.camera.nearPlane, maxRadius));
    if (!pyramid) (*program)->set(1, std::clamp(frame.settings.dofSamples, 1, 1024));
    gl::bindTexture(unit::DofColor, source);
    gl::bindTexture(unit::SceneDepth, depth);
    drawFullscreen();
    return {};
}

}  // namespace facet::render
