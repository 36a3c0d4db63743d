#include <algorithm>
#include <cmath>
#include <numbers>

#include <facet/render/GlareSpread.hpp>

namespace facet::render {

namespace {
constexpr double kDegrees = 180.0 / std::numbers::pi;
}

double radiansPerPixel(double verticalFov, int height) { return 2.0 * std::tan(0.5 * verticalFov) / double(std::max(height, 1)); }

double cieGlareSpread(double thetaDegrees, const EyeGlare& eye) {
    if (thetaDegrees > 100.0 || thetaDegrees < 0.1) return 0.0;
    const double t = thetaDegrees;
    const double ageFactor = 1.0 + std::pow(eye.age / 62.5, 4.0);
    return 10.0 / (t * t * t) + (5.0 / (t * t) + 0.1 * eye.pigment / t) * ageFactor + 0.0025 * eye.pigment;
}

double glareShare(double theta0Degrees, double theta1Degrees, const EyeGlare& eye) {
    theta0Degrees = std::max(theta0Degrees, 1e-6);
    theta1Degrees = std::min(theta1Degrees, 100.0);
    if (!(theta1Degrees > theta0Degrees)) return 0.0;
    // Midpoint rule in log(theta): the spread falls as theta^-3, so equal steps in log space keep every step's
    // share comparable (256 steps: within 1e-5 of a 4096-step sum).
    constexpr int kSteps = 256;
    const double l0 = std::log(theta0Degrees), step = (std::log(theta1Degrees) - l0) / kSteps;
    double share = 0.0;
    for (int i = 0; i < kSteps; ++i) {
        const double t = std::exp(l0 + (i + 0.5) * step);
        share += cieGlareSpread(t, eye) * 2.0 * std::numbers::pi * std::sin(t / kDegrees) * (t * step / kDegrees);
    }
    return share;
}

double glarePixelShare(int dx, int dy, double radiansPerPixel, const EyeGlare& eye) {
    const double degreesPerPixel = radiansPerPixel * kDegrees, pixelSolidAngle = radiansPerPixel * radiansPerPixel;
    if (std::hypot(double(dx), double(dy)) > 4.0) return cieGlareSpread(std::hypot(double(dx), double(dy)) * degreesPerPixel, eye) * pixelSolidAngle;
    constexpr int kSub = 8;
    double sum = 0.0;
    for (int sy = 0; sy < kSub; ++sy)
        for (int sx = 0; sx < kSub; ++sx)
            sum += cieGlareSpread(std::hypot(dx + (sx + 0.5) / kSub - 0.5, dy + (sy + 0.5) / kSub - 0.5) * degreesPerPixel, eye);
    return sum * pixelSolidAngle / (kSub * kSub);
}

double bloomLevelInnerRadius(int level) { return std::ldexp(1.0, level + 1); }

namespace {
// How chain level k spreads what it is given over the bands of pixels (measured one level at a time, a point
// source at 160x90, the other weights 0): level 0 puts 0.378 into the near field's band (0.5-2 px), 0.579 into
// its own (2-4 px) and 0.043 into the next; a level k >= 1 puts 0.013, 0.057, 0.201 into the three bands inside
// its own (2^(k+1)..2^(k+2) px), 0.467 into its own and 0.260 into the next (levels 2 and 3 agreed within 0.01).
// Band 0 is the near field's, band k + 1 level k's.
double levelSpread(int level, int band) {
    if (level == 0) return band == 0 ? 0.378 : band == 1 ? 0.579 : band == 2 ? 0.043 : 0.0;
    static constexpr double kSpread[] = {0.013, 0.057, 0.201, 0.467, 0.260};  // bands level - 2 .. level + 2
    double s = 0.0;
    for (int o = 0; o < 5; ++o)
        if (std::max(level + 1 + o - 3, 0) == band) s += kSpread[o];  // what falls inside the near band stays there
    return s;
}
}  // namespace

EyeGlareWeights eyeGlareWeights(double radiansPerPixel, int levels, const EyeGlare& eye) {
    const double degreesPerPixel = radiansPerPixel * kDegrees;
    const double edge = glarePixelShare(1, 0, radiansPerPixel, eye), corner = glarePixelShare(1, 1, radiansPerPixel, eye);
    levels = std::max(levels, 0);
    // The eye's share per band: the near field's eight pixels, then each level's band.
    std::vector<double> target(std::size_t(levels) + 1, 0.0);
    target[0] = 4.0 * (edge + corner);
    double share = target[0];
    for (int k = 0; k < levels; ++k) {
        target[std::size_t(k) + 1] = glareShare(bloomLevelInnerRadius(k) * degreesPerPixel, bloomLevelInnerRadius(k + 1) * degreesPerPixel, eye);
        share += target[std::size_t(k) + 1];
    }
    // Weights w (near field first) such that the spread matrix S (levelSpread; the near field stays in band 0)
    // gives back the target, w S = target: each level spills into its neighbours' bands, so the target itself
    // as weights leaves the inner bands short and the outer long. Solved by Richardson-Lucy's multiplicative
    // iteration (Richardson 1972, Lucy 1974), which keeps every weight positive; 3 iterations from the target:
    // deconvolution's usual ringing grows with more (at 160x90 the error over the reference's glare measured
    // 0.110 diagonal, 0.073 after 3, 0.069 after 5 and 0.071 after 10, the worst band 1.58x, 1.49x, 1.49x,
    // 1.56x, the weights alternating by 10 iterations).
    // The band past the chain's reach is in the problem with a target of 0: what the last levels spill there
    // is error (the reference reaches no farther), which keeps the iteration from inflating them.
    const std::size_t n = target.size(), bands = n + 1;
    target.push_back(0.0);
    auto spread = [&](std::size_t source, std::size_t band) { return source == 0 ? (band == 0 ? 1.0 : 0.0) : levelSpread(int(source) - 1, int(band)); };
    std::vector<double> w(target.begin(), target.begin() + std::ptrdiff_t(n)), predicted(bands);
    for (int iteration = 0; iteration < 3; ++iteration) {
        for (std::size_t j = 0; j < bands; ++j) {
            predicted[j] = 0.0;
            for (std::size_t k = 0; k < n; ++k) predicted[j] += w[k] * spread(k, j);
        }
        for (std::size_t k = 0; k < n; ++k) {
            double ratio = 0.0, mass = 0.0;
            for (std::size_t j = 0; j < bands; ++j) {
                const double s = spread(k, j);
                if (s <= 0.0) continue;
                mass += s;
                if (predicted[j] > 0.0) ratio += s * target[j] / predicted[j];
            }
            if (mass > 0.0) w[k] *= ratio / mass;
        }
    }
    double sum = 0.0;
    for (double v : w) sum += v;
    EyeGlareWeights out;
    out.share = share;
    const double nearScale = target[0] > 0.0 ? w[0] / target[0] : 0.0;  // the near field keeps its edge : corner
    out.edge = float(edge * nearScale / sum);
    out.corner = float(corner * nearScale / sum);
    for (std::size_t k = 1; k < n; ++k) out.levels.push_back(float(w[k] / sum));
    return out;
}

content::ImageRgbaF glareReference(const content::ImageRgbaF& frame, double radiansPerPixel, float strength, double reachPixels,
                                   const EyeGlare& eye) {
    const int reach = int(std::ceil(std::max(reachPixels, 1.0)));
    const int side = 2 * reach + 1;
    // The kernel: each offset's share of the scattered light, normalised over the disc (what falls past the
    // frame's border is lost, as from a real eye's field of view).
    std::vector<double> kernel(std::size_t(side) * std::size_t(side), 0.0);
    double sum = 0.0;
    for (int dy = -reach; dy <= reach; ++dy)
        for (int dx = -reach; dx <= reach; ++dx) {
            if ((dx == 0 && dy == 0) || std::hypot(double(dx), double(dy)) > reachPixels) continue;
            const double w = glarePixelShare(dx, dy, radiansPerPixel, eye);
            kernel[std::size_t(dy + reach) * std::size_t(side) + std::size_t(dx + reach)] = w;
            sum += w;
        }
    for (double& w : kernel) w = sum > 0.0 ? w / sum : 0.0;

    const int width = frame.width, height = frame.height;
    std::vector<double> glare(std::size_t(width) * std::size_t(height) * 3, 0.0);
    // Scattered from each source pixel (black pixels, most of a glare test's frame, cost nothing).
    for (int sy = 0; sy < height; ++sy)
        for (int sx = 0; sx < width; ++sx) {
            const float* src = &frame.pixels[4 * (std::size_t(sy) * std::size_t(width) + std::size_t(sx))];
            if (src[0] == 0.0f && src[1] == 0.0f && src[2] == 0.0f) continue;
            const int y0 = std::max(sy - reach, 0), y1 = std::min(sy + reach, height - 1);
            const int x0 = std::max(sx - reach, 0), x1 = std::min(sx + reach, width - 1);
            for (int y = y0; y <= y1; ++y) {
                const double* k = &kernel[std::size_t(y - sy + reach) * std::size_t(side) + std::size_t(x0 - sx + reach)];
                double* out = &glare[3 * (std::size_t(y) * std::size_t(width) + std::size_t(x0))];
                for (int x = x0; x <= x1; ++x, ++k, out += 3) {
                    out[0] += *k * double(src[0]);
                    out[1] += *k * double(src[1]);
                    out[2] += *k * double(src[2]);
                }
            }
        }
    content::ImageRgbaF result = frame;
    const double s = std::clamp(double(strength), 0.0, 1.0);
    for (std::size_t i = 0, n = std::size_t(width) * std::size_t(height); i < n; ++i)
        for (std::size_t c = 0; c < 3; ++c)
            result.pixels[4 * i + c] = float(double(frame.pixels[4 * i + c]) * (1.0 - s) + glare[3 * i + c] * s);
    return result;
}

}  // namespace facet::render
