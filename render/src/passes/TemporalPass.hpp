#pragma once
// TemporalPass: temporal anti-aliasing (TaaSettings, docs/architecture.md "Temporal anti-aliasing") for a camera
// with antiAliasing taa. Declared only then; otherwise no jitter, pass, target or history exists.
//   beginFrame, before the frame's uniforms: this frame's Halton (2, 3) jitter and the jittered projection that
//     every rasterised and marched pass then uses (frame.glsl's surfacePoint, the sky and the SDF march follow
//     it); a cut or a size change drops the history;
//   declare, once the lit frame is complete (after transparent surfaces): `taa motion` (only when meshes moved:
//     their previous frame's screen positions), `taa sdf motion` (only when SDF roots moved: their surface
//     pixels, found from the depth by the root's distance, moved with the root), `taa resolve` (history in,
//     history out, ping-pong between two persistent targets with the depth beside) and `taa output` (the
//     resolved frame into the HDR target).
// The history holds resolved, unjittered frames: later passes (SSR's history, depth of field, bloom, metering)
// read it as the frame.
#include <cstdint>
#include <unordered_map>

#include "Frame.hpp"

namespace facet::render {

class TemporalPass {
public:
    static bool wanted(const RenderWorld& world, const RendererSettings& settings);
    // True when this frame would start from no history (the first, a resize, a cut, the first after frames
    // without TAA): Renderer::render then warms it up with TaaSettings::warmupFrames of the same world.
    bool needsWarmup(const RenderWorld& world, int width, int height) const {
        return !valid_ || world.cameraCut || width != width_ || height != height_;
    }
    void invalidate();
    // This frame's jitter (pixels, in [-0.5, 0.5)) applied to the world camera's projection.
    // `cut`: drop the history first (the world's cameraCut, once per Renderer::render).
    mat4 beginFrame(const RenderWorld& world, const RendererSettings& settings, int width, int height, bool cut);
    void declare(graph::FrameGraph& graph, Frame& frame);

private:
    struct Moving {
        std::size_t draw;
        mat4 previous;  // the previous frame's matrix in this frame's render space
    };
    // An SDF root that moved: its index and this frame's render space -> the same points where the previous
    // frame's matrix had them, still in this frame's render space.
    struct MovingRoot {
        std::uint32_t root;
        mat4 toPrevious;
    };
    core::Expected<void> drawMotion(const Frame& frame, const mat4& reproject);
    core::Expected<void> drawSdfMotion(const Frame& frame, const mat4& reproject, const std::vector<std::string>& defines,
                                       const gl::Texture2D& depth);
    core::Expected<void> resolve(const Frame& frame, const graph::PassResources& r, graph::TextureId current, graph::TextureId depth,
                                 graph::TextureId motion, graph::TextureId history, graph::TextureId historyDepth, const mat4& reproject,
                                 float exposureRatio);
    bool valid_ = false;
    int width_ = 0, height_ = 0;
    std::uint32_t sequenceIndex_ = 0;  // frames since the TAA was last set up (jitter index)
    std::uint32_t accumulated_ = 0;    // frames in the history
    std::uint32_t parity_ = 0;         // which of the two persistent histories this frame writes
    mat4 previousViewProjection_{1.0f};  // unjittered, of the previous frame's render space
    vec3 previousOrigin_{0.0f};
    float previousExposure_ = 1.0f;
    std::unordered_map<std::uint64_t, mat4> previousModels_, models_;  // world space, by entity
    std::unordered_map<std::uint64_t, mat4> previousRoots_, roots_;    // SDF roots' world matrices, by entity
    std::vector<Moving> moving_;
    std::vector<MovingRoot> movingRoots_;
    gl::VertexArray empty_;
};

}  // namespace facet::render
