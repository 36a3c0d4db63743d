// Forward shading (forward and forward+ paths, and transparent surfaces on every path): material, then every
// light for this fragment (include/shading.glsl). Output is pre-exposed linear radiance (radiance * exposure, as
// Filament does) so that bright scenes stay far from the fp16 limit, clamped below that limit so no pixel
// becomes Inf. Variant defines: those of material.glsl and shading.glsl, HAS_IBL, CLUSTERED.
#include "frame.glsl"
#include "brdf.glsl"
#include "lighting.glsl"
#ifdef HAS_IBL
#include "environment.glsl"
#endif
#ifdef CLUSTERED
#include "clusters.glsl"
#endif
#include "material.glsl"
#ifdef HAS_SHADOW_MASK
#include "shadows.glsl"
#endif
#include "shading.glsl"

layout(location = 0) out vec4 outColor;

void main() {
    Surface s = sampleSurface();
    vec3 radiance = shadeSurface(vWorldPosition, s.n, s.baseColor.rgb, s.metallic, s.roughness, s.occlusion, gl_FragCoord.xy);
#ifndef DEBUG_LAMBERT
    radiance += s.emissive;
#endif
    outColor = vec4(preExpose(radiance), s.baseColor.a);
#ifdef SSR_SPLIT
    writeSsrSplit();
#endif
}
