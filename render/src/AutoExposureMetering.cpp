#include <algorithm>
#include <cmath>

#include <facet/render/AutoExposure.hpp>

namespace facet::render {

std::uint32_t meteringWeight(int x, int y, int width, int height, bool centreWeighted) {
    if (!centreWeighted) return 1;
    // Distance from the centre in units of the half extent, the larger of the two axes (square rings).
    const double dx = std::abs((x + 0.5) / width - 0.5) * 2.0, dy = std::abs((y + 0.5) / height - 0.5) * 2.0;
    const double r = std::max(dx, dy);
    return r < 1.0 / 3.0 ? 4u : r < 2.0 / 3.0 ? 2u : 1u;
}

LuminanceHistogram luminanceHistogram(const content::ImageRgbaF& radiance, float minLog2, float maxLog2, int bins, bool centreWeighted) {
    LuminanceHistogram h{minLog2, maxLog2, std::vector<std::uint32_t>(std::size_t(bins), 0u), std::vector<std::uint32_t>(std::size_t(bins), 0u)};
    const float scale = float(bins) / (maxLog2 - minLog2);
    for (int y = 0; y < radiance.height; ++y)
        for (int x = 0; x < radiance.width; ++x) {
            const std::size_t i = 4 * (std::size_t(y) * std::size_t(radiance.width) + std::size_t(x));
            const float l = 0.2126f * radiance.pixels[i] + 0.7152f * radiance.pixels[i + 1] + 0.0722f * radiance.pixels[i + 2];
            if (!(l > 0.0f) || !std::isfinite(l)) continue;
            // As exposure_histogram.comp: the bin position, clamped into the range, whole bins and 1/256ths.
            const float t = std::clamp((std::log2(l) - minLog2) * scale, 0.0f, float(bins) - 1.0f / 256.0f);
            const int bin = int(t);
            const std::uint32_t w = meteringWeight(x, y, radiance.width, radiance.height, centreWeighted);
            h.counts[std::size_t(bin)] += w;
            h.offsets[std::size_t(bin)] += w * std::uint32_t((t - float(bin)) * 256.0f);
        }
    return h;
}

std::optional<double> meteredLog2Luminance(const LuminanceHistogram& histogram, float low, float high) {
    double total = 0.0;
    for (std::uint32_t c : histogram.counts) total += c;
    if (!(total > 0.0)) return std::nullopt;
    low = std::clamp(low, 0.0f, 1.0f);
    high = std::clamp(high, low, 1.0f);
    const double from = total * double(low), to = std::max(total * double(high), from + 1e-9);
    const double width = double(histogram.maxLog2 - histogram.minLog2) / double(histogram.counts.size());
    double below = 0.0, weight = 0.0, sum = 0.0;
    for (std::size_t b = 0; b < histogram.counts.size(); ++b) {
        const double c = histogram.counts[b];
        if (c <= 0.0) continue;
        // The part of this bin's weight inside [from, to], at the bin's mean position.
        const double inside = std::max(0.0, std::min(below + c, to) - std::max(below, from));
        below += c;
        if (inside <= 0.0) continue;
        const double mean = double(histogram.minLog2) + (double(b) + (double(histogram.offsets[b]) / c + 0.5) / 256.0) * width;
        sum += mean * inside;
        weight += inside;
    }
    return weight > 0.0 ? std::optional<double>(sum / weight) : std::nullopt;
}

float ev100FromLog2Luminance(double log2Luminance) { return float(log2Luminance + std::log2(100.0 / 12.5)); }

float adaptEv100(float current, float target, float seconds, float toBright, float toDark) {
    const float delta = target - current;
    const float speed = delta > 0.0f ? toBright : toDark;
    if (!(seconds > 0.0f)) return current;
    if (!(speed > 0.0f) || !std::isfinite(speed)) return target;
    const float step = speed * seconds;
    return current + std::clamp(delta, -step, step);
}

}  // namespace facet::render
