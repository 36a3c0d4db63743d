#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <facet/render/internal/sdf/SdfMath.hpp>

namespace facet::render::sdf {
namespace {

// Distance from 2D point q to segment a-b.
float segmentDistance(const vec2& q, const vec2& a, const vec2& b) {
    const vec2 ab = b - a;
    const float t = std::clamp(glm::dot(q - a, ab) / glm::dot(ab, ab), 0.0f, 1.0f);
    return glm::length(q - (a + ab * t));
}

float boxDistance(const vec3& p, const vec3& halfExtents) {
    const vec3 q = glm::abs(p) - halfExtents;
    return glm::length(glm::max(q, vec3(0.0f))) + std::min(std::max(q.x, std::max(q.y, q.z)), 0.0f);
}

}  // namespace

float primitiveDistance(std::uint32_t kind, const vec3& p, const vec3& size, float rounding) {
    switch (kind) {
        case 0: return glm::length(p) - size.x;  // sphere
        case 1: return boxDistance(p, size);
        case 2: {  // rounded box: a box shrunk by the rounding radius, then inflated by it
            const float r = std::min(rounding, std::min(size.x, std::min(size.y, size.z)));
            return boxDistance(p, size - vec3(r)) - r;
        }
        case 3: {  // torus in the XZ plane: distance to the ring circle, minus the tube radius
            const vec2 q(glm::length(vec2(p.x, p.z)) - size.x, p.y);
            return glm::length(q) - size.y;
        }
        case 4: {  // capsule: distance to the segment on Y, minus the radius
            const vec3 closest(0.0f, std::clamp(p.y, -size.y, size.y), 0.0f);
            return glm::length(p - closest) - size.x;
        }
        case 5: {  // capped cylinder on Y: the 2D box distance in (radial, axial)
            const vec2 d(glm::length(vec2(p.x, p.z)) - size.x, std::abs(p.y) - size.y);
            return std::min(std::max(d.x, d.y), 0.0f) + glm::length(glm::max(d, vec2(0.0f)));
        }
        case 6: {  // cone, base radius size.x at y = 0, apex at y = size.y: the revolved triangle's 2D distance
            const vec2 q(glm::length(vec2(p.x, p.z)), p.y);
            const float r = size.x, h = size.y;
            const float d = std::min(segmentDistance(q, vec2(0.0f), vec2(r, 0.0f)), segmentDistance(q, vec2(r, 0.0f), vec2(0.0f, h)));
            const bool inside = q.y >= 0.0f && q.x * h + q.y * r <= r * h;
            return inside ? -d : d;
        }
        case 7: return p.y;  // plane
    }
    return std::numeric_limits<float>::max();
}

glm::uvec3 unpackRepeatCounts(std::uint32_t packed) {
    return glm::uvec3((packed & 1023u) + 1u, ((packed >> 10) & 1023u) + 1u, ((packed >> 20) & 1023u) + 1u);
}

std::uint32_t packRepeatCounts(int x, int y, int z) {
    auto c = [](int n) { return std::uint32_t(std::clamp(n, 1, 1024) - 1); };
    return c(x) | (c(y) << 10) | (c(z) << 20);
}

vec3 repeatPoint(const vec3& p, const vec3& spacing, const glm::uvec3& counts) {
    vec3 q = p;
    for (int i = 0; i < 3; ++i) {
        if (counts[i] <= 1u) continue;
        const float half = 0.5f * float(counts[i] - 1u);
        const float cell = std::clamp(std::floor(p[i] / spacing[i] + half + 0.5f), 0.0f, float(counts[i] - 1u));
        q[i] = p[i] - spacing[i] * (cell - half);
    }
    return q;
}

float combine(std::uint32_t op, float a, float b, float k, float& weight) {
    const bool smooth = op >= 3 && k > 0.0f;
    switch (op % 3) {
        case 0: {  // union
            weight = a < b ? 1.0f : 0.0f;
            if (!smooth) return std::min(a, b);
            const float h = std::max(k - std::abs(a - b), 0.0f) / k;
            weight = std::clamp(0.5f + 0.5f * (b - a) / k, 0.0f, 1.0f);
            return std::min(a, b) - h * h * k * 0.25f;
        }
        case 1: {  // subtraction: a outside b
            weight = 1.0f;  // the surface carved by b keeps a's material
            if (!smooth) return std::max(a, -b);
            const float h = std::max(k - std::abs(a + b), 0.0f) / k;
            return std::max(a, -b) + h * h * k * 0.25f;
        }
        default: {  // intersection
            weight = a > b ? 1.0f : 0.0f;
            if (!smooth) return std::max(a, b);
            const float h = std::max(k - std::abs(a - b), 0.0f) / k;
            weight = std::clamp(0.5f + 0.5f * (a - b) / k, 0.0f, 1.0f);
            return std::max(a, b) + h * h * k * 0.25f;
        }
    }
}

float smallestSingularValue(const mat4& m) {
    // sigma_min(M) = 1 / sigma_max(M^-1), and the largest eigenvalue of B = M^-T M^-1 comes out of the
    // trigonometric method (Smith 1961) without cancellation, unlike the smallest of M^T M (which in float
    // overstated sigma_min 2x for diag(10, 1, 0.01) R, and in double still cancels below ~1e-8). In double.
    const glm::dmat3 l = glm::dmat3(mat3(m));
    const double det = glm::determinant(l);
    if (!(std::abs(det) > 0.0) || !std::isfinite(det)) return 0.0f;
    const glm::dmat3 inv = glm::inverse(l);
    const glm::dmat3 b = glm::transpose(inv) * inv;
    const double p1 = b[0][1] * b[0][1] + b[0][2] * b[0][2] + b[1][2] * b[1][2];
    const double q = (b[0][0] + b[1][1] + b[2][2]) / 3.0;
    double largest;
    if (p1 <= 1e-30 * q * q) {
        largest = std::max(b[0][0], std::max(b[1][1], b[2][2]));
    } else {
        const double p2 = (b[0][0] - q) * (b[0][0] - q) + (b[1][1] - q) * (b[1][1] - q) + (b[2][2] - q) * (b[2][2] - q) + 2.0 * p1;
        const double p = std::sqrt(p2 / 6.0);
        const double r = std::clamp(glm::determinant((b - glm::dmat3(q)) * (1.0 / p)) * 0.5, -1.0, 1.0);
        largest = q + 2.0 * p * std::cos(std::acos(r) / 3.0);  // the largest of the three roots
    }
    // Never above the smallest column length (an upper bound on sigma_min), and a hair under, so rounding never
    // overstates it.
    const double columns = std::min({glm::length(l[0]), glm::length(l[1]), glm::length(l[2])});
    return float(std::min(1.0 / std::sqrt(largest), columns) * 0.9999);
}

namespace {

template <bool WithMaterial>
float run(const SdfScene& scene, std::size_t root, const vec3& p, GpuSdfMaterial* material) {
    const GpuSdfRoot& r = scene.roots[root];
    std::vector<float> d;
    std::vector<GpuSdfMaterial> m;
    std::vector<vec3> points{p};
    for (std::uint32_t i = r.program.x; i < r.program.x + r.program.y; ++i) {
        const glm::uvec2 ins = scene.program[i];
        const GpuSdfNode& n = scene.nodes[ins.y];
        switch (ins.x) {
            case kSdfLeaf: {
                vec3 local = vec3(n.toLocal * vec4(points.back(), 1.0f));
                local = repeatPoint(local, vec3(n.repeat), unpackRepeatCounts(n.info.z));
                d.push_back(primitiveDistance(n.info.x, local, vec3(n.params), n.params.w) * n.repeat.w);
                if constexpr (WithMaterial) m.push_back(scene.materials[n.info.y]);
                break;
            }
            case kSdfCombine: {
                const float b = d.back();
                d.pop_back();
                float weight = 1.0f;
                d.back() = combine(n.info.x - kSdfOperationBase, d.back(), b, n.params.x, weight);
                if constexpr (WithMaterial) {
                    const GpuSdfMaterial mb = m.back();
                    m.pop_back();
                    GpuSdfMaterial& ma = m.back();
                    ma.baseColor = glm::mix(mb.baseColor, ma.baseColor, weight);
                    ma.emissive = glm::mix(mb.emissive, ma.emissive, weight);
                    ma.params = glm::mix(mb.params, ma.params, weight);
                }
                break;
            }
            case kSdfPushPoint: {
                const vec3 local = repeatPoint(vec3(n.toLocal * vec4(points.back(), 1.0f)), vec3(n.repeat), unpackRepeatCounts(n.info.z));
                points.push_back(vec3(n.toRender * vec4(local, 1.0f)));
                break;
            }
            case kSdfPopPoint: points.pop_back(); break;
        }
    }
    if constexpr (WithMaterial) *material = m.empty() ? GpuSdfMaterial{} : m.back();
    return d.empty() ? std::numeric_limits<float>::max() : d.back();
}

}  // namespace

float evaluate(const SdfScene& scene, std::size_t root, const vec3& p) { return run<false>(scene, root, p, nullptr); }
float evaluate(const SdfScene& scene, std::size_t root, const vec3& p, GpuSdfMaterial& material) {
    return run<true>(scene, root, p, &material);
}

bool primitiveBounds(std::uint32_t kind, const vec3& size, vec3& min, vec3& max) {
    vec3 e(0.0f);
    switch (kind) {
        case 0: e = vec3(size.x); break;
        case 1:
        case 2: e = size; break;
        case 3: e = vec3(size.x + size.y, size.y, size.x + size.y); break;
        case 4: e = vec3(size.x, size.y + size.x, size.x); break;
        case 5: e = vec3(size.x, size.y, size.x); break;
        case 6:
            min = vec3(-size.x, 0.0f, -size.x);
            max = vec3(size.x, size.y, size.x);
            return true;
        default: return false;
    }
    min = -e;
    max = e;
    return true;
}

float march(const SdfScene& scene, std::size_t root, const vec3& origin, const vec3& dir, float tMin, float tMax,
            const MarchSettings& s, int* steps) {
    constexpr int kRefinementSteps = 4;  // as SDF_REFINEMENT_STEPS in sdf.glsl
    // Keinert et al. 2014, "Enhanced Sphere Tracing", listing 2: step omega * d while consecutive unbounding
    // spheres overlap; when they do not, step back and continue unrelaxed. The candidate with the smallest
    // relative distance is the answer when the step budget runs out.
    float omega = s.relaxation, t = tMin, stepLength = 0.0f, previousRadius = 0.0f;
    float bestT = tMin, bestError = std::numeric_limits<float>::max();
    const float sign = evaluate(scene, root, origin + dir * tMin) < 0.0f ? -1.0f : 1.0f;  // start inside: trace the exit
    int i = 0;
    for (; i < s.maxSteps; ++i) {
        const float signedRadius = sign * evaluate(scene, root, origin + dir * t);
        const float radius = std::abs(signedRadius);
        const bool fail = omega > 1.0f && radius + previousRadius < stepLength;
        if (fail) {
            stepLength -= omega * stepLength;
            omega = 1.0f;
        } else {
            stepLength = signedRadius * omega;
        }
        previousRadius = radius;
        const float error = radius / std::max(t, 1e-6f);
        if (!fail && error < bestError) {
            bestT = t;
            bestError = error;
        }
        if ((!fail && error < s.pixelAngle) || t > tMax) break;
        t += stepLength;
    }
    if (steps) *steps = i;
    if (!(bestError < s.pixelAngle && bestT <= tMax)) return -1.0f;
    // The hit is within a pixel footprint of the surface, which along a ray at incidence theta is 1 / cos theta
    // footprints of depth (worse where a non-uniform scale understates the distance), a long way on a plane
    // seen at grazing angles. Secant steps on the field along the ray close it (one step for a plane); each is
    // limited to 64 footprints, so that a poorly estimated slope cannot throw the hit far off.
    for (int k = 0; k < kRefinementSteps; ++k) {
        const float footprint = s.pixelAngle * bestT;
        const float d0 = sign * evaluate(scene, root, origin + dir * bestT);
        if (std::abs(d0) < 1e-3f * footprint) break;
        const float delta = 0.5f * footprint;
        const float slope = (sign * evaluate(scene, root, origin + dir * (bestT + delta)) - d0) / delta;
        if (!(slope < -1e-3f)) break;  // not approaching the surface: keep the hit
        bestT += std::clamp(-d0 / slope, -64.0f * footprint, 64.0f * footprint);
    }
    return bestT;
}

}  // namespace facet::render::sdf
