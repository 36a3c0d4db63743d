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

EyeGlareWeights eyeGlareWeights(double radiansPerPixel, int levels, const EyeGlare& eye) {
    const double degreesPerPixel = radiansPerPixel * kDegrees;
    const double edge = glarePixelShare(1, 0, radiansPerPixel, eye), corner = glarePixelShare(1, 1, radiansPerPixel, eye);
    std::vector<double> shares(std::size_t(std::max(levels, 0)), 0.0);
    double sum = 4.0 * (edge + corner);
    for (int k = 0; k < levels; ++k) {
        shares[std::size_t(k)] = glareShare(bloomLevelInnerRadius(k) * degreesPerPixel, bloomLevelInnerRadius(k + 1) * degreesPerPixel, eye);
        sum += shares[std::size_t(k)];
    }
    EyeGlareWeights w;
    w.share = sum;
    w.edge = float(edge / sum);
    w.corner = float(corner / sum);
    for (double share : shares) w.levels.push_back(float(share / sum));
    return w;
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
