// Image-based lighting inputs (EnvironmentUniforms: facet/render/GpuLayouts.hpp).
#include "layouts.glsl"
#include "sh.glsl"

// EnvironmentData (uSh[9], uEnvironmentParams) comes from layouts.glsl.
layout(binding = UNIT_SPECULAR_ENVIRONMENT) uniform samplerCube uSpecularEnvironment;  // GGX-prefiltered, roughness = lod / max lod
layout(binding = UNIT_SOURCE_ENVIRONMENT) uniform samplerCube uSourceEnvironment;    // the environment itself (background)
#ifdef HAS_IRRADIANCE_CUBE
layout(binding = UNIT_IRRADIANCE_ENVIRONMENT) uniform samplerCube uIrradianceEnvironment;  // quadrature irradiance, where SH fall short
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
