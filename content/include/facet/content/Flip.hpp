#pragma once
// FLIP, the perceptual difference of an image against a reference as a person flipping between the two sees it:
// LDR-FLIP (Andersson, Nilsson, Akenine-Moller, Oskarsson, Astrom and Fairchild 2020, "FLIP: A Difference
// Evaluator for Alternating Images", HPG) on display-encoded images, and HDR-FLIP (Andersson, Nilsson, Shirley and
// Akenine-Moller 2021, "Visualizing Errors in Rendered High Dynamic Range Images", Eurographics short papers) on
// linear radiance: the largest LDR-FLIP over the exposures a viewer could pick, from the reference's brightest
// pixel to its median. Written here from the papers; per-pixel values in [0, 1] (0: indistinguishable).
#include <cstdint>
#include <vector>

#include <facet/content/Image.hpp>

namespace facet::content {

// A 0.7 m wide 3840-pixel monitor seen from 0.7 m: the papers' default observer.
inline constexpr double kFlipPixelsPerDegree = 0.7 * 3840.0 / 0.7 * 3.14159265358979323846 / 180.0;

struct FlipMap {
    int width = 0, height = 0;
    std::vector<float> error;  // per pixel, top row first
    // Mean, and the value below which 99% of the pixels lie, over the pixels `mask` keeps (all without one).
    double mean(const std::vector<std::uint8_t>* mask = nullptr) const;
    double percentile(double fraction, const std::vector<std::uint8_t>* mask = nullptr) const;
};

// LDR-FLIP of `test` against `reference`, both sRGB-encoded display values (RGB in [0, 1]; alpha ignored) of the
// same size.
FlipMap ldrFlip(const ImageRgbaF& test, const ImageRgbaF& reference, double pixelsPerDegree = kFlipPixelsPerDegree);

// HDR-FLIP's exposure range from the reference (linear radiance): stops where the tone curve (the ACES fit of
// Narkowicz 2016, as the paper) maps the brightest pixel's luminance to 0.85 (start) and the median's (stop),
// in count = max(2, ceil(stop - start)) evenly spaced exposures. All 0 for a black reference.
struct FlipExposures {
    double start = 0.0, stop = 0.0;
    int count = 0;
};
FlipExposures hdrFlipExposures(const ImageRgbaF& reference);

// HDR-FLIP of linear radiance images of the same size: per pixel the largest LDR-FLIP over the exposures.
FlipMap hdrFlip(const ImageRgbaF& test, const ImageRgbaF& reference, double pixelsPerDegree = kFlipPixelsPerDegree,
                FlipExposures* used = nullptr);

// The ACES fit with the paper's 0.6 pre-scale folded in: (k0 x^2 + k1 x) / (k3 x^2 + k4 x + k5), clamped to [0, 1].
double flipToneCurve(double x);

}  // namespace facet::content
