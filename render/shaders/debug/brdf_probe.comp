// Evaluates the shared BRDF at arbitrary (n, v, l, roughness, f0, diffuseColor) samples so tests can compare
// the GPU implementation against render/BrdfReference.hpp.
#include "layouts.glsl"
#include "brdf.glsl"

layout(local_size_x = 64) in;

struct ProbeSample {
    vec4 n;        // xyz normal
    vec4 v;        // xyz view
    vec4 l;        // xyz light
    vec4 f0Rough;  // rgb f0, a perceptual roughness
    vec4 diffuse;  // rgb diffuse colour
};
layout(std430, binding = SSBO_COMPUTE_INPUT) readonly buffer Samples { ProbeSample samples[]; };
layout(std430, binding = SSBO_COMPUTE_OUTPUT) writeonly buffer Results { vec4 results[]; };  // 2 per sample: diffuse, specular

layout(location = 0) uniform uint uCount;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= uCount) return;
    ProbeSample s = samples[i];
    BrdfLobes f = evaluateBrdf(s.n.xyz, s.v.xyz, s.l.xyz, s.f0Rough.a, s.f0Rough.rgb, s.diffuse.rgb);
    results[2u * i] = vec4(f.diffuse, 0.0);
    results[2u * i + 1u] = vec4(f.specular, 0.0);
}
