// Forward shading: every light for every fragment (the reference path), Cook-Torrance GGX + Lambert.
// Output is pre-exposed linear radiance (radiance * exposure, as Filament does) so that bright scenes stay far
// from the fp16 limit; it is clamped below that limit so no pixel becomes Inf.
// Variant defines: HAS_BASE_COLOR_MAP, HAS_METALLIC_ROUGHNESS_MAP, HAS_NORMAL_MAP, HAS_OCCLUSION_MAP,
// HAS_EMISSIVE_MAP, HAS_IBL, CLUSTERED (forward+ light lists), ALPHA_MASK, DEBUG_LAMBERT (outputs only the Lambert term E * albedo / pi, for tests).
// Specular is multiplied by the multiscatter energy compensation 1 + f0 (1 / E(1) - 1), E(1) = A + B from the
// DFG table (Fdez-Aguera 2019, "A Multiple-Scattering Microfacet Model for Real-Time Image-based Lighting";
// Kulla and Conty 2017), for punctual and image-based light alike.
#include "frame.glsl"
#include "brdf.glsl"
#include "lighting.glsl"
#ifdef HAS_IBL
#include "environment.glsl"
#endif
#ifdef CLUSTERED
#include "clusters.glsl"
#endif

in vec3 vWorldPosition;
in vec3 vNormal;
in vec4 vTangent;
in vec2 vUv;
in vec2 vUv1;

layout(location = 2) uniform vec4 uBaseColor;
layout(location = 3) uniform vec4 uEmissive;            // rgb * strength, in nits
layout(location = 4) uniform vec4 uMaterialParams;      // metallic, roughness, normal scale, occlusion strength
layout(location = 5) uniform float uAlphaCutoff;
// Per texture slot, the KHR_texture_transform rows (a, b, tx, uvSet) and (c, d, ty, 0); locations 7..16.
layout(location = 7) uniform vec4 uUvTransforms[10];
const int SLOT_BASE_COLOR = 0, SLOT_METALLIC_ROUGHNESS = 1, SLOT_NORMAL = 2, SLOT_OCCLUSION = 3, SLOT_EMISSIVE = 4;

vec2 slotUv(int slot) {
    vec4 r0 = uUvTransforms[2 * slot], r1 = uUvTransforms[2 * slot + 1];
    vec2 uv = r0.w > 0.5 ? vUv1 : vUv;
    return vec2(dot(r0.xy, uv) + r0.z, dot(r1.xy, uv) + r1.z);
}

layout(binding = 0) uniform sampler2D uBaseColorMap;
layout(binding = 1) uniform sampler2D uMetallicRoughnessMap;
layout(binding = 2) uniform sampler2D uNormalMap;
layout(binding = 3) uniform sampler2D uOcclusionMap;
layout(binding = 4) uniform sampler2D uEmissiveMap;
layout(binding = 7) uniform sampler2D uDfg;  // (A, B) of the split sum at (n.v, perceptual roughness)

layout(location = 0) out vec4 outColor;

const float MAX_PRE_EXPOSED = 64512.0;  // largest fp16 below 65504 that rounding cannot push to Inf

void main() {
    vec4 baseColor = uBaseColor;
#ifdef HAS_BASE_COLOR_MAP
    baseColor *= texture(uBaseColorMap, slotUv(SLOT_BASE_COLOR));
#endif
#ifdef ALPHA_MASK
    if (baseColor.a < uAlphaCutoff) discard;
#endif
    float metallic = uMaterialParams.x;
    float roughness = uMaterialParams.y;
#ifdef HAS_METALLIC_ROUGHNESS_MAP
    vec4 mr = texture(uMetallicRoughnessMap, slotUv(SLOT_METALLIC_ROUGHNESS));
    roughness *= mr.g;
    metallic *= mr.b;
#endif
    vec3 n = normalize(vNormal);
#ifdef HAS_NORMAL_MAP
    vec3 t = normalize(vTangent.xyz - n * dot(n, vTangent.xyz));
    vec3 b = cross(n, t) * vTangent.w;
    vec3 tn = texture(uNormalMap, slotUv(SLOT_NORMAL)).xyz * 2.0 - 1.0;
    tn.xy *= uMaterialParams.z;
    n = normalize(mat3(t, b, n) * tn);
#endif
    if (!gl_FrontFacing) n = -n;  // double-sided materials shade their back faces with the flipped normal
    vec3 emissive = uEmissive.rgb;
#ifdef HAS_EMISSIVE_MAP
    emissive *= texture(uEmissiveMap, slotUv(SLOT_EMISSIVE)).rgb;
#endif

    vec3 v = normalize(uCameraPositionExposure.xyz - vWorldPosition);
    vec3 diffuseColor = baseColor.rgb * (1.0 - metallic);
    vec3 f0 = mix(vec3(0.04), baseColor.rgb, metallic);
    float NoV = max(dot(n, v), MIN_N_DOT_V);
    float clampedRoughness = clampRoughness(roughness);
    vec2 dfg = textureLod(uDfg, vec2(NoV, clampedRoughness), 0.0).rg;
    vec3 energyCompensation = 1.0 + f0 * (1.0 / max(dfg.x + dfg.y, 1e-4) - 1.0);

    vec3 radiance = vec3(0.0);
#ifdef CLUSTERED
    // Forward+: the lights listed for this fragment's cluster, then the unlimited ones.
    uint cluster = clusterOf(gl_FragCoord.xy, -(uView * vec4(vWorldPosition, 1.0)).z);
    uint clusterCount = clusterCounts[cluster];
    uint lightCount = clusterCount + uClusterLights.x;
#else
    uint lightCount = uCounts.x;
#endif
    for (uint k = 0u; k < lightCount; ++k) {
#ifdef CLUSTERED
        uint i = k < clusterCount ? clusterIndices[cluster * uClusterGrid.w + k] : globalLights[k - clusterCount];
#else
        uint i = k;
#endif
        vec3 l;
        vec3 E = incidentIlluminance(lights[i], vWorldPosition, l);
        float NoL = clamp(dot(n, l), 0.0, 1.0);
        if (NoL <= 0.0) continue;
#ifdef DEBUG_LAMBERT
        radiance += diffuseColor * (1.0 / PI) * E * NoL;
#else
        BrdfLobes f = evaluateBrdf(n, v, l, roughness, f0, diffuseColor);
        radiance += (f.diffuse + f.specular * energyCompensation) * E * NoL;
#endif
    }
#if defined(HAS_IBL) && !defined(DEBUG_LAMBERT)
    {
        vec3 specularAlbedo = f0 * dfg.x + dfg.y;  // single-scattering directional albedo E(f0)
        vec3 irradiance = shIrradiance(toEnvironment(n), uSh);
        vec3 r = reflect(-v, n);
        vec3 prefiltered = textureLod(uSpecularEnvironment, toEnvironment(r), clampedRoughness * uEnvironmentParams.w).rgb;
        // Diffuse gets the energy the specular lobe did not reflect (Filament's IBL split).
        vec3 ibl = diffuseColor * irradiance * (1.0 / PI) * (1.0 - specularAlbedo) +
                   prefiltered * specularAlbedo * energyCompensation;
#ifdef HAS_OCCLUSION_MAP
        ibl *= 1.0 + uMaterialParams.w * (texture(uOcclusionMap, slotUv(SLOT_OCCLUSION)).r - 1.0);
#endif
        radiance += ibl * uEnvironmentParams.x;
    }
#endif
#ifndef DEBUG_LAMBERT
    radiance += emissive;
#endif
    outColor = vec4(min(radiance * uCameraPositionExposure.w, vec3(MAX_PRE_EXPOSED)), baseColor.a);
}
