#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "SdfField.hpp"

namespace facet::reference {

using glm::dvec2;
using glm::dvec3;

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr int kMaxSteps = 20000;       // a reference may take long at grazing angles; it must not give up early
constexpr double kRelativeTolerance = 1e-7;  // hit: |distance| below this times the point's distance from the camera

double boxDistance(const dvec3& p, const dvec3& halfExtents) {
    const dvec3 q = glm::abs(p) - halfExtents;
    return glm::length(glm::max(q, dvec3(0.0))) + std::min(std::max(q.x, std::max(q.y, q.z)), 0.0);
}

double segmentDistance(const dvec2& q, const dvec2& a, const dvec2& b) {
    const dvec2 ab = b - a;
    const double t = std::clamp(glm::dot(q - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
    return glm::length(q - (a + ab * t));
}

// Exact Euclidean distances to the solids of ecs::SdfPrimitive (sphere, box, rounded box, torus, capsule,
// cylinder, cone, plane), in the primitive's space. Formulas: Quilez, "Distance functions"
// (iquilezles.org/articles/distfunctions); the cone is the distance to its revolved triangle.
double primitive(std::uint32_t kind, const dvec3& p, const dvec3& s, double rounding) {
    switch (kind) {
        case 0: return glm::length(p) - s.x;
        case 1: return boxDistance(p, s);
        case 2: {
            const double r = std::min({rounding, s.x, s.y, s.z});
            return boxDistance(p, s - dvec3(r)) - r;
        }
        case 3: return glm::length(dvec2(glm::length(dvec2(p.x, p.z)) - s.x, p.y)) - s.y;
        case 4: return glm::length(p - dvec3(0.0, std::clamp(p.y, -s.y, s.y), 0.0)) - s.x;
        case 5: {
            const dvec2 d(glm::length(dvec2(p.x, p.z)) - s.x, std::abs(p.y) - s.y);
            return std::min(std::max(d.x, d.y), 0.0) + glm::length(glm::max(d, dvec2(0.0)));
        }
        case 6: {
            const dvec2 q(glm::length(dvec2(p.x, p.z)), p.y);
            const double d = std::min(segmentDistance(q, dvec2(0.0), dvec2(s.x, 0.0)), segmentDistance(q, dvec2(s.x, 0.0), dvec2(0.0, s.y)));
            return (q.y >= 0.0 && q.x * s.y + q.y * s.x <= s.x * s.y) ? -d : d;
        }
        case 7: return p.y;
    }
    return kInfinity;
}

// The point folded into the nearest of `counts` cells `spacing` apart, centred on the origin (finite repetition).
dvec3 fold(const dvec3& p, const dvec3& spacing, const glm::uvec3& counts) {
    dvec3 q = p;
    for (int i = 0; i < 3; ++i) {
        if (counts[i] <= 1u || !(spacing[i] > 0.0)) continue;
        const double half = 0.5 * double(counts[i] - 1u);
        const double cell = std::clamp(std::floor(p[i] / spacing[i] + half + 0.5), 0.0, double(counts[i] - 1u));
        q[i] = p[i] - spacing[i] * (cell - half);
    }
    return q;
}

// Union, subtraction (a minus b), intersection; smooth forms by the quadratic polynomial smooth minimum (Quilez
// 2013, "Smooth minimum"). `weight`: the share of a's material in the result.
double combine(std::uint32_t op, double a, double b, double k, double& weight) {
    const bool smooth = op >= 3 && k > 0.0;
    switch (op % 3) {
        case 0:
            if (!smooth) {
                weight = a < b ? 1.0 : 0.0;
                return std::min(a, b);
            } else {
                const double h = std::max(k - std::abs(a - b), 0.0) / k;
                weight = std::clamp(0.5 + 0.5 * (b - a) / k, 0.0, 1.0);
                return std::min(a, b) - h * h * k * 0.25;
            }
        case 1: {
            weight = 1.0;
            if (!smooth) return std::max(a, -b);
            const double h = std::max(k - std::abs(a + b), 0.0) / k;
            return std::max(a, -b) + h * h * k * 0.25;
        }
        default:
            if (!smooth) {
                weight = a > b ? 1.0 : 0.0;
                return std::max(a, b);
            } else {
                const double h = std::max(k - std::abs(a - b), 0.0) / k;
                weight = std::clamp(0.5 + 0.5 * (a - b) / k, 0.0, 1.0);
                return std::max(a, b) + h * h * k * 0.25;
            }
    }
}

double tolerance(const dvec3& p) { return kRelativeTolerance * std::max(glm::length(p), 1e-2); }

// Ray parameters where the ray meets the box, clipped to [0, maxDistance]; false when it misses.
bool clip(const dvec3& lo, const dvec3& hi, const dvec3& o, const dvec3& d, double maxDistance, double& t0, double& t1) {
    t0 = 0.0;
    t1 = maxDistance;
    for (int i = 0; i < 3; ++i) {
        if (d[i] == 0.0) {
            if (o[i] < lo[i] || o[i] > hi[i]) return false;
            continue;
        }
        double a = (lo[i] - o[i]) / d[i], b = (hi[i] - o[i]) / d[i];
        if (a > b) std::swap(a, b);
        t0 = std::max(t0, a);
        t1 = std::min(t1, b);
    }
    return t0 <= t1;
}

}  // namespace

SdfField::SdfField(const render::SdfScene& scene) {
    nodes_.reserve(scene.nodes.size());
    for (const render::GpuSdfNode& n : scene.nodes) {
        Node d;
        d.toLocal = glm::dmat4(n.toLocal);
        d.toRender = glm::dmat4(n.toRender);
        d.size = dvec3(n.params);
        d.rounding = n.params.w;
        d.smoothness = n.params.x;
        d.spacing = dvec3(n.repeat);
        d.distanceScale = n.repeat.w;
        d.counts = glm::uvec3((n.info.z & 1023u) + 1u, ((n.info.z >> 10) & 1023u) + 1u, ((n.info.z >> 20) & 1023u) + 1u);
        d.kind = n.info.x;
        d.material = n.info.y;
        nodes_.push_back(d);
    }
    program_ = scene.program;
    for (const render::GpuSdfMaterial& m : scene.materials) {
        Material d;
        d.baseColor = dvec3(m.baseColor);
        d.alpha = m.baseColor.a;
        d.emissive = dvec3(m.emissive);
        d.metallic = std::clamp(double(m.params.x), 0.0, 1.0);
        d.roughness = std::clamp(double(m.params.y), 0.0, 1.0);
        materials_.push_back(d);
    }
    for (const render::GpuSdfRoot& r : scene.roots) {
        Root d;
        d.unbounded = r.boundsMin.w > 0.5f;
        // The extracted bounds are conservative in float; a hair more so the double march is never clipped early.
        const dvec3 pad = 1e-5 * (glm::abs(dvec3(r.boundsMin)) + glm::abs(dvec3(r.boundsMax))) + 1e-9;
        d.boundsMin = dvec3(r.boundsMin) - pad;
        d.boundsMax = dvec3(r.boundsMax) + pad;
        d.first = r.program.x;
        d.count = r.program.y;
        d.castsShadows = r.program.z != 0u;
        roots_.push_back(d);
    }
}

template <bool WithMaterial>
double SdfField::run(std::size_t root, const dvec3& p, Material* material) const {
    // The postfix program (render::SdfScene): leaves push distances, combinations pop two, push/pop point
    // bracket a repeated subtree. Stacks on the thread, reused between calls.
    thread_local std::vector<double> distances;
    thread_local std::vector<Material> blends;
    thread_local std::vector<dvec3> points;
    distances.clear();
    blends.clear();
    points.assign(1, p);
    const Root& r = roots_[root];
    for (std::uint32_t i = r.first; i < r.first + r.count; ++i) {
        const glm::uvec2 ins = program_[i];
        const Node& n = nodes_[ins.y];
        switch (ins.x) {
            case render::kSdfLeaf: {
                const dvec3 local = fold(dvec3(n.toLocal * glm::dvec4(points.back(), 1.0)), n.spacing, n.counts);
                distances.push_back(primitive(n.kind, local, n.size, n.rounding) * n.distanceScale);
                if constexpr (WithMaterial) blends.push_back(n.material < materials_.size() ? materials_[n.material] : Material{});
                break;
            }
            case render::kSdfCombine: {
                if (distances.size() < 2) break;
                const double b = distances.back();
                distances.pop_back();
                double weight = 1.0;
                distances.back() = combine(n.kind - render::kSdfOperationBase, distances.back(), b, n.smoothness, weight);
                if constexpr (WithMaterial) {
                    const Material mb = blends.back();
                    blends.pop_back();
                    Material& ma = blends.back();
                    ma.baseColor = glm::mix(mb.baseColor, ma.baseColor, weight);
                    ma.emissive = glm::mix(mb.emissive, ma.emissive, weight);
                    ma.alpha = glm::mix(mb.alpha, ma.alpha, weight);
                    ma.metallic = glm::mix(mb.metallic, ma.metallic, weight);
                    ma.roughness = glm::mix(mb.roughness, ma.roughness, weight);
                }
                break;
            }
            case render::kSdfPushPoint: {
                const dvec3 local = fold(dvec3(n.toLocal * glm::dvec4(points.back(), 1.0)), n.spacing, n.counts);
                points.push_back(dvec3(n.toRender * glm::dvec4(local, 1.0)));
                break;
            }
            case render::kSdfPopPoint:
                if (points.size() > 1) points.pop_back();
                break;
        }
    }
    if constexpr (WithMaterial) *material = blends.empty() ? Material{} : blends.back();
    return distances.empty() ? kInfinity : distances.back();
}

double SdfField::distance(std::size_t root, const dvec3& p) const { return run<false>(root, p, nullptr); }

double SdfField::march(std::size_t root, const dvec3& o, const dvec3& d, double maxDistance, bool& inside) const {
    const Root& r = roots_[root];
    double t = 0.0, tEnd = std::min(maxDistance, 1e12);
    if (!r.unbounded && !clip(r.boundsMin, r.boundsMax, o, d, tEnd, t, tEnd)) return -1.0;
    const double sign = distance(root, o + d * t) < 0.0 ? -1.0 : 1.0;  // started inside: trace the way out
    inside = sign < 0.0;
    // Sphere tracing with Keinert et al.'s (2014, "Enhanced Sphere Tracing") over-relaxation: a step of
    // omega * radius is kept only while the unbounding spheres at both ends overlap (so the segment between is
    // free); otherwise it is taken back and the march goes on unrelaxed. A sign change brackets the surface.
    double omega = 1.6, radius = sign * distance(root, o + d * t), previousT = t;
    for (int step = 0; step < kMaxSteps && t <= tEnd; ++step) {
        if (radius < 0.0) break;  // passed into the solid between previousT and t: bisect below
        if (radius < tolerance(o + d * t)) return t;
        double next = t + omega * radius;
        double nextRadius = sign * distance(root, o + d * next);
        if (omega > 1.0 && (nextRadius < 0.0 || radius + nextRadius < next - t)) {
            omega = 1.0;
            next = t + radius;
            nextRadius = sign * distance(root, o + d * next);
        }
        previousT = t;
        t = next;
        radius = nextRadius;
    }
    if (!(radius < 0.0) || t > tEnd + tolerance(o + d * tEnd)) return -1.0;
    // The field changes sign on [previousT, t]: bisect in double to rounding.
    double lo = previousT, hi = t;
    for (int i = 0; i < 80 && hi - lo > tolerance(o + d * hi) * 1e-3; ++i) {
        const double mid = 0.5 * (lo + hi);
        (sign * distance(root, o + d * mid) < 0.0 ? hi : lo) = mid;
    }
    return lo;
}

dvec3 SdfField::gradient(std::size_t root, const dvec3& p, double h) const {
    dvec3 g;
    for (int i = 0; i < 3; ++i) {
        dvec3 e(0.0);
        e[i] = h;
        g[i] = distance(root, p + e) - distance(root, p - e);
    }
    const double len = glm::length(g);
    return len > 0.0 ? g / len : dvec3(0.0, 1.0, 0.0);
}

bool SdfField::intersect(const dvec3& origin, const dvec3& direction, double maxDistance, SdfSurface& hit) const {
    double best = maxDistance;
    std::size_t bestRoot = roots_.size();
    bool bestInside = false;
    for (std::size_t i = 0; i < roots_.size(); ++i) {
        bool inside = false;
        const double t = march(i, origin, direction, best, inside);
        if (t > 0.0 && t <= best) {
            best = t;
            bestRoot = i;
            bestInside = inside;
        }
    }
    if (bestRoot == roots_.size()) return false;
    hit.distance = best;
    hit.position = origin + direction * best;
    // Central differences a hundred tolerances wide: rounding of the field (~1e-16 of the position) stays far
    // below the step, and the curvature error (h^2) far below a pixel.
    const dvec3 n = gradient(bestRoot, hit.position, 100.0 * tolerance(hit.position));
    hit.frontFace = !bestInside;
    hit.root = bestRoot;
    hit.normal = bestInside ? -n : n;
    if (glm::dot(hit.normal, direction) > 0.0 && !bestInside) hit.normal = -hit.normal;  // grazing: keep it facing the ray
    Material m;
    run<true>(bestRoot, hit.position, &m);
    hit.baseColor = m.baseColor;
    hit.alpha = m.alpha;
    hit.emissive = m.emissive;
    hit.metallic = m.metallic;
    hit.roughness = m.roughness;
    return true;
}

bool SdfField::occluded(const dvec3& origin, const dvec3& direction, double maxDistance) const {
    for (std::size_t i = 0; i < roots_.size(); ++i) {
        if (!roots_[i].castsShadows) continue;
        bool inside = false;
        if (march(i, origin, direction, maxDistance, inside) > 0.0) return true;
    }
    return false;
}

}  // namespace facet::reference
