#pragma once
// BloomPass: the glare of bright light, energy-conserving (shaders/bloom/): a chain of 13-tap downsamples of the
// lit HDR frame from half resolution down (a Karis average on the first against fireflies), summed back up with
// tent filters and weighted to the eye's glare spread (BloomSettings::spread; with a full-resolution near field
// for the eight pixels around each), and blended onto the frame as frame (1 - s) + bloom s with the camera's bloom strength s. Declared
// only for a camera with bloom > 0 and RendererSettings::bloom.enabled; otherwise the frame is unchanged and
// nothing is allocated.
#include <facet/render/GlareSpread.hpp>

#include "Frame.hpp"

namespace facet::render {

class BloomPass {
public:
    static bool wanted(const RenderWorld& world, const RendererSettings& settings);
    void declare(graph::FrameGraph& graph, Frame& frame);

private:
    // nearField: the full-resolution near field's target (BloomSpread::Eye), null for the flat spread.
    core::Expected<void> downAndUp(const Frame& frame, const gl::Texture2D& hdr, const gl::Texture2D& down, const gl::Texture2D& up,
                                   const gl::Texture2D* nearField);
    core::Expected<void> composite(const Frame& frame, const gl::Texture2D& up, const gl::Texture2D* nearField);
    gl::VertexArray empty_;
    EyeGlareWeights eye_;    // the eye's weights for eyeAngle_ (radians a pixel) and eye_.levels.size() levels
    double eyeAngle_ = -1.0;
};

}  // namespace facet::render
