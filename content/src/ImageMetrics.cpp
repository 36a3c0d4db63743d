#include <algorithm>
#include <cmath>
#include <vector>

#include <facet/content/ImageMetrics.hpp>

namespace facet::content {
namespace {

// Rec. 709 / sRGB primaries' luminance weights (ITU-R BT.709-6, item 3.3).
double luminance(const float* p) { return 0.2126 * double(p[0]) + 0.7152 * double(p[1]) + 0.0722 * double(p[2]); }

double luminanceFloor(const ImageRgbaF& reference) {
    double sum = 0.0;
    const std::size_t n = std::size_t(reference.width) * std::size_t(reference.height);
    for (std::size_t i = 0; i < n; ++i) sum += luminance(&reference.pixels[4 * i]);
    const double mean = n ? sum / double(n) : 0.0;
    return std::max(1e-3 * mean, 1e-12);
}

double relativeLuminanceError(const float* t, const float* r, double floor) {
    return std::abs(luminance(t) - luminance(r)) / std::max(luminance(r), floor);
}

}  // namespace

core::Expected<ImageError> compareImages(const ImageRgbaF& test, const ImageRgbaF& reference, const std::string& testName,
                                         const std::string& referenceName, const std::vector<std::uint8_t>* mask) {
    if (test.width != reference.width || test.height != reference.height)
        return core::fail(testName, "size",
                          std::to_string(test.width) + "x" + std::to_string(test.height) + " against " + referenceName + "'s " +
                              std::to_string(reference.width) + "x" + std::to_string(reference.height));
    std::size_t n = std::size_t(test.width) * std::size_t(test.height);
    if (n == 0) return core::fail(testName, "size", "empty image");
    if (mask && mask->size() != n) return core::fail(testName, "mask", "expected one value per pixel");
    for (const auto* image : {&test, &reference})
        for (std::size_t i = 0; i < n * 4; ++i)
            if (!std::isfinite(image->pixels[i]))
                return core::fail(image == &test ? testName : referenceName,
                                  "pixel " + std::to_string((i / 4) % std::size_t(test.width)) + "," + std::to_string((i / 4) / std::size_t(test.width)),
                                  "not finite");
    ImageError e;
    const double floor = luminanceFloor(reference);
    std::vector<double> relative;
    relative.reserve(n);
    double relMse = 0.0, squared = 0.0, relSum = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        if (mask && !(*mask)[i]) continue;
        const float* t = &test.pixels[4 * i];
        const float* r = &reference.pixels[4 * i];
        for (int c = 0; c < 3; ++c) {
            const double d = double(t[c]) - double(r[c]);
            squared += d * d;
            relMse += d * d / (double(r[c]) * double(r[c]) + kRelativeMseFloor);
        }
        relative.push_back(relativeLuminanceError(t, r, floor));
        relSum += relative.back();
    }
    n = relative.size();
    if (n == 0) return core::fail(testName, "mask", "no pixel is inside the mask");
    e.pixels = n;
    e.relativeMse = relMse / double(3 * n);
    e.rmse = std::sqrt(squared / double(3 * n));
    e.meanRelativeLuminance = relSum / double(n);
    // The 99th percentile as the order statistic at rank ceil(0.99 n) (nearest-rank definition).
    const std::size_t rank = std::min(n - 1, std::size_t(std::ceil(0.99 * double(n))) - 1);
    std::nth_element(relative.begin(), relative.begin() + std::ptrdiff_t(rank), relative.end());
    e.p99RelativeLuminance = relative[rank];
    return e;
}

std::vector<float> perPixelError(ErrorMetric metric, const ImageRgbaF& test, const ImageRgbaF& reference) {
    const std::size_t n = std::size_t(reference.width) * std::size_t(reference.height);
    std::vector<float> out(n, 0.0f);
    if (test.width != reference.width || test.height != reference.height) return out;
    const double floor = luminanceFloor(reference);
    for (std::size_t i = 0; i < n; ++i) {
        const float* t = &test.pixels[4 * i];
        const float* r = &reference.pixels[4 * i];
        if (metric == ErrorMetric::RelativeLuminance) {
            out[i] = float(relativeLuminanceError(t, r, floor));
        } else {
            double sum = 0.0;
            for (int c = 0; c < 3; ++c) {
                const double d = double(t[c]) - double(r[c]);
                sum += d * d / (double(r[c]) * double(r[c]) + kRelativeMseFloor);
            }
            out[i] = float(sum / 3.0);
        }
    }
    return out;
}

ImageRgba8 falseColourDifference(const ImageRgbaF& test, const ImageRgbaF& reference, double fullScale) {
    return falseColour(perPixelError(ErrorMetric::RelativeLuminance, test, reference), reference.width, reference.height, fullScale);
}

ImageRgba8 falseColour(const std::vector<float>& values, int width, int height, double fullScale) {
    ImageRgba8 out{width, height, {}};
    const std::size_t n = std::size_t(width) * std::size_t(height);
    out.pixels.assign(n * 4, 255);
    if (values.size() != n) return out;
    // A ramp through black, blue, green, yellow and red, equally spaced in the error.
    static constexpr double kRamp[5][3] = {{0, 0, 0}, {0, 0, 1}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}};
    for (std::size_t i = 0; i < n; ++i) {
        double x = double(values[i]) / std::max(fullScale, 1e-12);
        if (!std::isfinite(x)) x = 1.0;
        const double s = std::clamp(x, 0.0, 1.0) * 4.0;
        const int k = std::min(int(s), 3);
        const double f = s - double(k);
        for (int c = 0; c < 3; ++c)
            out.pixels[4 * i + std::size_t(c)] = std::uint8_t(std::lround(255.0 * (kRamp[k][c] * (1.0 - f) + kRamp[k + 1][c] * f)));
    }
    return out;
}

}  // namespace facet::content
