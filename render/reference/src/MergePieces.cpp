// mergeReferenceImages (facet/reference/PathTracer.hpp): pieces of one reference render pooled pixel by pixel.
#include <algorithm>
#include <cmath>

#include <facet/reference/PathTracer.hpp>

namespace facet::reference {

core::Expected<ReferenceImage> mergeReferenceImages(std::span<const ReferenceImage> pieces) {
    if (pieces.empty()) return core::fail("", "pieces", "nothing to merge");
    const int w = pieces[0].radiance.width, h = pieces[0].radiance.height;
    for (std::size_t k = 0; k < pieces.size(); ++k)
        if (pieces[k].radiance.width != w || pieces[k].radiance.height != h || pieces[k].standardError.width != w ||
            pieces[k].standardError.height != h)
            return core::fail("", "piece " + std::to_string(k), "size differs from the first piece's " + std::to_string(w) + "x" + std::to_string(h));
    ReferenceImage out;
    const std::size_t pixels = std::size_t(w) * std::size_t(h);
    out.radiance = {w, h, std::vector<float>(pixels * 4, 0.0f)};
    out.standardError = {w, h, std::vector<float>(pixels * 4, 0.0f)};
    double mostSamples = 0.0;
    for (std::size_t i = 0; i < pixels; ++i) {
        // A pixel only one piece sampled (a tile) is that piece's, verbatim: tiles merge bit for bit.
        const ReferenceImage* only = nullptr;
        int contributing = 0;
        for (const ReferenceImage& p : pieces)
            if (p.standardError.pixels[4 * i + 3] > 0.0f) {
                only = &p;
                ++contributing;
            }
        if (contributing == 1) {
            for (std::size_t c = 0; c < 4; ++c) {
                out.radiance.pixels[4 * i + c] = only->radiance.pixels[4 * i + c];
                out.standardError.pixels[4 * i + c] = only->standardError.pixels[4 * i + c];
            }
            mostSamples = std::max(mostSamples, double(only->standardError.pixels[4 * i + 3]));
            continue;
        }
        // Per channel: the pooled sum and sum of squares, rebuilt from each piece's mean, standard error and count
        // (var = se^2 n, sum of squares = var (n - 1) + n mean^2).
        double total = 0.0;
        glm::dvec3 sum(0.0), squares(0.0);
        for (const ReferenceImage& p : pieces) {
            const double n = p.standardError.pixels[4 * i + 3];
            if (n <= 0.0) continue;
            total += n;
            for (int c = 0; c < 3; ++c) {
                const double mean = p.radiance.pixels[4 * i + std::size_t(c)], se = p.standardError.pixels[4 * i + std::size_t(c)];
                sum[c] += mean * n;
                squares[c] += se * se * n * (n - 1.0) + n * mean * mean;
            }
        }
        if (total <= 0.0) continue;
        for (int c = 0; c < 3; ++c) {
            const double mean = sum[c] / total;
            const double variance = total > 1.0 ? std::max(0.0, (squares[c] - total * mean * mean) / (total - 1.0)) : 0.0;
            out.radiance.pixels[4 * i + std::size_t(c)] = float(mean);
            out.standardError.pixels[4 * i + std::size_t(c)] = float(std::sqrt(variance / total));
        }
        out.radiance.pixels[4 * i + 3] = 1.0f;
        out.standardError.pixels[4 * i + 3] = float(total);
        mostSamples = std::max(mostSamples, total);
    }
    out.samplesPerPixel = int(mostSamples);
    for (const ReferenceImage& p : pieces) {
        out.seconds += p.seconds;
        out.rays += p.rays;
    }
    return out;
}

}  // namespace facet::reference
