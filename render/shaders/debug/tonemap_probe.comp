// Evaluates the three tone curves at arbitrary inputs so tests can compare them with render/TonemapReference.hpp.
#include "layouts.glsl"
#include "tonemap.glsl"

layout(local_size_x = 64) in;
layout(std430, binding = SSBO_COMPUTE_INPUT) readonly buffer Inputs { vec4 inputs[]; };
layout(std430, binding = SSBO_COMPUTE_OUTPUT) writeonly buffer Outputs { vec4 outputs[]; };  // 3 per input: ACES, Neutral, AgX
layout(location = 0) uniform uint uCount;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= uCount) return;
    vec3 c = inputs[i].rgb;
    outputs[3u * i] = vec4(tonemapAcesFitted(c), 0.0);
    outputs[3u * i + 1u] = vec4(tonemapPbrNeutral(c), 0.0);
    outputs[3u * i + 2u] = vec4(tonemapAgx(c), 0.0);
}
