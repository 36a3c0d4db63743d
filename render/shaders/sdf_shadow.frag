// Shadows cast by SDF shapes: for each pixel's surface (mesh or SDF, rebuilt from depth) a ray is sphere traced
// towards the light through every shadow-casting SDF root whose bounds it meets. Its visibility is the
// narrowest free cone met along the way against the light's assumed angular radius (Quilez 2010, "penumbra"
// estimate h / t; smoothstepped), 0 on a hit; written into the light's layer of the SDF visibility array, which
// the lighting multiplies in (include/shadows.glsl) after the stencil mask.
#include "frame.glsl"
#include "octahedral.glsl"
#include "sdf.glsl"

layout(location = 0) uniform float uSoftness;  // tan of the light's angular radius; 0: hard shadows
layout(location = 1) uniform vec4 uLight;  // homogeneous render-space light: (position, 1) or (towards it, 0)
layout(location = 2) uniform vec4 uMarch;  // max steps, pixel half-angle, -, root count
layout(location = 3) uniform float uMaxDistance;
layout(location = 4) uniform float uRange;  // the light's range (0: unlimited): beyond it the light adds nothing
layout(binding = UNIT_SCENE_DEPTH) uniform sampler2D uDepth;

layout(location = 0) out vec4 outVisibility;

// Whether an SDF drew this pixel (the forward paths' id target holds root + 1; the deferred G-buffer's material
// alpha is 1 on SDF pixels), and its normal (octahedral: the forward SDF normal target or the G-buffer's).
#ifdef SDF_IDS_IN_GBUFFER
layout(binding = UNIT_SDF_GBUFFER_IDS) uniform sampler2D uSurfaceIds;
bool sdfPixel(ivec2 pixel) { return texelFetch(uSurfaceIds, pixel, 0).a > 0.5; }
#else
layout(binding = UNIT_SDF_IDS) uniform usampler2D uSurfaceIds;
bool sdfPixel(ivec2 pixel) { return texelFetch(uSurfaceIds, pixel, 0).r != 0u; }
#endif
layout(binding = UNIT_SDF_NORMALS) uniform sampler2D uSurfaceNormals;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    float depth = texelFetch(uDepth, pixel, 0).r;
    if (depth <= 0.0) discard;  // nothing drawn: the layer was cleared to fully visible
    vec3 viewPosition = surfacePoint(pixel, vec2(textureSize(uDepth, 0)), depth);
    vec3 P = viewToWorld(viewPosition);
    // The receiver's pixel footprint: the hit threshold, and (two of them) the offset off its surface.
    float eps = max(uMarch.y * length(viewPosition), 1e-6);
    vec3 toLight = uLight.w > 0.0 ? uLight.xyz - P : uLight.xyz;
    float lightDistance = uLight.w > 0.0 ? length(toLight) : uMaxDistance;
    if (uLight.w > 0.0 && uRange > 0.0 && lightDistance >= uRange) discard;  // unlit anyway: no ray
    vec3 dir = normalize(toLight);
    // An SDF receiver starts its ray off its surface along its normal: from the surface itself, a ray
    // towards a light at grazing incidence would read the surface as its own occluder; facing away from the
    // light, it is its own shadow. Mesh receivers are not in the field and start where they are.
    vec3 origin = P;
    if (sdfPixel(pixel)) {
        vec3 n = octDecode(texelFetch(uSurfaceNormals, pixel, 0).rg);
        if (dot(n, dir) <= 0.0) {
            outVisibility = vec4(0.0);
            return;
        }
        origin = P + n * (2.0 * eps);
    }
    uint roots = uint(uMarch.w);
    float visibility = 1.0;
    for (uint r = 0u; r < roots && visibility > 0.0; ++r) {
        if (sdfRoots[r].program.z == 0u) continue;
        // A penumbra reaches uSoftness * t beyond a caster t along the ray, and t is at most the distance to the
        // far side of the root's bounds: they grow by that much for the interval test.
        GpuSdfRoot root = sdfRoots[r];
        float farSide = root.boundsMin.w > 0.5 ? lightDistance
                                               : distance(P, 0.5 * (root.boundsMin.xyz + root.boundsMax.xyz)) +
                                                     0.5 * length(root.boundsMax.xyz - root.boundsMin.xyz);
        float reach = uSoftness * min(farSide, lightDistance);
        vec2 span = sdfRootInterval(r, origin, dir, reach);
        span.x = max(span.x, eps);
        span.y = min(span.y, lightDistance - eps);
        if (span.x > span.y) continue;
        float t = span.x;
        for (int i = 0; i < int(uMarch.x); ++i) {
            float h = sdfDistance(r, origin + dir * t);
            if (h < eps) {
                visibility = 0.0;
                break;
            }
            // The free cone's half-angle from P is about h / t; against a source of angular radius `softness`.
            if (uSoftness > 0.0) visibility = min(visibility, h / (uSoftness * t));
            t += h;
            if (t > span.y) break;
        }
    }
    visibility = clamp(visibility, 0.0, 1.0);
    if (visibility >= 1.0) discard;
    outVisibility = vec4(visibility * visibility * (3.0 - 2.0 * visibility));
}
