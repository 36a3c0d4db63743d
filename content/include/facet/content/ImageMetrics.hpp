#pragma once
// The error of an image against a reference, in the metrics Facet's speed-against-error figures use (`facet
// compare`). Both images hold linear radiance (EXR/HDR as `facet render -o X.exr` writes them).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <facet/content/Image.hpp>
#include <facet/core/Error.hpp>

namespace facet::content {

// The floor of relative MSE's denominator, r^2 + floor (radiance in nits): bounded on black pixels.
inline constexpr double kRelativeMseFloor = 0.01;

struct ImageError {
    // Relative mean squared error over pixels and RGB channels, (t - r)^2 / (r^2 + 0.01) (Rousselle, Knaus and
    // Zwicker 2011, "Adaptive sampling and reconstruction using greedy error minimization", sec. 6): scale-free
    // on bright pixels, bounded on black ones.
    double relativeMse = 0.0;
    // |L(t) - L(r)| / max(L(r), floor) per pixel, Rec. 709 luminance; floor = 1e-3 of the reference's mean
    // luminance, so that black pixels of the reference do not divide by zero: mean and 99th percentile.
    double meanRelativeLuminance = 0.0;
    double p99RelativeLuminance = 0.0;
    double rmse = 0.0;  // absolute, over pixels and RGB
    std::size_t pixels = 0;
};

// Fails naming `testName`/`referenceName` when the sizes differ or a pixel is not finite. With `mask` (one byte
// per pixel, top row first), only pixels whose byte is non-zero count; a mask that leaves none is an error.
core::Expected<ImageError> compareImages(const ImageRgbaF& test, const ImageRgbaF& reference, const std::string& testName = "test",
                                         const std::string& referenceName = "reference", const std::vector<std::uint8_t>* mask = nullptr);

// The per-pixel form of a metric: relative luminance error, or relative squared error (mean over RGB). An image
// of another size gives zeros.
enum class ErrorMetric { RelativeLuminance, RelativeSquared };
std::vector<float> perPixelError(ErrorMetric metric, const ImageRgbaF& test, const ImageRgbaF& reference);

// Per-pixel values as a false-colour image: black (0) through blue, green and yellow to red at `fullScale` and
// above; non-finite values read red.
ImageRgba8 falseColour(const std::vector<float>& values, int width, int height, double fullScale);
// The relative luminance error so (0.1: 10% reads red).
ImageRgba8 falseColourDifference(const ImageRgbaF& test, const ImageRgbaF& reference, double fullScale = 0.1);

}  // namespace facet::content
