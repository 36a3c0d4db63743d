// Bloom onto the frame: the up chain's finest level (the weighted sum of every level's normalised blur)
// bilinearly to full resolution, plus the near field (NEAR; the weights of both sum to 1), alpha-blended with
// the bloom strength as alpha, so the frame becomes frame (1 - s) + bloom s: radiance is moved, not added (what leaves is what scatters off-screen or clamps).
#include "layouts.glsl"

layout(binding = UNIT_BLOOM_SOURCE) uniform sampler2D uBloom;
#ifdef NEAR
layout(binding = UNIT_BLOOM_COARSER) uniform sampler2D uNear;  // the near field at full resolution (near.comp)
#endif
layout(location = 0) uniform vec4 uBloomParams;  // strength, -, -, -
layout(location = 0) out vec4 outColor;

void main() {
    // Pixel p of the frame is at p / 2 in the chain, whose base is padded beyond the frame's half (BloomPass).
    vec3 bloom = textureLod(uBloom, gl_FragCoord.xy * 0.5 / vec2(textureSize(uBloom, 0)), 0.0).rgb;
#ifdef NEAR
    bloom += texelFetch(uNear, ivec2(gl_FragCoord.xy), 0).rgb;
#endif
    outColor = vec4(bloom, uBloomParams.x);
}
