#pragma once
// The SDF maths on the CPU, mirroring render/shaders/include/sdf.glsl line for line: primitive distances, finite
// domain repetition, (smooth) combinations and the postfix program interpreter. Extraction uses it for bounds
// and scales, tests as the reference the GPU is checked against.
//
// Distance formulas are the exact Euclidean distances to each solid (derivations in the comments of sdf.glsl;
// the catalogue follows Quilez, "Distance functions", iquilezles.org/articles/distfunctions). The smooth
// operations are the quadratic polynomial smooth minimum (Quilez 2013, "Smooth minimum"), which is 1-Lipschitz
// for 1-Lipschitz inputs, so smooth results stay safe to sphere trace.
#include <cstdint>
#include <utility>

#include <facet/core/Math.hpp>
#include <facet/render/RenderWorld.hpp>

namespace facet::render::sdf {

// Distance in the primitive's own space; `kind` as GpuSdfNode::info.x, `size` and `rounding` as ecs::SdfShape.
float primitiveDistance(std::uint32_t kind, const vec3& p, const vec3& size, float rounding);
// The point folded into the nearest of `counts` cells `spacing` apart, centred on the origin.
vec3 repeatPoint(const vec3& p, const vec3& spacing, const glm::uvec3& counts);
glm::uvec3 unpackRepeatCounts(std::uint32_t packed);
std::uint32_t packRepeatCounts(int x, int y, int z);
// Combination of a (the earlier children) with b by operation `op` (0..5, ecs::SdfOperation order), smoothness k.
// `weight` receives how much of the result's material comes from a (1) rather than b (0).
float combine(std::uint32_t op, float a, float b, float k, float& weight);

// The smallest singular value of m's linear part: a distance in the node's space times this bounds the
// render-space distance from below, for any scale, non-uniform or sheared.
float smallestSingularValue(const mat4& m);

// Distance from render-space point p to root `root` of `scene`, in metres.
float evaluate(const SdfScene& scene, std::size_t root, const vec3& p);
// The same, with the material at p (smooth operations blend it).
float evaluate(const SdfScene& scene, std::size_t root, const vec3& p, GpuSdfMaterial& material);

// Local-space bounds of a primitive (half extents about its origin; the cone spans y in [0, height]) before
// repetition; false for the unbounded plane.
bool primitiveBounds(std::uint32_t kind, const vec3& size, vec3& min, vec3& max);

// Sphere tracing of one root along origin + t dir (dir unit) from tMin to tMax, with over-relaxation
// (Keinert et al. 2014) when `relaxation` > 1: returns the hit distance or a negative value. `pixelAngle` is
// the half-angle of a pixel's cone: a hit is a distance below t * pixelAngle.
struct MarchSettings {
    int maxSteps = 128;
    float pixelAngle = 1e-3f;
    float relaxation = 1.6f;
};
float march(const SdfScene& scene, std::size_t root, const vec3& origin, const vec3& dir, float tMin, float tMax,
            const MarchSettings& settings, int* steps = nullptr);

}  // namespace facet::render::sdf
