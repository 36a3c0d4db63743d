// Bloom's near field (BloomSpread::Eye): the glare the eye scatters into the eight pixels around each pixel, at
// full resolution, with the spread's own weights for an edge and a corner neighbour (EyeGlareWeights: the CIE
// glare spread integrated over those pixels). The chain's half-resolution levels cannot make a glare this
// sharp, and for the eye it is most of the glare. Reads clamp at the frame's border like the chain's, so a
// uniform frame stays uniform.
#include "layouts.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = UNIT_BLOOM_SOURCE) uniform sampler2D uHdr;
layout(rgba16f, binding = UNIT_PYRAMID_OUTPUT) uniform writeonly image2D uOut;
layout(location = 0) uniform vec2 uWeights;  // edge neighbour, corner neighbour

vec3 at(ivec2 p, ivec2 last) {
    vec3 c = texelFetch(uHdr, clamp(p, ivec2(0), last), 0).rgb;
    return any(isnan(c)) || any(isinf(c)) ? vec3(0.0) : c;
}

void main() {
    ivec2 id = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(uOut);
    if (id.x >= size.x || id.y >= size.y) return;
    ivec2 last = size - 1;
    vec3 edges = at(id + ivec2(1, 0), last) + at(id - ivec2(1, 0), last) + at(id + ivec2(0, 1), last) + at(id - ivec2(0, 1), last);
    vec3 corners = at(id + ivec2(1, 1), last) + at(id - ivec2(1, 1), last) + at(id + ivec2(1, -1), last) + at(id + ivec2(-1, 1), last);
    imageStore(uOut, id, vec4(min(edges * uWeights.x + corners * uWeights.y, vec3(64512.0)), 1.0));
}
