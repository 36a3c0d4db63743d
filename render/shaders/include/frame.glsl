// Per-frame data and the light list (facet/render/GpuLayouts.hpp).
#include "layouts.glsl"

// FrameData (uView, uProjection, uViewProjection, uCameraPositionExposure, uCounts), GpuLight and the LIGHT_*,
// FALLOFF_* and SHADING_* constants come from layouts.glsl.
layout(std430, binding = SSBO_LIGHTS) readonly buffer LightList {
    GpuLight lights[];
};

// View-space surface point of a pixel of a `size` target from reversed-Z infinite depth (> 0): depth = near /
// distance along -Z, near = projection[3][2] (as render/src/clusters/ClusterGrid.hpp's surfacePoint).
vec3 surfacePoint(ivec2 pixel, vec2 size, float depth) {
    float distance = uProjection[3][2] / depth;
    // + projection[2].xy: an off-centre projection (TAA's jitter, a lens view's shear) moves every pixel's ray.
    vec2 ndc = (vec2(pixel) + 0.5) / size * 2.0 - 1.0 + vec2(uProjection[2][0], uProjection[2][1]);
    return vec3(ndc.x / uProjection[0][0], ndc.y / uProjection[1][1], -1.0) * distance;
}

// View space -> world (render) space: uView is a rotation and a translation.
vec3 viewToWorld(vec3 viewPosition) { return transpose(mat3(uView)) * (viewPosition - uView[3].xyz); }
