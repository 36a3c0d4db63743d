// Tone curves from pre-exposed linear sRGB-primaries radiance to display-referred linear values in [0, 1]
// (sRGB encoding follows separately). Mirrored in C++ by render/TonemapReference.hpp; the tonemap test compares.

// ACES fitted (Stephen Hill, BakingLab 2016): input matrix to the RRT's working space, the rational RRT+ODT fit,
// output matrix back to sRGB primaries. The matrices are Hill's published constants.
const mat3 ACES_INPUT = mat3(0.59719, 0.07600, 0.02840, 0.35458, 0.90834, 0.13383, 0.04823, 0.01566, 0.83777);
const mat3 ACES_OUTPUT = mat3(1.60475, -0.10208, -0.00327, -0.53108, 1.10813, -0.07276, -0.07367, -0.00605, 1.07602);

vec3 tonemapAcesFitted(vec3 color) {
    vec3 v = ACES_INPUT * color;
    vec3 a = v * (v + 0.0245786) - 0.000090537;
    vec3 b = v * (0.983729 * v + 0.4329510) + 0.238081;
    return clamp(ACES_OUTPUT * (a / b), 0.0, 1.0);
}

// Khronos PBR Neutral (Khronos 3D Commerce, 2024 specification): identity below the compression start apart
// from a small toe offset, then a hyperbolic shoulder on the peak channel with desaturation towards white, so
// base colours reproduce faithfully under unit illumination.
vec3 tonemapPbrNeutral(vec3 color) {
    const float startCompression = 0.8 - 0.04;
    const float desaturation = 0.15;
    float x = min(color.r, min(color.g, color.b));
    float offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
    color -= offset;
    float peak = max(color.r, max(color.g, color.b));
    if (peak < startCompression) return clamp(color, 0.0, 1.0);
    const float d = 1.0 - startCompression;
    float newPeak = 1.0 - d * d / (peak + d - startCompression);
    color *= newPeak / peak;
    float g = 1.0 - 1.0 / (desaturation * (peak - newPeak) + 1.0);
    return clamp(mix(color, vec3(newPeak), g), 0.0, 1.0);
}

// AgX (Troy Sobotka's "AgX" base look): inset to the AgX working primaries, log2 encoding over [-12.47, 4.03]
// EV around 0.18, a sigmoid, outset back, and the 2.2 power the look was fitted under. Matrices and the
// 6th-order sigmoid fit are the published constants of Benjamin Wrensch's "Minimal AgX Implementation" (2023).
const mat3 AGX_INSET = mat3(0.842479062253094, 0.0423282422610123, 0.0423756549057051,
                            0.0784335999999992, 0.878468636469772, 0.0784336,
                            0.0792237451477643, 0.0791661274605434, 0.879142973793104);
const mat3 AGX_OUTSET = mat3(1.19687900512017, -0.0528968517574562, -0.0529716355144438,
                             -0.0980208811401368, 1.15190312990417, -0.0980434501171241,
                             -0.0990297440797205, -0.0989611768448433, 1.15107367264116);

vec3 tonemapAgx(vec3 color) {
    const float minEv = -12.47393, maxEv = 4.026069;
    vec3 v = AGX_INSET * max(color, vec3(0.0));
    v = clamp(log2(max(v, vec3(1e-10))), minEv, maxEv);
    v = (v - minEv) / (maxEv - minEv);
    vec3 x2 = v * v, x4 = x2 * x2;
    v = 15.5 * x4 * x2 - 40.14 * x4 * v + 31.96 * x4 - 6.868 * x2 * v + 0.4298 * x2 + 0.1191 * v - 0.00232;
    v = AGX_OUTSET * v;
    return clamp(pow(max(v, vec3(0.0)), vec3(2.2)), 0.0, 1.0);
}

vec3 applyTonemap(vec3 color) {
#if defined(TONEMAP_NEUTRAL)
    return tonemapPbrNeutral(color);
#elif defined(TONEMAP_AGX)
    return tonemapAgx(color);
#else
    return tonemapAcesFitted(color);
#endif
}
