#pragma once
// Automatic exposure (docs/architecture.md, "Automatic exposure"): a camera with autoExposure meters the lit HDR
// frame instead of using its aperture, shutter and ISO. A compute pass bins every pixel's log2 luminance into a
// histogram over [minLog2Luminance, maxLog2Luminance] (each bin also sums where in the bin its pixels fall, so
// the mean is exact to 1/256 of a bin); the renderer reads it back and takes the mean log2 luminance of the
// pixels between the camera's low and high percentiles (ignoring the darkest and brightest tails), optionally
// centre-weighted, as the scene's average luminance L. The target EV100 is the reflected-light meter's
//   EV100 = log2(L S / K),  S = 100, K = 12.5   (Lagarde and de Rousiers 2014, "Moving Frostbite to PBR", sec. 5.1)
// minus the camera's exposureCompensation, and the exposure moves towards it at the camera's adaptation speeds
// (EV per second, one towards brighter scenes and one towards darker). With autoExposure off the camera's
// physical exposure holds, shifted by the same compensation. These functions are the metering's CPU half, which
// the renderer runs on the GPU histogram and the tests run on a CPU one.
#include <cstdint>
#include <optional>
#include <vector>

#include <facet/content/Image.hpp>

namespace facet::render {

struct AutoExposureSettings {
    // On: a camera with autoExposure meters; off: every camera keeps its physical exposure (no pass, no buffer).
    bool enabled = true;
    // log2 of the luminance range the histogram covers (nits): 2^-24 .. 2^40, wide enough that a scene lit
    // 1e-6x to 1e6x as bright as daylight meters inside it; out-of-range pixels land in the end bins.
    float minLog2Luminance = -24.0f;
    float maxLog2Luminance = 40.0f;
    int bins = 128;  // at most 256: half an EV per bin over the default range
    // The range the metered EV100 is clamped to.
    float minEv100 = -20.0f;
    float maxEv100 = 40.0f;
    // Frames between binning a histogram and metering it: 1 reads the previous frame's (two buffers in turn, so
    // the read-back never waits for the frame just submitted); 0 reads this frame's at its end, waiting for the
    // GPU. Priming frames always read their own.
    int readBackLatency = 1;
};

// The histogram of a frame's log2 luminance: per bin the (weighted) pixel count and the sum of each pixel's
// position within the bin in 1/256ths (weighted), so that the mean inside a bin is known.
struct LuminanceHistogram {
    float minLog2 = -24.0f, maxLog2 = 40.0f;
    std::vector<std::uint32_t> counts, offsets;
};

// The centre weighting: a pixel's weight is 4 in the middle third of the frame (both axes), 2 in the ring around
// it out to two thirds, 1 outside; uniform weighting gives every pixel 1.
std::uint32_t meteringWeight(int x, int y, int width, int height, bool centreWeighted);

// The same histogram as the GPU pass of `radiance` (linear nits, rgb luminance by Rec. 709); pixels of zero or
// non-finite luminance carry no information and are not counted.
LuminanceHistogram luminanceHistogram(const content::ImageRgbaF& radiance, float minLog2, float maxLog2, int bins, bool centreWeighted);

// The mean log2 luminance of the weighted pixels between the `low` and `high` fractions of the histogram's total
// weight (bins straddling a bound count in part); nullopt for an empty histogram.
std::optional<double> meteredLog2Luminance(const LuminanceHistogram& histogram, float low, float high);

// The reflected-light meter's EV100 for an average luminance of 2^log2Luminance nits.
float ev100FromLog2Luminance(double log2Luminance);

// One step of adaptation from `current` towards `target` (EV100) over `seconds`: at most toBright EV per second
// up (a brighter scene) and toDark down; a speed <= 0 or infinite jumps at once, no time changes nothing.
float adaptEv100(float current, float target, float seconds, float toBright, float toDark);

}  // namespace facet::render
