// SDF sphere tracing, one full-screen pass: per pixel, each root whose bounds the ray meets is traced within
// them (nearest first wins), the hit's depth is written (reversed-Z) so that SDFs and meshes intersect by the
// depth test, and then either the hit's material goes into the G-buffer (SDF_GBUFFER, the deferred path), or
// the root's index + 1 and the normal into an id and a normal target (the forward paths, whose
// sdf_shade.frag shades after the shadow passes; with SSR_SURFACE also the reflection rays' start). Pixels
// without a hit are discarded.
#include "frame.glsl"
#if defined(SDF_GBUFFER) || defined(SSR_SURFACE)
#define SDF_MATERIAL
#endif
#include "octahedral.glsl"
#include "sdf.glsl"

layout(location = 0) uniform vec4 uMarch;  // max steps, pixel half-angle, relaxation, root count
layout(location = 1) uniform vec4 uTarget; // width, height, farthest distance traced, -

#ifdef SDF_GBUFFER
layout(location = 0) out vec4 outBaseColor;
layout(location = 1) out vec2 outNormal;
layout(location = 2) out vec4 outMaterial;
layout(location = 3) out vec4 outEmission;
#else
layout(location = 0) out uint outRoot;
layout(location = 1) out vec2 outNormal;  // RG16 octahedral: shading and SDF shadow rays reuse it
#ifdef SSR_SURFACE
layout(location = 2) out vec4 outSurface;  // the reflection rays' start: as depth_only.frag's SSR_SURFACE
#endif
#endif

void main() {
    // + an off-centre projection's shift: TAA's jitter moves the marched rays as it moves the rasterised ones.
    vec2 ndc = gl_FragCoord.xy / uTarget.xy * 2.0 - 1.0 + vec2(uProjection[2][0], uProjection[2][1]);
    vec3 viewRay = vec3(ndc.x / uProjection[0][0], ndc.y / uProjection[1][1], -1.0);
    vec3 viewDir = normalize(viewRay);
    vec3 dir = transpose(mat3(uView)) * viewDir;  // the view is a rotation (camera-relative rendering)
    vec3 origin = uCameraPositionExposure.xyz;
    float nearPlane = uProjection[3][2];
    float tNear = nearPlane / -viewDir.z;  // where the ray crosses the near plane
    float best = 3.0e38;
    uint bestRoot = 0u;
    uint roots = uint(uMarch.w);
    for (uint r = 0u; r < roots; ++r) {
        vec2 span = sdfRootInterval(r, origin, dir, 0.0);
        span.x = max(span.x, tNear);
        span.y = min(min(span.y, uTarget.z), best);
        if (span.x > span.y) continue;
        float t = sdfMarch(r, origin, dir, span.x, span.y, int(uMarch.x), uMarch.y, uMarch.z);
        if (t > 0.0 && t < best) {
            best = t;
            bestRoot = r;
        }
    }
    if (best >= 3.0e38) discard;
    float viewDistance = best * -viewDir.z;
    gl_FragDepth = nearPlane / viewDistance;
#ifdef SDF_GBUFFER
    vec3 P = origin + dir * best;
    vec3 n = sdfNormal(bestRoot, P, max(best * uMarch.y, 1e-5));
    GpuSdfMaterial m = sdfSurfaceMaterial(bestRoot, P);
    outBaseColor = vec4(m.baseColor.rgb, 1.0);
    outNormal = octEncode(n);
    // Alpha marks SDF pixels (meshes write 0) for the SDF shadow rays, which start off SDF surfaces.
    outMaterial = vec4(clamp(m.params.x, 0.0, 1.0), clamp(m.params.y, 0.0, 1.0), sdfOcclusion(bestRoot, P, n), 1.0);
    outEmission = vec4(min(m.emissive.rgb * uCameraPositionExposure.w, vec3(32256.0)), 1.0);
#else
    outRoot = bestRoot + 1u;
    vec3 n = sdfNormal(bestRoot, origin + dir * best, max(best * uMarch.y, 1e-5));
    outNormal = octEncode(n);
#ifdef SSR_SURFACE
    outSurface = vec4(outNormal, clamp(sdfSurfaceMaterial(bestRoot, origin + dir * best).params.y, 0.0, 1.0), 1.0);
#endif
#endif
}
