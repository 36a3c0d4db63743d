// Deferred lighting: one full-screen pass reads the G-buffer, rebuilds each pixel's world position from depth
// and shades it with the cluster's lights and the environment (the same include/shading.glsl as forward),
// added onto the emitted radiance already in the HDR target. Pixels without geometry (depth 0) are skipped.
#include "frame.glsl"
#include "brdf.glsl"
#include "lighting.glsl"
#ifdef HAS_IBL
#include "environment.glsl"
#endif
#include "clusters.glsl"
#include "octahedral.glsl"
#ifdef HAS_SHADOW_MASK
#include "shadows.glsl"
#endif
#include "shading.glsl"

layout(binding = UNIT_GBUFFER_BASE_COLOR) uniform sampler2D uGBaseColor;
layout(binding = UNIT_GBUFFER_NORMAL) uniform sampler2D uGNormal;
layout(binding = UNIT_GBUFFER_MATERIAL) uniform sampler2D uGMaterial;
layout(binding = UNIT_SCENE_DEPTH) uniform sampler2D uGDepth;

in vec2 vUv;
layout(location = 0) out vec4 outColor;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    float depth = texelFetch(uGDepth, pixel, 0).r;
    if (depth <= 0.0) discard;  // reversed-Z: 0 is the cleared far value
    vec3 P = viewToWorld(surfacePoint(pixel, vec2(textureSize(uGDepth, 0)), depth));
    vec3 baseColor = texelFetch(uGBaseColor, pixel, 0).rgb;
    vec3 n = octDecode(texelFetch(uGNormal, pixel, 0).rg);
    vec4 material = texelFetch(uGMaterial, pixel, 0);
    vec3 radiance = shadeSurface(P, n, baseColor, material.r, material.g, material.b, gl_FragCoord.xy);
    // Added onto the emission (itself clamped to 32256): each half of the fp16 ceiling, so the sum is never Inf.
    outColor = vec4(min(radiance * uCameraPositionExposure.w, vec3(32256.0)), 0.0);
#ifdef SSR_SPLIT
    writeSsrSplit();
#endif
}
