// HDR -> display: the input is already pre-exposed; apply the ACES filmic curve, then the sRGB transfer function.
// ACES fit by Stephen Hill (BakingLab, 2016): sRGB -> ACES AP1-ish input matrix, RRT+ODT rational fit, output
// matrix back to sRGB. The matrices are Hill's published constants.
in vec2 vUv;
layout(binding = 0) uniform sampler2D uHdr;
layout(location = 0) out vec4 outColor;

const mat3 ACES_INPUT = mat3(0.59719, 0.07600, 0.02840, 0.35458, 0.90834, 0.13383, 0.04823, 0.01566, 0.83777);
const mat3 ACES_OUTPUT = mat3(1.60475, -0.10208, -0.00327, -0.53108, 1.10813, -0.07276, -0.07367, -0.00605, 1.07602);

vec3 rrtAndOdtFit(vec3 v) {
    vec3 a = v * (v + 0.0245786) - 0.000090537;
    vec3 b = v * (0.983729 * v + 0.4329510) + 0.238081;
    return a / b;
}

vec3 acesFitted(vec3 color) {
    color = ACES_INPUT * color;
    color = rrtAndOdtFit(color);
    color = ACES_OUTPUT * color;
    return clamp(color, 0.0, 1.0);
}

// IEC 61966-2-1 sRGB encoding.
vec3 linearToSrgb(vec3 c) {
    vec3 lo = c * 12.92;
    vec3 hi = 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055;
    return mix(hi, lo, lessThanEqual(c, vec3(0.0031308)));
}

void main() {
    vec3 hdr = texelFetch(uHdr, ivec2(gl_FragCoord.xy), 0).rgb;
    outColor = vec4(linearToSrgb(acesFitted(max(hdr, vec3(0.0)))), 1.0);
}
