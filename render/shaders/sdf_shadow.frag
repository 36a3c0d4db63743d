// Shadows cast by SDF shapes: for each pixel's surface (mesh or SDF, rebuilt from depth) a ray is sphere traced
// towards the light through every shadow-casting SDF root whose bounds it meets. Its visibility is the
// narrowest free cone met along the way against the light's assumed angular radius (Quilez 2010, "penumbra"
// estimate h / t; smoothstepped), 0 on a hit; written into the light's layer of the SDF visibility array, which
// the lighting multiplies in (include/shadows.glsl) after the stencil mask.
#include "frame.glsl"
#include "sdf.glsl"

layout(location = 0) uniform float uSoftness;  // tan of the light's angular radius; 0: hard shadows
layout(location = 1) uniform vec4 uLight;  // homogeneous render-space light: (position, 1) or (towards it, 0)
layout(location = 2) uniform vec4 uMarch;  // max steps, pixel half-angle, -, root count
layout(location = 3) uniform float uMaxDistance;
layout(binding = 11) uniform sampler2D uDepth;

layout(location = 0) out vec4 outVisibility;

// Which SDF root, if any, drew this pixel: the forward paths' id target (root + 1), or the deferred G-buffer's
// material alpha (1 on SDF pixels), where the root is the one whose surface the point lies on.
#ifdef SDF_IDS_IN_GBUFFER
layout(binding = 10) uniform sampler2D uSurfaceIds;
#else
layout(binding = 13) uniform usampler2D uSurfaceIds;
#endif

int surfaceRootAt(ivec2 pixel, vec3 P) {
#ifdef SDF_IDS_IN_GBUFFER
    if (texelFetch(uSurfaceIds, pixel, 0).a < 0.5) return -1;
    int best = -1;
    float nearest = 3.0e38;
    for (uint r = 0u; r < uint(uMarch.w); ++r) {
        float d = abs(sdfDistance(r, P));
        if (d < nearest) {
            nearest = d;
            best = int(r);
        }
    }
    return best;
#else
    return int(texelFetch(uSurfaceIds, pixel, 0).r) - 1;
#endif
}

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    float depth = texelFetch(uDepth, pixel, 0).r;
    if (depth <= 0.0) discard;  // nothing drawn: the layer was cleared to fully visible
    vec2 ndc = (vec2(pixel) + 0.5) / vec2(textureSize(uDepth, 0)) * 2.0 - 1.0;
    vec3 viewPosition = vec3(ndc.x / uProjection[0][0], ndc.y / uProjection[1][1], -1.0) * (uProjection[3][2] / depth);
    vec3 P = transpose(mat3(uView)) * (viewPosition - uView[3].xyz);
    // The receiver's pixel footprint: the hit threshold, and (two of them) the offset off its surface.
    float eps = max(uMarch.y * length(viewPosition), 1e-6);
    vec3 toLight = uLight.w > 0.0 ? uLight.xyz - P : uLight.xyz;
    float lightDistance = uLight.w > 0.0 ? length(toLight) : uMaxDistance;
    vec3 dir = normalize(toLight);
    // An SDF receiver starts its ray off its surface along the field's normal: from the surface itself, a ray
    // towards a light at grazing incidence would read the surface as its own occluder; facing away from the
    // light, it is its own shadow. Mesh receivers are not in the field and start where they are.
    vec3 origin = P;
    int surface = surfaceRootAt(pixel, P);
    if (surface >= 0) {
        vec3 n = sdfNormal(uint(surface), P, eps);
        if (dot(n, dir) <= 0.0) {
            outVisibility = vec4(0.0);
            return;
        }
        origin = P + n * (2.0 * eps);
    }
    uint roots = uint(uMarch.w);
    float visibility = 1.0;
    // A penumbra reaches uSoftness * t beyond a caster: its bounds grow by that much for the interval test.
    float reach = uSoftness * min(lightDistance, uMaxDistance);
    for (uint r = 0u; r < roots && visibility > 0.0; ++r) {
        if (sdfRoots[r].program.z == 0u) continue;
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
