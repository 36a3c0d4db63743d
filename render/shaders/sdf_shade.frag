// Forward-path SDF shading: for pixels whose nearest surface is an SDF (sdf_march.frag wrote its root id), the
// position comes back from depth, the normal from the march, material and occlusion from the field, and the radiance from
// include/shading.glsl with the same lights (clustered or all), image-based light and shadow mask as meshes.
// Written over whatever the opaque pass left there; other pixels are discarded.
#include "frame.glsl"
#include "brdf.glsl"
#include "lighting.glsl"
#ifdef HAS_IBL
#include "environment.glsl"
#endif
#ifdef CLUSTERED
#include "clusters.glsl"
#endif
#ifdef HAS_SHADOW_MASK
#include "shadows.glsl"
#endif
#include "shading.glsl"
#define SDF_MATERIAL
#include "octahedral.glsl"
#include "sdf.glsl"

layout(location = 0) uniform vec4 uMarch;  // as sdf_march.frag: y is the pixel half-angle
layout(binding = UNIT_SCENE_DEPTH) uniform sampler2D uDepth;
layout(binding = UNIT_SDF_IDS) uniform usampler2D uSdfIds;
layout(binding = UNIT_SDF_NORMALS) uniform sampler2D uSdfNormals;  // octahedral, from sdf_march.frag

layout(location = 0) out vec4 outColor;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    uint id = texelFetch(uSdfIds, pixel, 0).r;
    if (id == 0u) discard;
    uint r = id - 1u;
    float depth = texelFetch(uDepth, pixel, 0).r;
    vec3 P = viewToWorld(surfacePoint(pixel, vec2(textureSize(uDepth, 0)), depth));
    vec3 n = octDecode(texelFetch(uSdfNormals, pixel, 0).rg);
    GpuSdfMaterial m = sdfSurfaceMaterial(r, P);
    float occlusion = sdfOcclusion(r, P, n);
    vec3 radiance = shadeSurface(P, n, m.baseColor.rgb, clamp(m.params.x, 0.0, 1.0), clamp(m.params.y, 0.0, 1.0), occlusion, gl_FragCoord.xy);
#ifndef DEBUG_LAMBERT
    radiance += m.emissive.rgb;
#endif
    outColor = vec4(preExpose(radiance), 1.0);
#ifdef SSR_SPLIT
    writeSsrSplit();
#endif
}
