#pragma once
// DepthOfFieldPass: the thin lens's blur on the lit HDR frame, by gathering. Declared only for a camera with a
// lens (RenderCamera::lensRadius > 0) and depth of field on; a pinhole frame has no such pass and is unchanged.
#include "Frame.hpp"

namespace facet::render {

// The circle of confusion of the thin lens the reference tracer models (render/reference/src/CameraRays.hpp):
// a point at view depth z blurs into a disk of radius lensRadius |1 / focus - 1 / z| / tan(fov / 2) in NDC,
// times height / 2 in pixels (the field of view holds at the focus distance). Signed: > 0 behind the focus
// plane, < 0 in front. `scale` is lensRadius / tan(fov / 2) * height / 2.
struct CircleOfConfusion {
    float scale = 0.0f;
    float inverseFocus = 0.0f;
    float radius(float viewDepth) const { return scale * (inverseFocus - 1.0f / viewDepth); }
    static CircleOfConfusion of(const RenderCamera& camera, int height);
};

class DepthOfFieldPass {
public:
    void declare(graph::FrameGraph& graph, Frame& frame);

private:
    core::Expected<void> execute(const Frame& frame, const gl::Texture2D& source, const gl::Texture2D& depth);
    gl::VertexArray empty_;
};

}  // namespace facet::render
