// Evaluates sdfPrimitive (include/sdf.glsl) at arbitrary (kind, point, size, rounding) samples so tests can
// check the GPU primitive distances against closed forms and brute-force surface distances.
// sdf.glsl's node-buffer interpreter needs its stack depths defined; this probe never runs it.
#include "layouts.glsl"
#define SDF_STACK 8
#define SDF_POINTS 4
#include "sdf.glsl"

layout(local_size_x = 64) in;

struct ProbeSample {
    vec4 point;  // xyz in the primitive's space, w rounding
    vec4 size;   // xyz as ecs::SdfShape::size
    uvec4 kind;  // x as GpuSdfNode::info.x
};
layout(std430, binding = SSBO_COMPUTE_INPUT) readonly buffer Samples { ProbeSample samples[]; };
layout(std430, binding = SSBO_COMPUTE_OUTPUT) writeonly buffer Results { vec4 results[]; };  // 1 per sample: distance, 0, 0, 0

layout(location = 0) uniform uint uCount;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= uCount) return;
    ProbeSample s = samples[i];
    results[i] = vec4(sdfPrimitive(s.kind.x, s.point.xyz, s.size.xyz, s.point.w), 0.0, 0.0, 0.0);
}
