// Cook-Torrance microfacet BRDF shared by every render path, mirrored in C++ by render/BrdfReference.hpp
// (the BRDF test compares the two). Conventions as glTF 2.0 Appendix B (metallic-roughness):
//   f = f_diffuse + f_specular
//   f_specular = D(h) * V(l, v) * F(v.h)          D: GGX / Trowbridge-Reitz (Walter et al. 2007)
//                                                  V: height-correlated Smith-GGX visibility (Heitz 2014, eq. 99),
//                                                     which already contains the 1 / (4 n.l n.v) denominator
//                                                  F: Schlick 1994 with f90 = 1
//   f_diffuse  = (1 - F) * diffuseColor / pi      Lambert, weighted by the energy not reflected specularly
// alpha = perceptualRoughness^2 (Burley 2012). Perceptual roughness is clamped to 0.045 so that roughness 0
// stays finite in fp32 (Filament's MIN_PERCEPTUAL_ROUGHNESS): a point light on a perfect mirror would
// otherwise be an infinitely bright, infinitely small highlight.

const float PI = 3.14159265358979;
const float MIN_PERCEPTUAL_ROUGHNESS = 0.045;
const float MIN_N_DOT_V = 1e-4;

float clampRoughness(float perceptualRoughness) {
    return clamp(perceptualRoughness, MIN_PERCEPTUAL_ROUGHNESS, 1.0);
}

// GGX NDF written with |n x h|^2 = 1 - (n.h)^2 (Lagrange's identity) so that the denominator does not cancel
// catastrophically near n.h = 1 when alpha is small.
float distributionGgx(float NoH, vec3 n, vec3 h, float alpha) {
    vec3 NxH = cross(n, h);
    float oneMinusNoHSquared = dot(NxH, NxH);
    float a = NoH * alpha;
    float k = alpha / (oneMinusNoHSquared + a * a);
    return k * k * (1.0 / PI);
}

float visibilitySmithGgxCorrelated(float NoV, float NoL, float alpha) {
    float a2 = alpha * alpha;
    float ggxV = NoL * sqrt(NoV * NoV * (1.0 - a2) + a2);
    float ggxL = NoV * sqrt(NoL * NoL * (1.0 - a2) + a2);
    return 0.5 / (ggxV + ggxL);
}

vec3 fresnelSchlick(vec3 f0, float VoH) {
    float x = 1.0 - VoH;
    float x2 = x * x;
    return f0 + (vec3(1.0) - f0) * (x2 * x2 * x);
}

struct BrdfLobes {
    vec3 diffuse;   // f_diffuse
    vec3 specular;  // f_specular
};

// Both lobes for unit vectors n (normal), v (to the viewer), l (to the light). NoV is clamped away from 0.
BrdfLobes evaluateBrdf(vec3 n, vec3 v, vec3 l, float perceptualRoughness, vec3 f0, vec3 diffuseColor) {
    vec3 h = normalize(v + l);
    float NoV = max(dot(n, v), MIN_N_DOT_V);
    float NoL = clamp(dot(n, l), 0.0, 1.0);
    float NoH = clamp(dot(n, h), 0.0, 1.0);
    float VoH = clamp(dot(v, h), 0.0, 1.0);
    float r = clampRoughness(perceptualRoughness);
    float alpha = r * r;
    vec3 F = fresnelSchlick(f0, VoH);
    BrdfLobes lobes;
    lobes.specular = distributionGgx(NoH, n, h, alpha) * visibilitySmithGgxCorrelated(NoV, NoL, alpha) * F;
    lobes.diffuse = (vec3(1.0) - F) * diffuseColor * (1.0 / PI);
    return lobes;
}
