// HDR -> display: the input is already pre-exposed; apply the selected tone curve (include/tonemap.glsl:
// TONEMAP_NEUTRAL, TONEMAP_AGX, else ACES fitted), then the sRGB transfer function.
#include "layouts.glsl"
#include "tonemap.glsl"

in vec2 vUv;
layout(binding = UNIT_TONEMAP_INPUT) uniform sampler2D uHdr;
layout(location = 0) out vec4 outColor;

// IEC 61966-2-1 sRGB encoding.
vec3 linearToSrgb(vec3 c) {
    vec3 lo = c * 12.92;
    vec3 hi = 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055;
    return mix(hi, lo, lessThanEqual(c, vec3(0.0031308)));
}

void main() {
    vec3 hdr = texelFetch(uHdr, ivec2(gl_FragCoord.xy), 0).rgb;
    outColor = vec4(linearToSrgb(applyTonemap(max(hdr, vec3(0.0)))), 1.0);
}
