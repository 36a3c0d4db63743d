// Per-frame data and the light list, as packed by render/src/FrameUniforms.hpp (keep the two in sync).
layout(std140, binding = 0) uniform FrameData {
    mat4 uView;
    mat4 uProjection;
    mat4 uViewProjection;
    vec4 uCameraPositionExposure;  // xyz: camera position (world, metres); w: exposure (1 / (1.2 * 2^EV100))
    uvec4 uCounts;                 // x: light count; y: shading flags (SHADING_*)
};

const uint SHADING_NO_MULTISCATTER = 1u;  // RendererSettings::multiscatterCompensation off

const uint LIGHT_POINT = 0u;
const uint LIGHT_SPOT = 1u;
const uint LIGHT_DIRECTIONAL = 2u;
const uint FALLOFF_INVERSE_SQUARE = 0u;
const uint FALLOFF_CLQ = 1u;

struct GpuLight {
    vec4 positionRange;   // xyz: world position; w: range in metres (0: unlimited)
    vec4 directionType;   // xyz: unit direction the light travels (world); w: type
    vec4 colorIntensity;  // rgb: linear colour * intensity (candela, or lux for directional); w: 1 + shadow mask slot (0: unshadowed)
    vec4 spotFalloff;     // x: cone scale; y: cone offset; z: falloff mode; w: unused
    vec4 attenuation;     // xyz: constant, linear, quadratic coefficients for FALLOFF_CLQ
};

layout(std430, binding = 0) readonly buffer LightList {
    GpuLight lights[];
};

// View-space surface point of a pixel of a `size` target from reversed-Z infinite depth (> 0): depth = near /
// distance along -Z, near = projection[3][2] (as render/src/clusters/ClusterGrid.hpp's surfacePoint).
vec3 surfacePoint(ivec2 pixel, vec2 size, float depth) {
    float distance = uProjection[3][2] / depth;
    vec2 ndc = (vec2(pixel) + 0.5) / size * 2.0 - 1.0;
    return vec3(ndc.x / uProjection[0][0], ndc.y / uProjection[1][1], -1.0) * distance;
}

// View space -> world (render) space: uView is a rotation and a translation.
vec3 viewToWorld(vec3 viewPosition) { return transpose(mat3(uView)) * (viewPosition - uView[3].xyz); }
