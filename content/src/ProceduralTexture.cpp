#include <algorithm>
#include <cmath>
#include <cstdio>

#include <facet/content/ProceduralTexture.hpp>

namespace facet::content {
namespace {

std::uint32_t hash(std::uint32_t x, std::uint32_t y, std::uint32_t seed) {
    // A small integer hash (Wellons' "lowbias32" mixing applied to the combined lattice coordinates).
    std::uint32_t h = x * 0x8da6b343u ^ y * 0xd8163841u ^ seed * 0xcb1ab31fu;
    h ^= h >> 16;
    h *= 0x7feb352du;
    h ^= h >> 15;
    h *= 0x846ca68bu;
    h ^= h >> 16;
    return h;
}

float fade(float t) { return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f); }

// Gradient noise on a lattice of `period` cells that wraps, in [-1, 1] (approximately).
float gradientNoise(float x, float y, int period, std::uint32_t seed) {
    const float fx = std::floor(x), fy = std::floor(y);
    const int ix = int(fx), iy = int(fy);
    const float dx = x - fx, dy = y - fy;
    auto grad = [&](int cx, int cy, float ox, float oy) {
        const auto wx = std::uint32_t(((cx % period) + period) % period), wy = std::uint32_t(((cy % period) + period) % period);
        const float angle = float(hash(wx, wy, seed) & 0xffffu) / 65536.0f * 2.0f * kPi;
        return std::cos(angle) * ox + std::sin(angle) * oy;
    };
    const float n00 = grad(ix, iy, dx, dy), n10 = grad(ix + 1, iy, dx - 1, dy);
    const float n01 = grad(ix, iy + 1, dx, dy - 1), n11 = grad(ix + 1, iy + 1, dx - 1, dy - 1);
    const float u = fade(dx), v = fade(dy);
    return 1.41421356f * ((n00 * (1 - u) + n10 * u) * (1 - v) + (n01 * (1 - u) + n11 * u) * v);
}

float smoothstep(float a, float b, float x) {
    const float t = std::clamp((x - a) / (b - a), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

float shapeDistance(const SdfShape2D& s, vec2 p) {
    const vec2 q = p - s.center;
    if (s.kind == SdfShape2D::Kind::Circle) return glm::length(q) - s.size.x;
    // Rounded box: distance to the box shrunk by the corner radius, minus that radius (exact outside and inside).
    const vec2 d = glm::abs(q) - (s.size - vec2(s.rounding));
    return glm::length(glm::max(d, vec2(0.0f))) + std::min(std::max(d.x, d.y), 0.0f) - s.rounding;
}

// Polynomial smooth minimum (Quilez 2013): equals min(a, b) when |a - b| >= k, blends within k.
float smoothMin(float a, float b, float k) {
    const float h = std::clamp(0.5f + 0.5f * (b - a) / k, 0.0f, 1.0f);
    return glm::mix(b, a, h) - k * h * (1.0f - h);
}

float combine(float a, float b, const SdfShape2D& s) {
    switch (s.op) {
        case SdfShape2D::Op::Union: return std::min(a, b);
        case SdfShape2D::Op::Subtract: return std::max(a, -b);
        case SdfShape2D::Op::Intersect: return std::max(a, b);
        case SdfShape2D::Op::SmoothUnion: return smoothMin(a, b, s.k);
        case SdfShape2D::Op::SmoothSubtract: return -smoothMin(-a, b, s.k);
        case SdfShape2D::Op::SmoothIntersect: return -smoothMin(-a, -b, s.k);
    }
    return a;
}

float pattern(const ProceduralTexture& p, float u, float v) {
    const float x = u * p.scale, y = v * p.scale;
    const int period = std::max(1, int(std::lround(p.scale)));
    switch (p.pattern) {
        case ProceduralTexture::Pattern::Noise: return 0.5f + 0.5f * gradientNoise(x, y, period, p.seed);
        case ProceduralTexture::Pattern::Fbm: {
            float sum = 0.0f, amplitude = 0.5f, norm = 0.0f;
            for (int o = 0; o < p.octaves; ++o) {
                const float f = float(1 << o);
                sum += amplitude * gradientNoise(x * f, y * f, period << o, p.seed + std::uint32_t(o));
                norm += amplitude;
                amplitude *= 0.5f;
            }
            return std::clamp(0.5f + 0.5f * sum / norm, 0.0f, 1.0f);
        }
        case ProceduralTexture::Pattern::Checker: return float((int(std::floor(x)) + int(std::floor(y))) & 1);
        case ProceduralTexture::Pattern::Stripes: return float(int(std::floor(x)) & 1);
        case ProceduralTexture::Pattern::Circles: {
            // Signed distance to the disc in this cell (negative inside), softened over `edge`.
            const float cx = x - std::floor(x) - 0.5f, cy = y - std::floor(y) - 0.5f;
            const float d = std::sqrt(cx * cx + cy * cy) - p.radius;
            return 1.0f - smoothstep(-p.edge, p.edge, d);
        }
        case ProceduralTexture::Pattern::Shapes: {
            const vec2 cell(x - std::floor(x) - 0.5f, y - std::floor(y) - 0.5f);
            float d = shapeDistance(p.shapes[0], cell);
            for (std::size_t i = 1; i < p.shapes.size(); ++i) d = combine(d, shapeDistance(p.shapes[i], cell), p.shapes[i]);
            return 1.0f - smoothstep(-p.edge, p.edge, d);
        }
    }
    return 0.0f;
}

}  // namespace

core::Expected<ImageRgba8> generateProceduralTexture(const ProceduralTexture& p) {
    if (p.resolution < 8 || p.resolution > 4096) return core::fail("", "resolution", "must be in [8, 4096]");
    if (!(p.scale >= 1.0f && p.scale <= 256.0f)) return core::fail("", "scale", "must be in [1, 256]");
    if (p.octaves < 1 || p.octaves > 12) return core::fail("", "octaves", "must be in [1, 12]");
    if (!(p.radius > 0.0f && p.radius <= 0.5f)) return core::fail("", "radius", "must be in (0, 0.5]");
    if (!(p.edge > 0.0f && p.edge <= 0.5f)) return core::fail("", "edge", "must be in (0, 0.5]");
    if (p.pattern == ProceduralTexture::Pattern::Shapes && (p.shapes.empty() || p.shapes.size() > kMaxSdfShapes2D))
        return core::fail("", "shapes", "the shapes pattern needs 1 to 16 shapes");
    for (std::size_t i = 0; i < p.shapes.size(); ++i) {
        const SdfShape2D& s = p.shapes[i];
        const std::string at = "shapes/" + std::to_string(i);
        if (!std::isfinite(s.center.x) || !std::isfinite(s.center.y) || std::abs(s.center.x) > 1.0f || std::abs(s.center.y) > 1.0f)
            return core::fail("", at + "/center", "must be finite and within [-1, 1]");
        if (!(s.size.x > 0.0f && s.size.x <= 1.0f && (s.kind == SdfShape2D::Kind::Circle || (s.size.y > 0.0f && s.size.y <= 1.0f))))
            return core::fail("", at + "/size", "must be in (0, 1]");
        if (!(s.rounding >= 0.0f && s.rounding <= std::min(s.size.x, s.size.y)))
            return core::fail("", at + "/rounding", "must be in [0, the smaller half extent]");
        if (!(s.k > 0.0f && s.k <= 0.5f)) return core::fail("", at + "/k", "must be in (0, 0.5]");
    }
    ImageRgba8 img{p.resolution, p.resolution, std::vector<std::uint8_t>(std::size_t(p.resolution) * std::size_t(p.resolution) * 4)};
    for (int j = 0; j < p.resolution; ++j)
        for (int i = 0; i < p.resolution; ++i) {
            const float t = pattern(p, (float(i) + 0.5f) / float(p.resolution), (float(j) + 0.5f) / float(p.resolution));
            const vec4 c = glm::mix(p.low, p.high, t);
            std::uint8_t* d = &img.pixels[(std::size_t(j) * std::size_t(p.resolution) + std::size_t(i)) * 4];
            for (int k = 0; k < 4; ++k) d[k] = std::uint8_t(std::lround(std::clamp(c[k], 0.0f, 1.0f) * 255.0f));
        }
    return img;
}

std::string proceduralKey(const ProceduralTexture& p) {
    char buf[320];
    std::snprintf(buf, sizeof buf, "procedural:%d/%d/%.9g/%d/%.9g/%.9g/%u/%.9g,%.9g,%.9g,%.9g/%.9g,%.9g,%.9g,%.9g", int(p.pattern),
                  p.resolution, double(p.scale), p.octaves, double(p.radius), double(p.edge), p.seed, double(p.low.r),
                  double(p.low.g), double(p.low.b), double(p.low.a), double(p.high.r), double(p.high.g), double(p.high.b),
                  double(p.high.a));
    std::string key = buf;
    for (const SdfShape2D& s : p.shapes) {
        std::snprintf(buf, sizeof buf, "|%d,%.9g,%.9g,%.9g,%.9g,%.9g,%d,%.9g", int(s.kind), double(s.center.x),
                      double(s.center.y), double(s.size.x), double(s.size.y), double(s.rounding), int(s.op), double(s.k));
        key += buf;
    }
    return key;
}

}  // namespace facet::content
