// Image-based lighting inputs, as packed by render/src/FrameUniforms.hpp (EnvironmentUniforms).
#include "sh.glsl"

layout(std140, binding = 1) uniform EnvironmentData {
    vec4 uSh[9];                // irradiance SH (rgb), environment units
    vec4 uEnvironmentParams;    // x: intensity (nits per unit); y, z: cos and sin of the rotation about +Y; w: max lod
};

layout(binding = 5) uniform samplerCube uSpecularEnvironment;  // GGX-prefiltered, roughness = lod / max lod
layout(binding = 6) uniform samplerCube uSourceEnvironment;    // the environment itself (background)

// World direction -> environment direction (the environment is rotated by +rotation about +Y).
vec3 toEnvironment(vec3 d) {
    float c = uEnvironmentParams.y, s = uEnvironmentParams.z;
    return vec3(c * d.x - s * d.z, d.y, s * d.x + c * d.z);
}
