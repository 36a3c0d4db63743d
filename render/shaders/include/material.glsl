// Material evaluation shared by the forward and G-buffer passes: the glTF metallic-roughness inputs of one
// fragment, from its draw's material record (materials[vMaterial]) and the texture maps the variant has (HAS_BASE_COLOR_MAP,
// HAS_METALLIC_ROUGHNESS_MAP, HAS_NORMAL_MAP, HAS_OCCLUSION_MAP, HAS_EMISSIVE_MAP, ALPHA_MASK, SPECULAR_AA).
in vec3 vWorldPosition;
in vec3 vNormal;
in vec4 vTangent;
in vec2 vUv;
in vec2 vUv1;
flat in uint vMaterial;

#include "layouts.glsl"
layout(std430, binding = SSBO_MATERIALS) readonly buffer Materials { GpuMaterial materials[]; };
// Per texture slot, the KHR_texture_transform rows (a, b, tx, uvSet) and (c, d, ty, 0); locations 7..16. Set per
// batch: draws whose materials sample maps batch only with draws of the same maps and transforms.
layout(location = 7) uniform vec4 uUvTransforms[10];
const int SLOT_BASE_COLOR = 0, SLOT_METALLIC_ROUGHNESS = 1, SLOT_NORMAL = 2, SLOT_OCCLUSION = 3, SLOT_EMISSIVE = 4;

layout(binding = UNIT_BASE_COLOR_MAP) uniform sampler2D uBaseColorMap;
layout(binding = UNIT_METALLIC_ROUGHNESS_MAP) uniform sampler2D uMetallicRoughnessMap;
layout(binding = UNIT_NORMAL_MAP) uniform sampler2D uNormalMap;
layout(binding = UNIT_OCCLUSION_MAP) uniform sampler2D uOcclusionMap;
layout(binding = UNIT_EMISSIVE_MAP) uniform sampler2D uEmissiveMap;

vec2 slotUv(int slot) {
    vec4 r0 = uUvTransforms[2 * slot], r1 = uUvTransforms[2 * slot + 1];
    vec2 uv = r0.w > 0.5 ? vUv1 : vUv;
    return vec2(dot(r0.xy, uv) + r0.z, dot(r1.xy, uv) + r1.z);
}

struct Surface {
    vec4 baseColor;   // linear rgb, alpha
    float metallic;
    float roughness;  // perceptual, unclamped
    float occlusion;  // 1: unoccluded (applies to image-based light)
    vec3 n;           // unit shading normal, facing the viewer's side for double-sided back faces
    vec3 emissive;    // nits
};

// Discards alpha-masked fragments below the cutoff.
Surface sampleSurface() {
    GpuMaterial m = materials[vMaterial];
    Surface s;
    s.baseColor = m.baseColor;
#ifdef HAS_BASE_COLOR_MAP
    s.baseColor *= texture(uBaseColorMap, slotUv(SLOT_BASE_COLOR));
#endif
#ifdef ALPHA_MASK
    if (s.baseColor.a < m.emissiveCutoff.w) discard;
#endif
    s.metallic = m.params.x;
    s.roughness = m.params.y;
#ifdef HAS_METALLIC_ROUGHNESS_MAP
    vec4 mr = texture(uMetallicRoughnessMap, slotUv(SLOT_METALLIC_ROUGHNESS));
    s.roughness *= mr.g;
    s.metallic *= mr.b;
#endif
    vec3 n = normalize(vNormal);
#ifdef HAS_NORMAL_MAP
    vec3 t = normalize(vTangent.xyz - n * dot(n, vTangent.xyz));
    vec3 b = cross(n, t) * vTangent.w;
    vec3 tn = texture(uNormalMap, slotUv(SLOT_NORMAL)).xyz * 2.0 - 1.0;
    tn.xy *= m.params.z;
    // A zero-length texel (a (0.5, 0.5, 0.5) hole in the map) keeps the geometric normal instead of a NaN.
    if (dot(tn, tn) > 1e-8) n = normalize(mat3(t, b, n) * tn);
#endif
    if (!gl_FrontFacing) n = -n;  // double-sided materials shade their back faces with the flipped normal
    s.n = n;
#ifdef SPECULAR_AA
    // Geometric specular anti-aliasing (Kaplanyan, Hill, Patney, Lefohn 2016; in the form of Tokuyoshi and
    // Kaplanyan 2019, "Improved Geometric Specular Antialiasing", eq. 17): the shading normal's variation across
    // the pixel footprint widens the GGX lobe, so sub-pixel normal detail blurs instead of sparkling.
    // sigma^2 = 0.25 (screen-space filter variance), kappa = 0.18 (clamp), alpha^2 += min(2 sigma^2 |dn|^2, kappa).
    vec3 du = dFdx(n), dv = dFdy(n);
    float kernel = min(2.0 * 0.25 * (dot(du, du) + dot(dv, dv)), 0.18);
    float alpha = s.roughness * s.roughness;
    s.roughness = sqrt(sqrt(clamp(alpha * alpha + kernel, 0.0, 1.0)));
#endif
    s.occlusion = 1.0;
#ifdef HAS_OCCLUSION_MAP
    s.occlusion = 1.0 + m.params.w * (texture(uOcclusionMap, slotUv(SLOT_OCCLUSION)).r - 1.0);
#endif
    s.emissive = m.emissiveCutoff.rgb;
#ifdef HAS_EMISSIVE_MAP
    s.emissive *= texture(uEmissiveMap, slotUv(SLOT_EMISSIVE)).rgb;
#endif
    return s;
}
