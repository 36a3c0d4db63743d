// Evaluates the diffuse irradiance that shading.glsl uses (environment.glsl's diffuseIrradiance: the SH, or the
// irradiance cube with HAS_IRRADIANCE_CUBE) at given environment directions, so tests can compare it with a
// brute-force integration of the environment image. Needs EnvironmentData and, for the cube, unit 15 bound.
#include "layouts.glsl"
#include "environment.glsl"

layout(local_size_x = 64) in;
layout(std430, binding = SSBO_COMPUTE_INPUT) readonly buffer Directions { vec4 directions[]; };
layout(std430, binding = SSBO_COMPUTE_OUTPUT) writeonly buffer Results { vec4 results[]; };
layout(location = 0) uniform uint uCount;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= uCount) return;
    results[i] = vec4(diffuseIrradiance(directions[i].xyz), 0.0);
}
