// Split-sum DFG table (Karis 2013): for n.v along x and perceptual roughness along y, texel i at i / (size - 1)
// so that both ends of each axis are stored (a lookup at roughness 1 read roughness 0.992 when texel centres
// sat at (i + 0.5) / size: 3% too bright for a rough metal; shading.glsl's sampleDfg maps to these centres),
//   A = integral of (1 - Fc) * f_spec/F * n.l,  B = integral of Fc * f_spec/F * n.l,  Fc = (1 - v.h)^5,
// so the single-scattering directional albedo is E(f0) = f0 * A + B, with the same GGX and height-correlated
// Smith visibility as brdf.glsl. Visible-normal sampling: f cos / pdf = G2 / G1(v) = 4 V n.l n.v / G1(v).
// The third channel is the diffuse lobe's Fresnel weight C = (1 / pi) integral of (1 - Fc) n.l dw (brdf.glsl's
// (1 - F) Lambert: (1 - F) = (1 - f0)(1 - Fc)), by cosine-weighted samples; it does not depend on roughness.
// (GGX NDF sampling was measured 0.006 off at n.v = 0.02 even with 4096 samples; VNDF stays within 0.002.)
#include "layouts.glsl"
#include "brdf.glsl"
#include "sampling.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(rgba16f, binding = UNIT_BAKE_OUTPUT) uniform writeonly image2D uOut;
layout(location = 0) uniform int uSize;
layout(location = 1) uniform uint uSamples;

void main() {
    ivec2 id = ivec2(gl_GlobalInvocationID.xy);
    if (id.x >= uSize || id.y >= uSize) return;
    float NoV = max(float(id.x) / float(uSize - 1), MIN_N_DOT_V);
    float r = clampRoughness(float(id.y) / float(uSize - 1));
    float alpha = r * r;
    vec3 v = vec3(sqrt(1.0 - NoV * NoV), 0.0, NoV);
    float a2 = alpha * alpha;
    float g1v = 2.0 * NoV / (NoV + sqrt(a2 + (1.0 - a2) * NoV * NoV));
    float a = 0.0, b = 0.0;
    for (uint i = 0u; i < uSamples; ++i) {
        vec3 h = sampleVisibleNormalGgx(hammersley(i, uSamples), v, alpha);
        float VoH = dot(v, h);
        vec3 l = 2.0 * VoH * h - v;
        float NoL = l.z;
        if (NoL <= 0.0 || VoH <= 0.0) continue;
        float g = 4.0 * visibilitySmithGgxCorrelated(NoV, NoL, alpha) * NoL * NoV / g1v;
        float fc = pow(1.0 - VoH, 5.0);
        a += (1.0 - fc) * g;
        b += fc * g;
    }
    float c = 0.0;
    for (uint i = 0u; i < uSamples; ++i) {
        vec2 u = hammersley(i, uSamples);
        float sinTheta = sqrt(u.x), phi = 2.0 * PI * u.y;
        vec3 l = vec3(sinTheta * cos(phi), sinTheta * sin(phi), sqrt(1.0 - u.x));
        c += 1.0 - pow(1.0 - clamp(dot(v, normalize(v + l)), 0.0, 1.0), 5.0);
    }
    imageStore(uOut, id, vec4(a / float(uSamples), b / float(uSamples), c / float(uSamples), 1.0));
}
