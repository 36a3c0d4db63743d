#include "ImageCompare.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace facet::test {
namespace {
// Whether every channel of actual's pixel (x, y) lies within the range of expected's 3x3 neighbourhood of it,
// widened by `slack` (0..255).
bool neighbourhoodHolds(const content::ImageRgba8& actual, const content::ImageRgba8& expected, int x, int y, int slack) {
    const std::size_t at = (std::size_t(y) * std::size_t(actual.width) + std::size_t(x)) * 4;
    for (int c = 0; c < 4; ++c) {
        int lo = 255, hi = 0;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const int nx = x + dx, ny = y + dy;
                if (nx < 0 || ny < 0 || nx >= expected.width || ny >= expected.height) continue;
                const int v = expected.pixels[(std::size_t(ny) * std::size_t(expected.width) + std::size_t(nx)) * 4 + std::size_t(c)];
                lo = std::min(lo, v);
                hi = std::max(hi, v);
            }
        const int v = actual.pixels[at + std::size_t(c)];
        if (v < lo - slack || v > hi + slack) return false;
    }
    return true;
}
}  // namespace

CompareResult compareImages(const content::ImageRgba8& actual, const content::ImageRgba8& expected,
                            const CompareTolerance& tolerance) {
    CompareResult r;
    if (actual.width != expected.width || actual.height != expected.height ||
        actual.pixels.size() != expected.pixels.size()) {
        r.message = "size " + std::to_string(actual.width) + "x" + std::to_string(actual.height) + " differs from golden " +
                    std::to_string(expected.width) + "x" + std::to_string(expected.height);
        return r;
    }
    // Thresholds in 8-bit steps; a difference equal to the threshold passes.
    const int threshold = int(tolerance.channelThreshold * 255.0 + 1e-6);
    int worst = 0, worstUnexplained = 0;
    for (int y = 0; y < actual.height; ++y)
        for (int x = 0; x < actual.width; ++x) {
            const std::size_t at = (std::size_t(y) * std::size_t(actual.width) + std::size_t(x)) * 4;
            int error = 0;
            for (std::size_t c = 0; c < 4; ++c)
                error = std::max(error, std::abs(int(actual.pixels[at + c]) - int(expected.pixels[at + c])));
            worst = std::max(worst, error);
            if (error <= threshold) continue;
            ++r.failingPixels;
            if (!neighbourhoodHolds(actual, expected, x, y, threshold)) {
                ++r.unexplainedPixels;
                worstUnexplained = std::max(worstUnexplained, error);
            }
        }
    r.failingPercent = 100.0 * double(r.failingPixels) / double(std::size_t(actual.width) * std::size_t(actual.height));
    r.maxError = worst / 255.0;
    r.maxUnexplainedError = worstUnexplained / 255.0;
    r.match = r.failingPercent <= tolerance.maxFailingPercent && worstUnexplained <= int(tolerance.maxChannelError * 255.0 + 1e-6);
    char text[320];
    std::snprintf(text, sizeof text,
                  "%zu pixels (%.3f%%) differ by more than %d/255 (allowed %.3f%%); max error %d/255; %zu of them not "
                  "explained by a moved edge, max error %d/255 (allowed %.0f/255)",
                  r.failingPixels, r.failingPercent, threshold, tolerance.maxFailingPercent, worst, r.unexplainedPixels,
                  worstUnexplained, tolerance.maxChannelError * 255.0);
    r.message = text;
    return r;
}

void writeDiffImage(const content::ImageRgba8& actual, const content::ImageRgba8& expected,
                    const std::filesystem::path& path) {
    content::ImageRgba8 diff{actual.width, actual.height, std::vector<std::uint8_t>(actual.pixels.size())};
    for (std::size_t i = 0; i < actual.pixels.size() && i < expected.pixels.size(); ++i)
        diff.pixels[i] = (i % 4 == 3) ? 255
                                      : std::uint8_t(std::min(255, 8 * std::abs(int(actual.pixels[i]) - int(expected.pixels[i]))));
    (void)content::writeImage(path, diff);
}

}  // namespace facet::test
