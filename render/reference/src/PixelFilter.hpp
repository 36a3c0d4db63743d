#pragma once
// Where in the image a camera sample lands: the pixel filter, applied by filter importance sampling (Ernst,
// Stamminger and Greiner 2006): each pixel's samples are drawn with the filter's density around its centre and
// weighted equally, so the mean is the filtered image without a weighted splat.
#include <array>
#include <cmath>

#include <facet/reference/PathTracer.hpp>

#include "Frames.hpp"

namespace facet::reference {

class PixelFilterSampler {
public:
    explicit PixelFilterSampler(PixelFilter filter) : filter_(filter) {
        if (filter_ != PixelFilter::BlackmanHarris) return;
        // The 4-term Blackman-Harris window (Harris 1978, "On the use of windows for harmonic analysis with the
        // discrete Fourier transform", table 1: a0..a3 = 0.35875, 0.48829, 0.14128, 0.01168) over 4 pixels,
        // tabulated as a CDF for inverse sampling in each axis (it is separable).
        double sum = 0.0;
        cdf_[0] = 0.0;
        for (std::size_t i = 0; i < kBins; ++i) {
            const double t = (double(i) + 0.5) / double(kBins);
            sum += 0.35875 - 0.48829 * std::cos(2.0 * kPi * t) + 0.14128 * std::cos(4.0 * kPi * t) - 0.01168 * std::cos(6.0 * kPi * t);
            cdf_[i + 1] = sum;
        }
        for (double& c : cdf_) c /= sum;
    }
    // Offset from the pixel's centre, in pixels, for a uniform u in [0, 1).
    double offset(double u) const {
        if (filter_ == PixelFilter::Box) return u - 0.5;
        std::size_t lo = 0, hi = kBins;
        while (hi - lo > 1) {
            const std::size_t mid = (lo + hi) / 2;
            (cdf_[mid] <= u ? lo : hi) = mid;
        }
        const double f = (u - cdf_[lo]) / std::max(cdf_[lo + 1] - cdf_[lo], 1e-300);
        return (double(lo) + f) / double(kBins) * kWidth - 0.5 * kWidth;
    }

private:
    static constexpr std::size_t kBins = 1024;
    static constexpr double kWidth = 4.0;  // pixels
    PixelFilter filter_;
    std::array<double, kBins + 1> cdf_{};
};

}  // namespace facet::reference
