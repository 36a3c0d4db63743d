// SDF primitive distances, CPU (render/src/sdf/SdfMath.cpp) and GPU (sdf.glsl through
// debug/sdf_primitive_probe.comp), against two references written here from each solid's geometry: a closed
// form and a brute-force minimum over the surface. Neither shares code or formulas with what it checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <facet/core/Math.hpp>
#include <facet/render/internal/sdf/SdfMath.hpp>

#include "ComputeProbe.hpp"
#include "GlTestContext.hpp"

using namespace facet;

namespace {
class SdfPrimitiveGpuTest : public test::GlTest {};
}  // namespace

// ------------------------------------------------------------------------------------------ primitive references
//
// Each primitive's distance against two references written here from the solid's geometry, in double:
//  (a) a closed form: the distance to the nearest surface point, constructed geometrically, signed by an inside
//      predicate written from the solid's definition;
//  (b) a brute-force minimum over the surface, parametrised as patches and sampled by branch and bound: a cell
//      of parameter space lies within r = Lu du/2 + Lv dv/2 of its centre sample (Lu, Lv bound the
//      parametrisation's derivatives), so a cell whose sample is farther than the best sample found by more than
//      r cannot hold the nearest point and is dropped; the rest are split until r is below the gap h (or the cell
//      budget runs out, which widens h). The true distance then lies in [brute - h, brute].

namespace {

using glm::dvec2;
using glm::dvec3;
constexpr double kPi = 3.14159265358979323846;

double sq(double x) { return x * x; }

struct PrimitiveCase {
    const char* name;
    std::uint32_t kind;  // GpuSdfNode::info.x (ecs::SdfPrimitive order)
    vec3 size;           // as ecs::SdfShape::size
    float rounding;
    vec3 centre, extent;  // a box about the solid, for the random points
};

const PrimitiveCase kPrimitiveCases[] = {
    {"sphere", 0, vec3(0.8f), 0.0f, vec3(0.0f), vec3(0.8f)},
    {"box", 1, vec3(0.5f, 1.0f, 1.5f), 0.0f, vec3(0.0f), vec3(0.5f, 1.0f, 1.5f)},
    {"rounded box", 2, vec3(0.6f, 0.9f, 1.2f), 0.25f, vec3(0.0f), vec3(0.6f, 0.9f, 1.2f)},
    {"rounded box, rounding clamped", 2, vec3(0.6f, 0.9f, 1.2f), 0.8f, vec3(0.0f), vec3(0.6f, 0.9f, 1.2f)},
    {"torus", 3, vec3(1.0f, 0.3f, 0.0f), 0.0f, vec3(0.0f), vec3(1.3f, 0.3f, 1.3f)},
    {"capsule", 4, vec3(0.4f, 1.0f, 0.0f), 0.0f, vec3(0.0f), vec3(0.4f, 1.4f, 0.4f)},
    {"cylinder", 5, vec3(0.7f, 0.9f, 0.0f), 0.0f, vec3(0.0f), vec3(0.7f, 0.9f, 0.7f)},
    {"cone", 6, vec3(1.0f, 2.0f, 0.0f), 0.0f, vec3(0.0f, 1.0f, 0.0f), vec3(1.0f)},
    {"flat cone", 6, vec3(1.5f, 0.4f, 0.0f), 0.0f, vec3(0.0f, 0.2f, 0.0f), vec3(1.5f, 0.2f, 1.5f)},
    {"plane", 7, vec3(1.0f), 0.0f, vec3(0.0f), vec3(2.0f)},
};

// The rounding radius a rounded box is built with: at most its smallest half extent.
double roundingOf(const PrimitiveCase& c) { return std::min({double(c.rounding), double(c.size.x), double(c.size.y), double(c.size.z)}); }

// Inside the solid, from its definition (strictly: surface points are outside).
bool insideByDefinition(const PrimitiveCase& c, const dvec3& p) {
    const dvec3 b(c.size);
    const double radial = std::hypot(p.x, p.z);
    switch (c.kind) {
        case 0: return glm::dot(p, p) < sq(b.x);
        case 1: return std::abs(p.x) < b.x && std::abs(p.y) < b.y && std::abs(p.z) < b.z;
        case 2: {  // the points within the radius of the inner box
            const double r = roundingOf(c);
            return glm::distance(p, glm::clamp(p, -(b - r), b - r)) < r;
        }
        case 3: return sq(radial - b.x) + sq(p.y) < sq(b.y);
        case 4: return sq(radial) + sq(std::max(std::abs(p.y) - b.y, 0.0)) < sq(b.x);  // within r of the Y segment
        case 5: return radial < b.x && std::abs(p.y) < b.y;
        case 6: return p.y > 0.0 && p.y < b.y && radial < b.x * (1.0 - p.y / b.y);  // the radius shrinks linearly
        default: return p.y < 0.0;
    }
}

// The nearest point of a box's surface: outside, the clamped point; inside, the point on the nearest face.
dvec3 nearestOnBox(const dvec3& p, const dvec3& b) {
    if (std::abs(p.x) > b.x || std::abs(p.y) > b.y || std::abs(p.z) > b.z) return glm::clamp(p, -b, b);
    int axis = 0;
    for (int i = 1; i < 3; ++i)
        if (b[i] - std::abs(p[i]) < b[axis] - std::abs(p[axis])) axis = i;
    dvec3 q = p;
    q[axis] = p[axis] < 0.0 ? -b[axis] : b[axis];
    return q;
}

// (a): the signed distance from the nearest surface point, constructed per solid.
double closedFormDistance(const PrimitiveCase& c, const dvec3& p) {
    const dvec3 b(c.size);
    const double sign = insideByDefinition(c, p) ? -1.0 : 1.0;
    const double radial = std::hypot(p.x, p.z);
    switch (c.kind) {
        case 0: {  // the central projection; from the centre every surface point is as near
            const double norm = glm::length(p);
            return sign * glm::distance(p, norm > 0.0 ? p * (b.x / norm) : dvec3(0.0, b.x, 0.0));
        }
        case 1: return sign * glm::distance(p, nearestOnBox(p, b));
        case 2: {  // the rounded box is the inner box grown by r: its signed distance, less r
            const double r = roundingOf(c);
            const dvec3 inner = b - r;
            const bool inInner = std::abs(p.x) < inner.x && std::abs(p.y) < inner.y && std::abs(p.z) < inner.z;
            return (inInner ? -1.0 : 1.0) * glm::distance(p, nearestOnBox(p, inner)) - r;
        }
        case 3: {  // the nearest point of the ring circle (from the axis, all of them), less the tube radius
            const dvec3 ring = radial > 0.0 ? dvec3(p.x, 0.0, p.z) * (b.x / radial) : dvec3(b.x, 0.0, 0.0);
            return glm::distance(p, ring) - b.y;
        }
        case 4: return glm::distance(p, dvec3(0.0, std::clamp(p.y, -b.y, b.y), 0.0)) - b.x;  // nearest on the segment
        case 5: {  // the rectangle [0, R] x [-h, h] in (radial, y): outside, its nearest point; inside, the nearest side
            if (sign < 0.0) return -std::min(b.x - radial, b.y - std::abs(p.y));
            return glm::distance(dvec2(radial, p.y), dvec2(std::min(radial, b.x), std::clamp(p.y, -b.y, b.y)));
        }
        case 6: {  // in (radial, y): the nearest point of the base disc, or of the slanted side from rim to apex
            const dvec2 q(radial, p.y), rim(b.x, 0.0), apex(0.0, b.y);
            const dvec2 onBase(std::min(radial, b.x), 0.0);
            const dvec2 side = apex - rim;
            const dvec2 onSide = rim + side * std::clamp(glm::dot(q - rim, side) / glm::dot(side, side), 0.0, 1.0);
            return sign * std::min(glm::distance(q, onBase), glm::distance(q, onSide));
        }
        default: return p.y;
    }
}

// A surface patch: at(u, v) over [u.x, u.y] x [v.x, v.y]; speed(lo, hi) bounds |d at/du| and |d at/dv| over the
// parameter cell [lo, hi] (per cell, so that where a parametrisation pinches, at poles and disc centres, the
// cells there are known to be small).
struct Patch {
    std::function<dvec3(double, double)> at;
    dvec2 u, v;
    std::function<dvec2(const dvec2&, const dvec2&)> speed;
};

// Constant bounds on the two derivatives.
std::function<dvec2(const dvec2&, const dvec2&)> constantSpeed(double du, double dv) {
    return [=](const dvec2&, const dvec2&) { return dvec2(du, dv); };
}
// The largest sin over [lo, hi], within [0, pi].
double largestSin(double lo, double hi) { return lo <= 0.5 * kPi && hi >= 0.5 * kPi ? 1.0 : std::max(std::sin(lo), std::sin(hi)); }

std::vector<Patch> surfacePatches(const PrimitiveCase& c) {
    const dvec3 b(c.size);
    std::vector<Patch> patches;
    // A sphere's zone (polar angle t in [t0, t1], azimuth f in [0, 2 pi]) about `centre`, the pole along +Y or -Y.
    auto zone = [&](const dvec3& centre, double r, double pole, double t0, double t1) {
        patches.push_back({[=](double t, double f) {
                               return centre + r * dvec3(std::sin(t) * std::cos(f), pole * std::cos(t), std::sin(t) * std::sin(f));
                           },
                           {t0, t1}, {0.0, 2.0 * kPi},
                           [r](const dvec2& lo, const dvec2& hi) { return dvec2(r, r * largestSin(lo.x, hi.x)); }});
    };
    // A disc of radius r at height y (radius rho, azimuth f).
    auto disc = [&](double r, double y) {
        patches.push_back({[y](double rho, double f) { return dvec3(rho * std::cos(f), y, rho * std::sin(f)); },
                           {0.0, r}, {0.0, 2.0 * kPi},
                           [](const dvec2&, const dvec2& hi) { return dvec2(1.0, hi.x); }});
    };
    // A cylinder's side of radius r over y in [-h, h] (azimuth f, height y).
    auto side = [&](double r, double h) {
        patches.push_back({[r](double f, double y) { return dvec3(r * std::cos(f), y, r * std::sin(f)); }, {0.0, 2.0 * kPi}, {-h, h},
                           constantSpeed(r, 1.0)});
    };
    switch (c.kind) {
        case 0: zone(dvec3(0.0), b.x, 1.0, 0.0, kPi); break;
        case 1:
        case 2: {
            // Faces of the inner box pushed out by r, quarter cylinders along its edges, eighth spheres at its corners.
            const double r = c.kind == 2 ? roundingOf(c) : 0.0;
            const dvec3 inner = b - r;
            for (int a = 0; a < 3; ++a) {
                const int e = (a + 1) % 3, f = (a + 2) % 3;
                for (double s : {-1.0, 1.0}) {
                    patches.push_back({[=](double u, double v) {
                                           dvec3 q;
                                           q[a] = s * (inner[a] + r);
                                           q[e] = u;
                                           q[f] = v;
                                           return q;
                                       },
                                       {-inner[e], inner[e]}, {-inner[f], inner[f]}, constantSpeed(1.0, 1.0)});
                    if (r == 0.0) continue;
                    for (double s2 : {-1.0, 1.0})
                        patches.push_back({[=](double u, double t) {
                                               dvec3 q;
                                               q[a] = u;
                                               q[e] = s * (inner[e] + r * std::cos(t));
                                               q[f] = s2 * (inner[f] + r * std::sin(t));
                                               return q;
                                           },
                                           {-inner[a], inner[a]}, {0.0, 0.5 * kPi}, constantSpeed(1.0, r)});
                }
            }
            if (r > 0.0)
                for (int k = 0; k < 8; ++k) {
                    const dvec3 s((k & 1) ? 1.0 : -1.0, (k & 2) ? 1.0 : -1.0, (k & 4) ? 1.0 : -1.0);
                    patches.push_back({[=](double t, double f) {
                                           return s * (inner + r * dvec3(std::sin(t) * std::cos(f), std::cos(t), std::sin(t) * std::sin(f)));
                                       },
                                       {0.0, 0.5 * kPi}, {0.0, 0.5 * kPi},
                                       [r](const dvec2& lo, const dvec2& hi) { return dvec2(r, r * largestSin(lo.x, hi.x)); }});
                }
            break;
        }
        case 3:
            patches.push_back({[R = b.x, r = b.y](double u, double v) {
                                   return dvec3((R + r * std::cos(v)) * std::cos(u), r * std::sin(v), (R + r * std::cos(v)) * std::sin(u));
                               },
                               {0.0, 2.0 * kPi}, {0.0, 2.0 * kPi}, constantSpeed(b.x + b.y, b.y)});
            break;
        case 4:
            side(b.x, b.y);
            zone(dvec3(0.0, b.y, 0.0), b.x, 1.0, 0.0, 0.5 * kPi);
            zone(dvec3(0.0, -b.y, 0.0), b.x, -1.0, 0.0, 0.5 * kPi);
            break;
        case 5:
            side(b.x, b.y);
            disc(b.x, b.y);
            disc(b.x, -b.y);
            break;
        case 6:
            disc(b.x, 0.0);
            // The side from the apex (s = 0) to the rim (s = 1).
            patches.push_back({[r = b.x, h = b.y](double s, double f) {
                                   return dvec3(r * s * std::cos(f), h * (1.0 - s), r * s * std::sin(f));
                               },
                               {0.0, 1.0}, {0.0, 2.0 * kPi},
                               [r = b.x, h = b.y](const dvec2&, const dvec2& hi) { return dvec2(std::hypot(r, h), r * hi.x); }});
            break;
        default: break;  // the plane: unbounded, no patches
    }
    return patches;
}

// (b): the unsigned distance from p to the sampled surface and the gap h: the true distance is in [distance - h,
// distance]. Cells are refined until their radius is below h = `relativeGap` times the distance (at least
// `nearest`), or a level would exceed the cell budget. (A relative gap keeps the cost about constant: the cells
// left near a nearest point at distance d number about 4 pi d / h.)
struct BruteForce {
    double distance = std::numeric_limits<double>::max();
    double gap = 0.0;
    bool widened = false;  // the cell budget stopped the refinement short of the target gap
};
BruteForce bruteForceDistance(const std::vector<Patch>& patches, const dvec3& p, double relativeGap, double nearest) {
    struct Cell {
        const Patch* patch;
        dvec2 centre, half;
        double distance;
    };
    constexpr double kStart = 0.1;  // metres
    constexpr std::size_t kCellBudget = 40000;
    BruteForce result;
    std::vector<Cell> cells, next;
    auto sample = [&](const Patch* patch, const dvec2& centre, const dvec2& half) {
        const double d = glm::distance(p, patch->at(centre.x, centre.y));
        result.distance = std::min(result.distance, d);
        next.push_back({patch, centre, half, d});
    };
    for (const Patch& patch : patches) {  // start with cells about kStart across on the surface
        auto cellsAcross = [](double length) { return std::clamp(int(std::ceil(length / kStart)), 1, 64); };
        const dvec2 speed = patch.speed(dvec2(patch.u.x, patch.v.x), dvec2(patch.u.y, patch.v.y));
        const int nu = cellsAcross(speed.x * (patch.u.y - patch.u.x)), nv = cellsAcross(speed.y * (patch.v.y - patch.v.x));
        const dvec2 half((patch.u.y - patch.u.x) / (2.0 * nu), (patch.v.y - patch.v.x) / (2.0 * nv));
        for (int i = 0; i < nu; ++i)
            for (int j = 0; j < nv; ++j)
                sample(&patch, dvec2(patch.u.x + (2 * i + 1) * half.x, patch.v.x + (2 * j + 1) * half.y), half);
    }
    const double gapTarget = relativeGap * std::max(result.distance, nearest);
    result.gap = gapTarget;
    while (!next.empty()) {
        cells.swap(next);
        next.clear();
        std::vector<const Cell*> open;
        double widest = 0.0;
        for (const Cell& c : cells) {
            const dvec2 speed = c.patch->speed(c.centre - c.half, c.centre + c.half);
            const double radius = speed.x * c.half.x + speed.y * c.half.y;
            if (c.distance - radius > result.distance || radius <= gapTarget) continue;  // cannot be nearer, or fine enough
            open.push_back(&c);
            widest = std::max(widest, radius);
        }
        if (open.size() * 4 > kCellBudget) {  // stop here: the nearest point is within `widest` of a sample
            result.gap = std::max(gapTarget, widest);
            result.widened = true;
            break;
        }
        for (const Cell* c : open) {
            // Split the longer side (both when they are within 2x), so that cells stay about square on the surface.
            const dvec2 speed = c->patch->speed(c->centre - c->half, c->centre + c->half);
            const double au = speed.x * c->half.x, av = speed.y * c->half.y;
            const int nu = au * 2.0 >= av ? 2 : 1, nv = av * 2.0 >= au ? 2 : 1;
            const dvec2 half(c->half.x / nu, c->half.y / nv);
            for (int i = 0; i < nu; ++i)
                for (int j = 0; j < nv; ++j)
                    sample(c->patch, c->centre - c->half + half * dvec2(2 * i + 1, 2 * j + 1), half);
        }
    }
    return result;
}

// A few hundred points per primitive: throughout a box half again as large as the solid, near the surface (0 to
// 5 cm off a random surface point, in a random direction), on the axes through the solid's centre, at the
// origin and the centre, and 10 to 40 m away.
std::vector<vec3> primitiveProbePoints(const PrimitiveCase& c, std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f), unit(0.0f, 1.0f);
    std::normal_distribution<float> gauss;
    auto direction = [&] {
        vec3 d(0.0f);
        while (glm::length(d) < 1e-3f) d = vec3(gauss(rng), gauss(rng), gauss(rng));
        return glm::normalize(d);
    };
    std::vector<vec3> points;
    for (int i = 0; i < 150; ++i) points.push_back(c.centre + 1.5f * c.extent * vec3(u(rng), u(rng), u(rng)));
    const std::vector<Patch> patches = surfacePatches(c);
    for (int i = 0; i < 90; ++i) {
        const float offset = i % 9 == 0 ? 0.0f : 0.05f * std::pow(10.0f, -4.0f * unit(rng));
        if (patches.empty()) {  // the plane
            points.push_back(vec3(2.0f * u(rng), 0.0f, 2.0f * u(rng)) + offset * direction());
            continue;
        }
        const Patch& patch = patches[std::size_t(i) % patches.size()];
        const dvec3 at = patch.at(glm::mix(patch.u.x, patch.u.y, double(unit(rng))), glm::mix(patch.v.x, patch.v.y, double(unit(rng))));
        points.push_back(vec3(at) + offset * direction());
    }
    for (int i = 0; i < 30; ++i) {
        vec3 p = c.centre;
        p[i % 3] += 1.5f * c.extent[i % 3] * u(rng);
        points.push_back(p);
    }
    points.push_back(vec3(0.0f));
    points.push_back(c.centre);
    for (int i = 0; i < 12; ++i) points.push_back(direction() * (10.0f + 30.0f * unit(rng)));
    return points;
}

// The references at one point, and the point.
struct PrimitiveReference {
    vec3 p;
    double closedForm;
    bool inside;
    BruteForce brute;  // distance max(): not computed (the plane)
};

// References for every case, computed once (the brute force takes a while) and shared by the CPU and GPU tests.
const std::vector<std::vector<PrimitiveReference>>& primitiveReferences() {
    static const std::vector<std::vector<PrimitiveReference>> references = [] {
        std::vector<std::vector<PrimitiveReference>> all;
        std::uint32_t seed = 17;
        for (const PrimitiveCase& c : kPrimitiveCases) {
            const std::vector<Patch> patches = surfacePatches(c);
            std::vector<PrimitiveReference>& refs = all.emplace_back();
            for (const vec3& p : primitiveProbePoints(c, seed++)) {
                PrimitiveReference r{p, closedFormDistance(c, dvec3(p)), insideByDefinition(c, dvec3(p)), {}};
                if (!patches.empty()) r.brute = bruteForceDistance(patches, dvec3(p), 2e-3, 0.05);
                refs.push_back(r);
            }
        }
        return all;
    }();
    return references;
}

// Worst errors of one primitive's distances against its references, each relative to max(1 m, |p|) (float
// rounding grows with the coordinates: at 40 m an ulp is 4e-6 m).
struct PrimitiveErrors {
    double closedForm = 0.0;   // |sdf - (a)|
    double aboveBrute = -1.0;  // |sdf| - brute: the brute force is never below the true distance
    double belowBrute = -1.0;  // (brute - h) - |sdf|
    double relativeGap = 0.0;  // the largest h / max(d, 5 cm)
    double nearGap = 0.0;      // the largest h within 5 cm of the surface
    std::size_t widened = 0;   // points whose h the cell budget widened
    double referencesApart = 0.0;  // the closed form outside [brute - h, brute]: a check of the references
    std::size_t signsChecked = 0, signsWrong = 0;
};

PrimitiveErrors primitiveErrors(const std::vector<PrimitiveReference>& refs, const std::vector<float>& distances) {
    PrimitiveErrors e;
    for (std::size_t i = 0; i < refs.size(); ++i) {
        const PrimitiveReference& r = refs[i];
        const double scale = std::max(1.0, double(glm::length(r.p))), d = distances[i];
        e.closedForm = std::max(e.closedForm, std::abs(d - r.closedForm) / scale);
        if (r.brute.distance == std::numeric_limits<double>::max()) {  // the plane: its sign off the surface
            if (std::abs(r.closedForm) > 1e-5 * scale) {
                ++e.signsChecked;
                e.signsWrong += (d < 0.0) != r.inside;
            }
            continue;
        }
        e.aboveBrute = std::max(e.aboveBrute, (std::abs(d) - r.brute.distance) / scale);
        e.belowBrute = std::max(e.belowBrute, (r.brute.distance - r.brute.gap - std::abs(d)) / scale);
        const double relative = r.brute.gap / std::max(r.brute.distance, 0.05);
        e.relativeGap = std::max(e.relativeGap, relative);
        e.widened += r.brute.widened;
        if (r.brute.distance < 0.05) e.nearGap = std::max(e.nearGap, r.brute.gap);
        e.referencesApart = std::max({e.referencesApart, std::abs(r.closedForm) - r.brute.distance,
                                      r.brute.distance - r.brute.gap - std::abs(r.closedForm)});
        // The sign, wherever the point is clearly off the surface.
        if (r.brute.distance - r.brute.gap > 1e-5 * scale) {
            ++e.signsChecked;
            e.signsWrong += (d < 0.0) != r.inside;
        }
    }
    return e;
}

// The bounds every primitive meets, on the CPU and on the GPU.
void expectWithinBounds(const PrimitiveCase& c, const PrimitiveErrors& e) {
    EXPECT_EQ(e.signsWrong, 0u) << c.name;
    // Float rounding, relative to max(1 m, |p|); measured worst per primitive 5.6e-8 (box) to 1.02e-7 (rounded
    // box, rounding clamped).
    EXPECT_LT(e.closedForm, 2e-7) << c.name;
    // Never above the brute-force distance but by rounding (measured worst 5.7e-8, torus), and never below it by
    // the gap (measured: at least 3.1e-5 inside that end, rounded box).
    EXPECT_LT(e.aboveBrute, 1e-7) << c.name;
    EXPECT_LT(e.belowBrute, 0.0) << c.name;
}

void printPrimitiveErrors(const char* where, const PrimitiveCase& c, std::size_t points, const PrimitiveErrors& e) {
    if (e.aboveBrute < -0.5) {  // no brute force (the plane)
        std::printf("SDF %s %-30s %zu points: closed form worst %.2e; %zu signs checked, %zu wrong\n", where, c.name, points,
                    e.closedForm, e.signsChecked, e.signsWrong);
        return;
    }
    std::printf("SDF %s %-30s %zu points: closed form worst %.2e; brute force: above %.2e, below %.2e (h up to %.1e of "
                "max(d, 5 cm), %zu points widened by the cell budget; within 5 cm, h up to %.1e m); %zu signs checked, %zu wrong\n",
                where, c.name, points, e.closedForm, e.aboveBrute, e.belowBrute, e.relativeGap, e.widened, e.nearGap,
                e.signsChecked, e.signsWrong);
}

}  // namespace

TEST(SdfMath, PrimitiveDistancesMatchClosedFormsAndBruteForce) {
    double worst = 0.0, worstAbove = -1.0, worstBelow = -1.0, worstApart = 0.0;
    for (std::size_t k = 0; k < std::size(kPrimitiveCases); ++k) {
        const PrimitiveCase& c = kPrimitiveCases[k];
        const std::vector<PrimitiveReference>& refs = primitiveReferences()[k];
        std::vector<float> distances;
        for (const PrimitiveReference& r : refs) distances.push_back(render::sdf::primitiveDistance(c.kind, r.p, c.size, c.rounding));
        const PrimitiveErrors e = primitiveErrors(refs, distances);
        printPrimitiveErrors("CPU", c, refs.size(), e);
        // The references against each other (measured: at most 1.1e-16 m apart).
        EXPECT_LT(e.referencesApart, 1e-12) << c.name << ": the two references disagree";
        worstApart = std::max(worstApart, e.referencesApart);
        EXPECT_GT(e.signsChecked, refs.size() * 3 / 4) << c.name;
        expectWithinBounds(c, e);
        worst = std::max(worst, e.closedForm);
        worstAbove = std::max(worstAbove, e.aboveBrute);
        worstBelow = std::max(worstBelow, e.belowBrute);
    }
    std::printf("SDF CPU primitives: worst closed-form error %.2e; brute force: worst above %.2e, below %.2e; references at most "
                "%.1e apart\n", worst, worstAbove, worstBelow, worstApart);
    // Spot checks on the cone's slant and apex.
    EXPECT_NEAR(render::sdf::primitiveDistance(6, vec3(0.5f, 1.0f, 0.0f), vec3(1.0f, 2.0f, 0.0f), 0.0f), 0.0f, 1e-6f) << "on the slant";
    EXPECT_NEAR(render::sdf::primitiveDistance(6, vec3(0.0f, 3.0f, 0.0f), vec3(1.0f, 2.0f, 0.0f), 0.0f), 1.0f, 1e-6f) << "above the apex";
}

TEST_F(SdfPrimitiveGpuTest, PrimitiveDistancesMatchClosedFormsAndBruteForce) {
    // sdfPrimitive in sdf.glsl at the CPU test's points, through debug/sdf_primitive_probe.comp.
    struct ProbeSample {
        vec4 point;  // xyz, w rounding
        vec4 size;
        glm::uvec4 kind;
    };
    std::vector<ProbeSample> samples;
    for (std::size_t k = 0; k < std::size(kPrimitiveCases); ++k)
        for (const PrimitiveReference& r : primitiveReferences()[k])
            samples.push_back({vec4(r.p, kPrimitiveCases[k].rounding), vec4(kPrimitiveCases[k].size, 0.0f),
                               glm::uvec4(kPrimitiveCases[k].kind, 0, 0, 0)});
    const std::vector<vec4> results = test::runComputeProbe("debug/sdf_primitive_probe.comp", samples, 1);
    ASSERT_EQ(results.size(), samples.size());
    std::size_t next = 0;
    double worst = 0.0, worstAbove = -1.0, worstBelow = -1.0;
    for (std::size_t k = 0; k < std::size(kPrimitiveCases); ++k) {
        const PrimitiveCase& c = kPrimitiveCases[k];
        const std::vector<PrimitiveReference>& refs = primitiveReferences()[k];
        std::vector<float> distances;
        for (std::size_t i = 0; i < refs.size(); ++i) distances.push_back(results[next++].x);
        const PrimitiveErrors e = primitiveErrors(refs, distances);
        printPrimitiveErrors("GPU", c, refs.size(), e);
        expectWithinBounds(c, e);  // the same bounds as on the CPU (llvmpipe measures the same worst values)
        worst = std::max(worst, e.closedForm);
        worstAbove = std::max(worstAbove, e.aboveBrute);
        worstBelow = std::max(worstBelow, e.belowBrute);
    }
    std::printf("SDF GPU primitives: worst closed-form error %.2e; brute force: worst above %.2e, below %.2e\n", worst, worstAbove,
                worstBelow);
}
