#pragma once
// AutoExposurePass: automatic exposure (render/AutoExposure.hpp) for a camera with autoExposure. Declared only
// then: `exposure histogram` bins the lit HDR frame (after depth of field and bloom, the image the viewer sees)
// into one of two storage buffers in turn; after the frame the renderer calls update(), which reads back the
// previous frame's (AutoExposureSettings::readBackLatency 1; 0: this frame's), meters it and moves the exposure
// towards the metered one at the camera's adaptation speeds. The exposure a frame is shaded with (pre-exposure)
// is the one adapted after the previous frame; a renderer with no metering yet (the first frame,
// or after frames without automatic exposure) renders priming frames that set it directly (Renderer::render).
#include <facet/render/AutoExposure.hpp>

#include "Frame.hpp"

namespace facet::render {

class AutoExposurePass {
public:
    static bool wanted(const RenderWorld& world, const RendererSettings& settings);
    // The exposure to shade this frame with: the adapted one with the camera's compensation, or the camera's own.
    float frameExposure(const RenderWorld& world, const RendererSettings& settings) const;
    bool metered() const { return valid_; }
    void invalidate() {
        valid_ = false;
        for (Slot& slot : slots_) slot.pending = false;
    }
    void declare(graph::FrameGraph& graph, Frame& frame);
    // After a frame that declared the pass: the histogram read back and metered, the EV100 moved towards it over
    // the world's deltaSeconds (or set to it when `prime`). Returns the change in EV100 (0 without a metering).
    // A frame that saw nothing (every pixel black) brightens by 16 EV when priming, so that a scene far darker
    // than the camera expects is found.
    float update(const RenderWorld& world, const RendererSettings& settings, bool prime);
    const LuminanceHistogram& histogram() const { return histogram_; }
    float ev100() const { return ev100_; }

private:
    core::Expected<void> execute(const Frame& frame, const gl::Texture2D& hdr);
    // A histogram buffer and what its frame was: binned and not yet metered, shaded with that exposure.
    struct Slot {
        gl::Buffer buffer;
        bool pending = false;
        float shadedExposure = 1.0f;
    };
    Slot slots_[2];
    unsigned current_ = 0;  // the slot this frame bins into
    LuminanceHistogram histogram_;
    bool valid_ = false;
    float ev100_ = 0.0f;  // metered and adapted, before the camera's compensation
};

}  // namespace facet::render
