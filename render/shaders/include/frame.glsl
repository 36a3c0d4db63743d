// Per-frame data and the light list, as packed by render/src/FrameUniforms.hpp (keep the two in sync).
layout(std140, binding = 0) uniform FrameData {
    mat4 uView;
    mat4 uProjection;
    mat4 uViewProjection;
    vec4 uCameraPositionExposure;  // xyz: camera position (world, metres); w: exposure (1 / (1.2 * 2^EV100))
    uvec4 uCounts;                 // x: light count
};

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
