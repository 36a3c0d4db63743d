// Bloom, up the chain: level k of the up chain is level k of the down chain times its weight (BloomPass: the
// eye's glare share of the level's band, or 1 / levels) plus the up chain's level k + 1 read with a 3x3 tent
// (weights 1 2 1 / 4 per axis, bilinear taps one texel of the coarser level apart), so the finest level holds
// the weighted sum of every level's blur; the weights sum to 1.
// The coarsest level (LAST_LEVEL) is the down chain's alone.
#include "layouts.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = UNIT_BLOOM_SOURCE) uniform sampler2D uDown;
layout(binding = UNIT_BLOOM_COARSER) uniform sampler2D uUp;
layout(rgba16f, binding = UNIT_PYRAMID_OUTPUT) uniform writeonly image2D uOut;
layout(location = 0) uniform float uLevel;
layout(location = 1) uniform float uWeight;

void main() {
    ivec2 id = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(uOut);
    if (id.x >= size.x || id.y >= size.y) return;
    vec3 sum = texelFetch(uDown, id, int(uLevel)).rgb * uWeight;
#ifndef LAST_LEVEL
    vec2 uv = (vec2(id) + 0.5) / vec2(size);
    vec2 texel = 1.0 / vec2(textureSize(uUp, int(uLevel) + 1));
    float lod = uLevel + 1.0;
    vec3 tent = textureLod(uUp, uv, lod).rgb * 4.0;
    tent += (textureLod(uUp, uv + vec2(texel.x, 0.0), lod).rgb + textureLod(uUp, uv - vec2(texel.x, 0.0), lod).rgb +
             textureLod(uUp, uv + vec2(0.0, texel.y), lod).rgb + textureLod(uUp, uv - vec2(0.0, texel.y), lod).rgb) * 2.0;
    tent += textureLod(uUp, uv + texel, lod).rgb + textureLod(uUp, uv - texel, lod).rgb +
            textureLod(uUp, uv + vec2(texel.x, -texel.y), lod).rgb + textureLod(uUp, uv + vec2(-texel.x, texel.y), lod).rgb;
    sum += tent / 16.0;
#endif
    imageStore(uOut, id, vec4(min(sum, vec3(64512.0)), 1.0));
}
