// Signed distance fields: the scene's SDF roots as postfix programs over nodes (RenderWorld.hpp SdfScene; the
// C++ mirror is render/src/sdf/SdfMath.cpp, which tests check this against). Needs SDF_STACK (distance stack
// depth) and SDF_POINTS (point stack depth) defines; SDF_MATERIAL adds the material-blending interpreter.
//
// Primitive distances are exact Euclidean distances to the solids (catalogue after Quilez, "Distance
// functions"); each is written here from its geometry:
//   box: per-axis excess q = |p| - b; outside, the length of q's positive part; inside, the largest (negative) q.
//   rounded box: a box shrunk by the radius, inflated by it.  torus: distance to the ring circle minus the tube.
//   capsule: distance to the Y segment minus the radius.  cylinder: the box distance in (radial, axial).
//   cone: in the (radial, y) half plane the solid is the triangle (0,0) (r,0) (0,h); distance to its base and
//   slanted edges (the axis edge is interior to the revolved solid), negative inside.
// Smooth operations: the quadratic polynomial smooth minimum (Quilez 2013), 1-Lipschitz like its inputs.

#include "layouts.glsl"
// GpuSdfNode, GpuSdfRoot, GpuSdfMaterial and the SDF_* opcodes come from layouts.glsl.
layout(std430, binding = SSBO_SDF_NODES) readonly buffer SdfNodes { GpuSdfNode sdfNodes[]; };
layout(std430, binding = SSBO_SDF_PROGRAM) readonly buffer SdfProgram { uvec2 sdfProgram[]; };
layout(std430, binding = SSBO_SDF_ROOTS) readonly buffer SdfRoots { GpuSdfRoot sdfRoots[]; };
layout(std430, binding = SSBO_SDF_MATERIALS) readonly buffer SdfMaterials { GpuSdfMaterial sdfMaterials[]; };

const int SDF_REFINEMENT_STEPS = 4;  // as render/src/sdf/SdfMath.cpp march()

float sdfBox(vec3 p, vec3 b) {
    vec3 q = abs(p) - b;
    return length(max(q, vec3(0.0))) + min(max(q.x, max(q.y, q.z)), 0.0);
}

float sdfSegment2(vec2 q, vec2 a, vec2 b) {
    vec2 ab = b - a;
    float t = clamp(dot(q - a, ab) / dot(ab, ab), 0.0, 1.0);
    return length(q - (a + ab * t));
}

float sdfPrimitive(uint kind, vec3 p, vec3 size, float rounding) {
    if (kind == 0u) return length(p) - size.x;
    if (kind == 1u) return sdfBox(p, size);
    if (kind == 2u) {
        float r = min(rounding, min(size.x, min(size.y, size.z)));
        return sdfBox(p, size - vec3(r)) - r;
    }
    if (kind == 3u) return length(vec2(length(p.xz) - size.x, p.y)) - size.y;
    if (kind == 4u) return length(p - vec3(0.0, clamp(p.y, -size.y, size.y), 0.0)) - size.x;
    if (kind == 5u) {
        vec2 d = vec2(length(p.xz) - size.x, abs(p.y) - size.y);
        return min(max(d.x, d.y), 0.0) + length(max(d, vec2(0.0)));
    }
    if (kind == 6u) {
        vec2 q = vec2(length(p.xz), p.y);
        float r = size.x, h = size.y;
        float d = min(sdfSegment2(q, vec2(0.0), vec2(r, 0.0)), sdfSegment2(q, vec2(r, 0.0), vec2(0.0, h)));
        bool inside = q.y >= 0.0 && q.x * h + q.y * r <= r * h;
        return inside ? -d : d;
    }
    return p.y;  // plane
}

uvec3 sdfRepeatCounts(uint counts) {
    return uvec3((counts & 1023u) + 1u, ((counts >> 10) & 1023u) + 1u, ((counts >> 20) & 1023u) + 1u);
}

vec3 sdfRepeat(vec3 p, vec3 spacing, uint packedCounts) {
    if (packedCounts == 0u) return p;
    vec3 counts = vec3(sdfRepeatCounts(packedCounts));
    vec3 half_ = 0.5 * (counts - 1.0);
    vec3 cell = clamp(floor(p / spacing + half_ + 0.5), vec3(0.0), counts - 1.0);
    return mix(p, p - spacing * (cell - half_), greaterThan(counts, vec3(1.0)));
}

// Combines a with b; `weight` is the share of a's material in the result.
float sdfCombine(uint op, float a, float b, float k, out float weight) {
    bool smooth_ = op >= 3u && k > 0.0;
    uint base = op % 3u;
    if (base == 0u) {
        weight = a < b ? 1.0 : 0.0;
        if (!smooth_) return min(a, b);
        float h = max(k - abs(a - b), 0.0) / k;
        weight = clamp(0.5 + 0.5 * (b - a) / k, 0.0, 1.0);
        return min(a, b) - h * h * k * 0.25;
    }
    if (base == 1u) {
        weight = 1.0;
        if (!smooth_) return max(a, -b);
        float h = max(k - abs(a + b), 0.0) / k;
        return max(a, -b) + h * h * k * 0.25;
    }
    weight = a > b ? 1.0 : 0.0;
    if (!smooth_) return max(a, b);
    float h = max(k - abs(a - b), 0.0) / k;
    weight = clamp(0.5 + 0.5 * (a - b) / k, 0.0, 1.0);
    return max(a, b) + h * h * k * 0.25;
}

float sdfLeaf(GpuSdfNode n, vec3 p) {
    vec3 local = (n.toLocal * vec4(p, 1.0)).xyz;
    local = sdfRepeat(local, n.repeat.xyz, n.info.z);
    return sdfPrimitive(n.info.x, local, n.params.xyz, n.params.w) * n.repeat.w;
}

vec3 sdfFoldPoint(GpuSdfNode n, vec3 p) {
    vec3 local = sdfRepeat((n.toLocal * vec4(p, 1.0)).xyz, n.repeat.xyz, n.info.z);
    return (n.toRender * vec4(local, 1.0)).xyz;
}

#ifdef SDF_GENERATED
// Distance from render-space p to root r, generated for this scene's tree (render/src/sdf/SdfCodegen.cpp).
SDF_GENERATED_CODE
#else
// Distance from render-space p to root r: the node-buffer interpreter.
float sdfDistance(uint r, vec3 p) {
    float stack[SDF_STACK];
    vec3 points[SDF_POINTS];
    int top = -1, pointTop = 0;
    points[0] = p;
    uint first = sdfRoots[r].program.x, count = sdfRoots[r].program.y;
    for (uint i = first; i < first + count; ++i) {
        uvec2 ins = sdfProgram[i];
        if (ins.x == SDF_LEAF) {
            stack[++top] = sdfLeaf(sdfNodes[ins.y], points[pointTop]);
        } else if (ins.x == SDF_COMBINE) {
            float weight;
            GpuSdfNode n = sdfNodes[ins.y];
            stack[top - 1] = sdfCombine(n.info.x - SDF_OPERATION_BASE, stack[top - 1], stack[top], n.params.x, weight);
            --top;
        } else if (ins.x == SDF_PUSH_POINT) {
            vec3 folded = sdfFoldPoint(sdfNodes[ins.y], points[pointTop]);
            points[++pointTop] = folded;
        } else {
            --pointTop;
        }
    }
    return stack[0];
}
#endif

#ifdef SDF_MATERIAL
// The same walk, blending materials as the operations blend distances.
GpuSdfMaterial sdfSurfaceMaterial(uint r, vec3 p) {
    float stack[SDF_STACK];
    GpuSdfMaterial materials[SDF_STACK];
    vec3 points[SDF_POINTS];
    int top = -1, pointTop = 0;
    points[0] = p;
    uint first = sdfRoots[r].program.x, count = sdfRoots[r].program.y;
    for (uint i = first; i < first + count; ++i) {
        uvec2 ins = sdfProgram[i];
        GpuSdfNode n = sdfNodes[ins.y];
        if (ins.x == SDF_LEAF) {
            ++top;
            stack[top] = sdfLeaf(n, points[pointTop]);
            materials[top] = sdfMaterials[n.info.y];
        } else if (ins.x == SDF_COMBINE) {
            float weight;
            stack[top - 1] = sdfCombine(n.info.x - SDF_OPERATION_BASE, stack[top - 1], stack[top], n.params.x, weight);
            materials[top - 1].baseColor = mix(materials[top].baseColor, materials[top - 1].baseColor, weight);
            materials[top - 1].emissive = mix(materials[top].emissive, materials[top - 1].emissive, weight);
            materials[top - 1].params = mix(materials[top].params, materials[top - 1].params, weight);
            --top;
        } else if (ins.x == SDF_PUSH_POINT) {
            vec3 folded = sdfFoldPoint(n, points[pointTop]);
            points[++pointTop] = folded;
        } else {
            --pointTop;
        }
    }
    return materials[0];
}
#endif

// Ray against a root's bounds grown by `grow` metres: the entry and exit distances (entry > exit: missed).
vec2 sdfRootInterval(uint r, vec3 origin, vec3 dir, float grow) {
    GpuSdfRoot root = sdfRoots[r];
    if (root.boundsMin.w > 0.5) return vec2(0.0, 3.0e38);
    vec3 inv = 1.0 / mix(dir, vec3(1e-30), lessThan(abs(dir), vec3(1e-30)));
    vec3 t0 = (root.boundsMin.xyz - grow - origin) * inv, t1 = (root.boundsMax.xyz + grow - origin) * inv;
    vec3 lo = min(t0, t1), hi = max(t0, t1);
    return vec2(max(lo.x, max(lo.y, lo.z)), min(hi.x, min(hi.y, hi.z)));
}

// Sphere tracing with over-relaxation (Keinert et al. 2014, "Enhanced Sphere Tracing", listing 2), as
// render/src/sdf/SdfMath.cpp march(): returns the hit distance, or -1.
float sdfMarch(uint r, vec3 origin, vec3 dir, float tMin, float tMax, int maxSteps, float pixelAngle, float relaxation) {
    float omega = relaxation, t = tMin, stepLength = 0.0, previousRadius = 0.0;
    float bestT = tMin, bestError = 3.0e38;
    float sign_ = sdfDistance(r, origin + dir * tMin) < 0.0 ? -1.0 : 1.0;  // starting inside: trace the exit
    for (int i = 0; i < maxSteps; ++i) {
        float signedRadius = sign_ * sdfDistance(r, origin + dir * t);
        float radius = abs(signedRadius);
        bool fail = omega > 1.0 && radius + previousRadius < stepLength;
        if (fail) {
            stepLength -= omega * stepLength;
            omega = 1.0;
        } else {
            stepLength = signedRadius * omega;
        }
        previousRadius = radius;
        float error = radius / max(t, 1e-6);
        if (!fail && error < bestError) {
            bestT = t;
            bestError = error;
        }
        if ((!fail && error < pixelAngle) || t > tMax) break;
        t += stepLength;
    }
    if (!(bestError < pixelAngle && bestT <= tMax)) return -1.0;
    // Within a pixel footprint of the surface is 1 / cos(incidence) footprints of depth: secant steps on the
    // field along the ray close it, each limited to 64 footprints (SdfMath.cpp march() explains).
    for (int k = 0; k < SDF_REFINEMENT_STEPS; ++k) {
        float footprint = pixelAngle * bestT;
        float d0 = sign_ * sdfDistance(r, origin + dir * bestT);
        if (abs(d0) < 1e-3 * footprint) break;
        float delta = 0.5 * footprint;
        float slope = (sign_ * sdfDistance(r, origin + dir * (bestT + delta)) - d0) / delta;
        if (!(slope < -1e-3)) break;
        bestT += clamp(-d0 / slope, -64.0 * footprint, 64.0 * footprint);
    }
    return bestT;
}

// Unit normal from four taps on a tetrahedron (Quilez, "Normals for an SDF"): the gradient from 4 evaluations
// instead of central differences' 6; h about a pixel's footprint.
vec3 sdfNormal(uint r, vec3 p, float h) {
    const vec2 k = vec2(1.0, -1.0);
    vec3 g = k.xyy * sdfDistance(r, p + k.xyy * h) + k.yyx * sdfDistance(r, p + k.yyx * h) +
             k.yxy * sdfDistance(r, p + k.yxy * h) + k.xxx * sdfDistance(r, p + k.xxx * h);
    float len = length(g);
    return len > 0.0 ? g / len : vec3(0.0, 1.0, 0.0);
}

// Ambient occlusion from the field along the normal (Evans 2006, "Fast approximations for global illumination
// on dynamic scenes"): how far the field falls short of the sample distances, weighted down with distance.
float sdfOcclusion(uint r, vec3 p, vec3 n) {
    float occlusion = 0.0, weight = 1.0;
    for (int i = 1; i <= 5; ++i) {
        float h = 0.04 * float(i);
        occlusion += weight * max(h - sdfDistance(r, p + n * h), 0.0);
        weight *= 0.6;
    }
    return clamp(1.0 - 4.0 * occlusion, 0.0, 1.0);
}
