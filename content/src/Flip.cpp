// FLIP and HDR-FLIP (facet/content/Flip.hpp). The colour pipeline filters both images in an opponent space by
// the contrast sensitivity of each channel at the viewing distance, then takes a Hunt-adjusted HyAB distance in
// CIELAB; the feature pipeline compares edges and points of the luminance at the scale of human edge detection;
// the feature difference raises the colour error towards 1 (FLIP = colour ^ (1 - feature)).
#include <algorithm>
#include <array>
#include <cmath>

#include <facet/content/Flip.hpp>

namespace facet::content {
namespace {

constexpr double kPi = 3.14159265358979323846;

// One channel of width x height floats; separable filtering with edges clamped (replicated).
struct Plane {
    int width = 0, height = 0;
    std::vector<float> v;
    Plane(int w, int h) : width(w), height(h), v(std::size_t(w) * std::size_t(h), 0.0f) {}
    float& at(int x, int y) { return v[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
    float at(int x, int y) const { return v[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
};

// in convolved with row kernel `kx` along x, then column kernel `ky` along y (both of odd size, centred).
Plane convolve(const Plane& in, const std::vector<double>& kx, const std::vector<double>& ky) {
    const int w = in.width, h = in.height, rx = int(kx.size() / 2), ry = int(ky.size() / 2);
    Plane rows(w, h), out(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            double s = 0.0;
            for (int i = -rx; i <= rx; ++i) s += kx[std::size_t(i + rx)] * double(in.at(std::clamp(x + i, 0, w - 1), y));
            rows.at(x, y) = float(s);
        }
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            double s = 0.0;
            for (int j = -ry; j <= ry; ++j) s += ky[std::size_t(j + ry)] * double(rows.at(x, std::clamp(y + j, 0, h - 1)));
            out.at(x, y) = float(s);
        }
    return out;
}

// sRGB transfer (IEC 61966-2-1).
double decodeSrgb(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }
double encodeSrgb(double c) { return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055; }

// Linear sRGB <-> CIE XYZ (D65), normalised so that RGB white is XYZ (1, 1, 1): the white point divides out of
// YCxCz and CIELAB alike.
constexpr double kToXyz[3][3] = {{0.4124564, 0.3575761, 0.1804375}, {0.2126729, 0.7151522, 0.0721750}, {0.0193339, 0.1191920, 0.9503041}};
std::array<double, 3> toNormalisedXyz(const std::array<double, 3>& rgb) {
    std::array<double, 3> xyz{};
    for (int i = 0; i < 3; ++i) {
        const double white = kToXyz[i][0] + kToXyz[i][1] + kToXyz[i][2];
        xyz[std::size_t(i)] = (kToXyz[i][0] * rgb[0] + kToXyz[i][1] * rgb[1] + kToXyz[i][2] * rgb[2]) / white;
    }
    return xyz;
}
std::array<double, 3> fromNormalisedXyz(const std::array<double, 3>& xyz) {
    // The inverse of toNormalisedXyz's matrix (with the white rows scaled), by Cramer's rule once.
    static const std::array<std::array<double, 3>, 3> inverse = [] {
        double m[3][3];
        for (int i = 0; i < 3; ++i) {
            const double white = kToXyz[i][0] + kToXyz[i][1] + kToXyz[i][2];
            for (int j = 0; j < 3; ++j) m[i][j] = kToXyz[i][j] / white;
        }
        const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
        std::array<std::array<double, 3>, 3> r{};
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                const int a0 = (j + 1) % 3, a1 = (j + 2) % 3, b0 = (i + 1) % 3, b1 = (i + 2) % 3;
                r[std::size_t(i)][std::size_t(j)] = (m[a0][b0] * m[a1][b1] - m[a0][b1] * m[a1][b0]) / det;
            }
        return r;
    }();
    std::array<double, 3> rgb{};
    for (std::size_t i = 0; i < 3; ++i) rgb[i] = inverse[i][0] * xyz[0] + inverse[i][1] * xyz[1] + inverse[i][2] * xyz[2];
    return rgb;
}

// CIELAB of normalised XYZ (CIE 15:2004), then the Hunt adjustment: chroma scaled by 0.01 L, as colourfulness
// falls with luminance (FLIP sec. 4.1.2).
std::array<double, 3> huntLab(const std::array<double, 3>& rgb) {
    const std::array<double, 3> xyz = toNormalisedXyz(rgb);
    auto f = [](double t) {
        constexpr double d = 6.0 / 29.0;
        return t > d * d * d ? std::cbrt(t) : t / (3.0 * d * d) + 4.0 / 29.0;
    };
    const double fx = f(xyz[0]), fy = f(xyz[1]), fz = f(xyz[2]);
    const double l = 116.0 * fy - 16.0;
    return {l, 0.01 * l * 500.0 * (fx - fy), 0.01 * l * 200.0 * (fy - fz)};
}

// HyAB (Abasi, Amani Tehran and Fairchild 2020): |dL| plus the Euclidean distance in (a, b).
double hyab(const std::array<double, 3>& p, const std::array<double, 3>& q) {
    return std::abs(p[0] - q[0]) + std::hypot(p[1] - q[1], p[2] - q[2]);
}

// Contrast sensitivity filters (FLIP sec. 4.1.1, table 1): per channel a sum of two Gaussians in visual angle,
// sum_i a_i sqrt(pi / b_i) exp(-pi^2 x^2 / b_i), over a radius set by the widest, normalised to sum to 1.
// Each term is separable, so a channel is filtered once per term and the results added with the weights.
struct CsfTerm {
    double weight;  // the term's share of the 2D kernel's sum
    std::vector<double> kernel;  // 1D, sums to 1
};
std::vector<CsfTerm> csfFilter(double a1, double b1, double a2, double b2, double ppd) {
    constexpr double kWidestB = 0.04;
    const int r = int(std::ceil(3.0 * std::sqrt(kWidestB / (2.0 * kPi * kPi)) * ppd));
    std::vector<CsfTerm> terms;
    double total = 0.0;
    for (const auto& [a, b] : {std::pair{a1, b1}, std::pair{a2, b2}}) {
        if (a == 0.0) continue;
        std::vector<double> k(std::size_t(2 * r + 1));
        double sum = 0.0;
        for (int i = -r; i <= r; ++i) sum += k[std::size_t(i + r)] = std::exp(-kPi * kPi * (i / ppd) * (i / ppd) / b);
        for (double& v : k) v /= sum;
        const double mass = a * std::sqrt(kPi / b) * sum * sum;  // the 2D term's sum over the grid
        terms.push_back({mass, std::move(k)});
        total += mass;
    }
    for (CsfTerm& t : terms) t.weight /= total;
    return terms;
}
Plane filterCsf(const Plane& in, const std::vector<CsfTerm>& terms) {
    Plane out(in.width, in.height);
    for (const CsfTerm& t : terms) {
        const Plane f = convolve(in, t.kernel, t.kernel);
        for (std::size_t i = 0; i < out.v.size(); ++i) out.v[i] += float(t.weight) * f.v[i];
    }
    return out;
}

// Edge (first derivative) and point (second derivative) detectors of a Gaussian whose peak-to-trough width is
// 0.082 degrees (FLIP sec. 4.2), positive weights normalised to 1 and negative to -1. The 2D kernel is
// d(x) g(y), so normalising d and g (to sum 1) separately normalises it.
struct FeatureKernels {
    std::vector<double> gaussian, edge, point;
};
FeatureKernels featureKernels(double ppd) {
    const double sd = 0.5 * 0.082 * ppd;
    const int r = int(std::ceil(3.0 * sd));
    FeatureKernels k;
    double gs = 0.0;
    for (int i = -r; i <= r; ++i) {
        const double g = std::exp(-double(i * i) / (2.0 * sd * sd));
        k.gaussian.push_back(g);
        k.edge.push_back(-double(i) * g);
        k.point.push_back((double(i * i) / (sd * sd) - 1.0) * g);
        gs += g;
    }
    for (double& v : k.gaussian) v /= gs;
    for (std::vector<double>* d : {&k.edge, &k.point}) {
        double pos = 0.0, neg = 0.0;
        for (double v : *d) (v > 0.0 ? pos : neg) += v;
        for (double& v : *d) v = v > 0.0 ? v / pos : v / -neg;
    }
    return k;
}

// What each image contributes: the filtered Hunt-adjusted CIELAB per pixel and its edge and point magnitudes.
struct Prepared {
    std::vector<std::array<double, 3>> lab;
    std::vector<float> edges, points;
};
Prepared prepare(const ImageRgbaF& im, double ppd) {
    const int w = im.width, h = im.height;
    const std::size_t n = std::size_t(w) * std::size_t(h);
    Plane y(w, h), cx(w, h), cz(w, h), luminance(w, h);
    for (std::size_t i = 0; i < n; ++i) {
        std::array<double, 3> rgb{};
        for (std::size_t c = 0; c < 3; ++c) rgb[c] = decodeSrgb(std::clamp(double(im.pixels[4 * i + c]), 0.0, 1.0));
        const std::array<double, 3> xyz = toNormalisedXyz(rgb);
        // YCxCz (Zhang and Wandell 1997, S-CIELAB's linear opponent space).
        y.v[i] = float(116.0 * xyz[1] - 16.0);
        cx.v[i] = float(500.0 * (xyz[0] - xyz[1]));
        cz.v[i] = float(200.0 * (xyz[1] - xyz[2]));
        luminance.v[i] = float(xyz[1]);  // (Y + 16) / 116: the feature pipeline's input
    }
    static constexpr double kCsf[3][4] = {{1.0, 0.0047, 0.0, 1e-5}, {1.0, 0.0053, 0.0, 1e-5}, {34.1, 0.04, 13.5, 0.025}};
    const Plane fy = filterCsf(y, csfFilter(kCsf[0][0], kCsf[0][1], kCsf[0][2], kCsf[0][3], ppd));
    const Plane fcx = filterCsf(cx, csfFilter(kCsf[1][0], kCsf[1][1], kCsf[1][2], kCsf[1][3], ppd));
    const Plane fcz = filterCsf(cz, csfFilter(kCsf[2][0], kCsf[2][1], kCsf[2][2], kCsf[2][3], ppd));
    Prepared p;
    p.lab.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double yy = (double(fy.v[i]) + 16.0) / 116.0;
        std::array<double, 3> rgb = fromNormalisedXyz({yy + double(fcx.v[i]) / 500.0, yy, yy - double(fcz.v[i]) / 200.0});
        for (double& c : rgb) c = std::clamp(c, 0.0, 1.0);  // back into the displayable cube
        p.lab[i] = huntLab(rgb);
    }
    const FeatureKernels k = featureKernels(ppd);
    const Plane ex = convolve(luminance, k.edge, k.gaussian), ey = convolve(luminance, k.gaussian, k.edge);
    const Plane px = convolve(luminance, k.point, k.gaussian), py = convolve(luminance, k.gaussian, k.point);
    p.edges.resize(n);
    p.points.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        p.edges[i] = std::hypot(ex.v[i], ey.v[i]);
        p.points[i] = std::hypot(px.v[i], py.v[i]);
    }
    return p;
}

}  // namespace

double FlipMap::mean(const std::vector<std::uint8_t>* mask) const {
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < error.size(); ++i)
        if (!mask || (i < mask->size() && (*mask)[i])) {
            sum += double(error[i]);
            ++n;
        }
    return n ? sum / double(n) : 0.0;
}

double FlipMap::percentile(double fraction, const std::vector<std::uint8_t>* mask) const {
    std::vector<float> kept;
    for (std::size_t i = 0; i < error.size(); ++i)
        if (!mask || (i < mask->size() && (*mask)[i])) kept.push_back(error[i]);
    if (kept.empty()) return 0.0;
    const std::size_t k = std::min(kept.size() - 1, std::size_t(std::clamp(fraction, 0.0, 1.0) * double(kept.size() - 1) + 0.5));
    std::nth_element(kept.begin(), kept.begin() + std::ptrdiff_t(k), kept.end());
    return kept[k];
}

FlipMap ldrFlip(const ImageRgbaF& test, const ImageRgbaF& reference, double ppd) {
    FlipMap out;
    if (test.width != reference.width || test.height != reference.height || test.width < 1 || test.height < 1) return out;
    const Prepared t = prepare(test, ppd), r = prepare(reference, ppd);
    // Colour: HyAB^0.7, redistributed so that the largest distance between two displayable colours (pure green
    // against pure blue) reads 1, with 95% of the range below 40% of it (FLIP eq. 3-4: q_c 0.7, p_c 0.4, p_t 0.95).
    constexpr double qc = 0.7, pc = 0.4, pt = 0.95, qf = 0.5;
    const double cmax = std::pow(hyab(huntLab({0.0, 1.0, 0.0}), huntLab({0.0, 0.0, 1.0})), qc);
    out.width = test.width;
    out.height = test.height;
    out.error.resize(t.lab.size());
    for (std::size_t i = 0; i < t.lab.size(); ++i) {
        const double d = std::pow(hyab(t.lab[i], r.lab[i]), qc);
        const double colour = d < pc * cmax ? pt / (pc * cmax) * d : pt + (d - pc * cmax) / (cmax - pc * cmax) * (1.0 - pt);
        // Features: the larger of the edge and point magnitude differences, / sqrt 2 to [0, 1], ^ q_f (eq. 8).
        const double feature = std::pow(std::max(std::abs(double(t.edges[i]) - double(r.edges[i])), std::abs(double(t.points[i]) - double(r.points[i]))) / std::sqrt(2.0), qf);
        out.error[i] = float(std::clamp(std::pow(std::min(colour, 1.0), 1.0 - std::min(feature, 1.0)), 0.0, 1.0));
    }
    return out;
}

double flipToneCurve(double x) {
    constexpr double k0 = 0.6 * 0.6 * 2.51, k1 = 0.6 * 0.03, k3 = 0.6 * 0.6 * 2.43, k4 = 0.6 * 0.59, k5 = 0.14;
    x = std::max(x, 0.0);
    if (!std::isfinite(x)) return 1.0;
    return std::clamp((k0 * x * x + k1 * x) / (k3 * x * x + k4 * x + k5), 0.0, 1.0);
}

FlipExposures hdrFlipExposures(const ImageRgbaF& reference) {
    // The radiance the tone curve maps to 0.85: the positive root of (k0 - k3 t) x^2 + (k1 - k4 t) x - k5 t = 0.
    constexpr double t = 0.85, k0 = 0.6 * 0.6 * 2.51, k1 = 0.6 * 0.03, k3 = 0.6 * 0.6 * 2.43, k4 = 0.6 * 0.59, k5 = 0.14;
    const double qa = k0 - k3 * t, qb = k1 - k4 * t, qcst = -k5 * t;
    const double x85 = (-qb + std::sqrt(qb * qb - 4.0 * qa * qcst)) / (2.0 * qa);
    std::vector<double> lum;
    const std::size_t n = std::size_t(reference.width) * std::size_t(reference.height);
    lum.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const float* p = &reference.pixels[4 * i];
        const double l = 0.2126 * double(p[0]) + 0.7152 * double(p[1]) + 0.0722 * double(p[2]);
        lum.push_back(std::isfinite(l) ? std::max(l, 0.0) : 0.0);
    }
    FlipExposures e;
    if (lum.empty()) return e;
    const double brightest = *std::max_element(lum.begin(), lum.end());
    std::nth_element(lum.begin(), lum.begin() + std::ptrdiff_t(lum.size() / 2), lum.end());
    const double median = lum[lum.size() / 2];
    if (!(brightest > 0.0)) return e;
    e.start = std::log2(x85 / brightest);
    // A median of 0 (a mostly black reference) has no stop: take the start's, so the range is one exposure wide.
    e.stop = median > 0.0 ? std::log2(x85 / median) : e.start;
    e.count = std::max(2, int(std::ceil(e.stop - e.start)));
    return e;
}

FlipMap hdrFlip(const ImageRgbaF& test, const ImageRgbaF& reference, double ppd, FlipExposures* used) {
    const FlipExposures e = hdrFlipExposures(reference);
    if (used) *used = e;
    FlipMap out;
    if (test.width != reference.width || test.height != reference.height || test.width < 1 || test.height < 1) return out;
    out.width = test.width;
    out.height = test.height;
    out.error.assign(std::size_t(test.width) * std::size_t(test.height), 0.0f);
    const int count = std::max(e.count, 1);
    for (int k = 0; k < count; ++k) {
        const double stops = count > 1 ? e.start + (e.stop - e.start) * double(k) / double(count - 1) : e.start;
        const double scale = std::exp2(stops);
        auto display = [&](const ImageRgbaF& im) {
            ImageRgbaF d = im;
            for (std::size_t i = 0; i < d.pixels.size(); ++i)
                if (i % 4 != 3) d.pixels[i] = float(encodeSrgb(flipToneCurve(scale * double(im.pixels[i]))));
            return d;
        };
        const FlipMap ldr = ldrFlip(display(test), display(reference), ppd);
        for (std::size_t i = 0; i < out.error.size(); ++i) out.error[i] = std::max(out.error[i], ldr.error[i]);
    }
    return out;
}

}  // namespace facet::content
