// Image-based lighting inputs, as packed by render/src/FrameUniforms.hpp (EnvironmentUniforms).
#include "sh.glsl"

layout(std140, binding = 1) uniform EnvironmentData {
    vec4 uSh[9];                // irradiance SH (rgb), environment units
    vec4 uEnvironmentParams;    // x: intensity (nits per unit); y, z: cos and sin of the rotation about +Y; w: max lod
};

layout(binding = 5) uniform samplerCube uSpecularEnvironment;  // GGX-prefiltered, roughness = lod / max lod
layout(binding = 6) uniform samplerCube uSourceEnvironment;    // the environment itself (background)
#ifdef HAS_IRRADIANCE_CUBE
layout(binding = 15) uniform samplerCube uIrradianceEnvironment;  // quadrature irradiance, where SH fall short
#endif

// World direction -> environment direction (the environment is rotated by +rotation about +Y).
vec3 toEnvironment(vec3 d) {
    float c = uEnvironmentParams.y, s = uEnvironmentParams.z;
    return vec3(c * d.x - s * d.z, d.y, s * d.x + c * d.z);
}

// Irradiance E(d) arriving at a surface facing environment direction d, in environment units: from the 9 SH
// coefficients, or with HAS_IRRADIANCE_CUBE from the quadrature cube the bake kept because the SH misrepresent
// this environment (render/src/ibl/EnvironmentLighting.hpp).
vec3 diffuseIrradiance(vec3 d) {
#ifdef HAS_IRRADIANCE_CUBE
    return textureLod(uIrradianceEnvironment, d, 0.0).rgb;
#else
    return shIrradiance(d, uSh);
#endif
}
