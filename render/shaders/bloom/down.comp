// Bloom, down the chain (Jimenez 2014, "Next Generation Post Processing in Call of Duty: Advanced Warfare"): each
// texel of the next level is the 13-tap filter of the level above, bilinear taps making five overlapping 4-texel
// boxes: the centre box weighs 1/2, the four corner boxes 1/8 each, so the weights sum to 1 and the chain keeps
// the frame's radiance. KARIS (the first level, from the HDR frame): each box is averaged with weights
// 1 / (1 + luma) (Karis 2013), so a single very bright pixel cannot flicker into a block; that weighting also
// takes energy from every small bright source (BloomSettings::fireflyAverage). THRESHOLD subtracts a soft-knee
// threshold (the stylised look; off by default).
#include "layouts.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = UNIT_BLOOM_SOURCE) uniform sampler2D uSource;
layout(rgba16f, binding = UNIT_PYRAMID_OUTPUT) uniform writeonly image2D uOut;
layout(location = 0) uniform float uSourceLod;
layout(location = 1) uniform vec4 uThreshold;  // threshold, knee, -, - (pre-exposed units)

// The mean of the 2x2 source texels around the texel corner `corner` (what a bilinear tap there returns; the
// HDR frame is point sampled, so the taps are made of fetches), clamped at the source's border: off-screen the
// frame continues as its edge (a uniform frame stays uniform), and the chain's padding beyond the frame's half
// (BloomPass) holds that continuation, where glare spreading off-screen goes and is not brought back.
vec3 tap(ivec2 corner) {
    int lod = int(uSourceLod);
    ivec2 last = textureSize(uSource, lod) - 1;
    vec3 sum = vec3(0.0);
    for (int y = -1; y <= 0; ++y)
        for (int x = -1; x <= 0; ++x) {
            vec3 c = texelFetch(uSource, clamp(corner + ivec2(x, y), ivec2(0), last), lod).rgb;
            sum += any(isnan(c)) || any(isinf(c)) ? vec3(0.0) : c;
        }
    return sum * 0.25;
}

#ifdef KARIS
float karis(vec3 a, vec3 b, vec3 c, vec3 d, out vec3 mean) {
    vec4 w = 1.0 / (1.0 + vec4(dot(a, vec3(0.2126, 0.7152, 0.0722)), dot(b, vec3(0.2126, 0.7152, 0.0722)),
                               dot(c, vec3(0.2126, 0.7152, 0.0722)), dot(d, vec3(0.2126, 0.7152, 0.0722))));
    float sum = w.x + w.y + w.z + w.w;
    mean = (a * w.x + b * w.y + c * w.z + d * w.w) / sum;
    return sum;
}
#endif

vec3 box(vec3 a, vec3 b, vec3 c, vec3 d) {
#ifdef KARIS
    vec3 mean;
    karis(a, b, c, d, mean);
    return mean;
#else
    return (a + b + c + d) * 0.25;
#endif
}

void main() {
    ivec2 id = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(uOut);
    if (id.x >= size.x || id.y >= size.y) return;
    // The output texel's centre is the source corner 2 id + 1; taps at 0, +-1 and +-2 source texels from it.
    ivec2 o = id * 2 + 1;
    vec3 a = tap(o + ivec2(-2, 2)), b = tap(o + ivec2(0, 2)), c = tap(o + ivec2(2, 2));
    vec3 d = tap(o + ivec2(-2, 0)), e = tap(o), f = tap(o + ivec2(2, 0));
    vec3 g = tap(o + ivec2(-2, -2)), h = tap(o + ivec2(0, -2)), i = tap(o + ivec2(2, -2));
    vec3 j = tap(o + ivec2(-1, 1)), k = tap(o + ivec2(1, 1));
    vec3 l = tap(o + ivec2(-1, -1)), m = tap(o + ivec2(1, -1));
    vec3 result = box(j, k, l, m) * 0.5 + (box(a, b, d, e) + box(b, c, e, f) + box(d, e, g, h) + box(e, f, h, i)) * 0.125;
#ifdef THRESHOLD
    // Soft knee: below threshold - knee nothing, a quadratic ramp to threshold + knee, linear above.
    float brightness = max(result.r, max(result.g, result.b));
    float soft = clamp(brightness - uThreshold.x + uThreshold.y, 0.0, 2.0 * uThreshold.y);
    soft = soft * soft / (4.0 * uThreshold.y + 1e-5);
    result *= max(soft, brightness - uThreshold.x) / max(brightness, 1e-5);
#endif
    imageStore(uOut, id, vec4(min(result, vec3(64512.0)), 1.0));
}
