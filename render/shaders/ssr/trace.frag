// Screen-space reflections, one full-screen pass: per opaque pixel below the roughness cutoff, a ray in the
// direction the image-based light looks the lobe up (shading.glsl's dominant direction) is walked through the
// hierarchical-Z pyramid (hiz.comp) in screen space, where reversed-Z depth is linear along the ray, so each
// step either crosses to the next cell of its level (the ray is in front of everything the cell holds: go up a
// level) or reaches the cell's nearest depth inside it (go down; at level 0 that is a candidate hit). A
// candidate is refined against the pixel's depth plane (its centre's depth and the slope of its smoother side,
// exact for planar surfaces), then kept if the ray point is behind that plane by less than the relative
// thickness and the hit surface faces the ray (a surface seen from behind, or the reflector itself, is walked
// past). The hit is reprojected into the previous frame, whose pre-filtered colour pyramid is read at the level
// the GGX lobe's cone covers at the hit's distance. Output: rgb the reflected radiance pre-exposed with this
// frame's exposure, a the confidence that shading blends with, IBL (1 - a) + SSR a (0 where nothing was found).
#include "frame.glsl"
#include "brdf.glsl"
#include "octahedral.glsl"
#include "ssr_start.glsl"

layout(binding = UNIT_SSR_HI_Z) uniform sampler2D uHiZ;
#ifdef SSR_GBUFFER
layout(binding = UNIT_GBUFFER_NORMAL) uniform sampler2D uNormals;
layout(binding = UNIT_GBUFFER_MATERIAL) uniform sampler2D uMaterial;
#else
layout(binding = UNIT_SSR_SURFACE) uniform sampler2D uSurface;  // octahedral normal, roughness, 1 where a surface is
#endif
layout(binding = UNIT_SSR_HISTORY) uniform sampler2D uHistory;

layout(location = 0) uniform mat4 uReproject;  // render space -> the previous frame's clip space
layout(location = 1) uniform vec4 uTrace;      // max iterations, relative thickness, roughness cutoff, max distance (m)
layout(location = 2) uniform vec4 uFade;       // edge fade (fraction of the screen), history max lod, exposure ratio, history valid
layout(location = 3) uniform vec4 uTarget;     // width, height, top hierarchical-Z level, -
layout(location = 4) uniform int uStartShift;  // resolution shift and jitter of the rays' start (ssr_start.glsl)
layout(location = 5) uniform int uStartJitter;

layout(location = 0) out vec4 outReflection;

const float MAX_REFLECTION = 64512.0;  // pre-exposed, as the HDR target's ceiling

bool surfaceAt(ivec2 pixel, out vec3 n, out float roughness) {
#ifdef SSR_GBUFFER
    n = octDecode(texelFetch(uNormals, pixel, 0).rg);
    roughness = texelFetch(uMaterial, pixel, 0).g;
    return texelFetch(uHiZ, pixel, 0).r > 0.0;
#else
    vec4 s = texelFetch(uSurface, pixel, 0);
    n = octDecode(s.rg);
    roughness = s.b;
    return s.a > 0.5;
#endif
}

// Pixel coordinates (x right, y up, [0, size]) and reversed-Z depth of a view-space point.
vec3 toScreen(vec3 viewPosition) {
    vec4 c = uProjection * vec4(viewPosition, 1.0);
    return vec3((c.xy / c.w * 0.5 + 0.5) * uTarget.xy, c.z / c.w);
}

vec3 toView(vec3 screen) {
    vec2 ndc = screen.xy / uTarget.xy * 2.0 - 1.0 + vec2(uProjection[2][0], uProjection[2][1]);
    return vec3(ndc.x / uProjection[0][0], ndc.y / uProjection[1][1], -1.0) * (uProjection[3][2] / screen.z);
}

float depthAt(ivec2 pixel) { return texelFetch(uHiZ, clamp(pixel, ivec2(0), ivec2(uTarget.xy) - 1), 0).r; }

// The depth slope along `axis` from the neighbour whose difference is smaller (the side without an edge).
float depthSlope(ivec2 pixel, ivec2 axis, float centre) {
    float ahead = depthAt(pixel + axis) - centre, behind = centre - depthAt(pixel - axis);
    return abs(ahead) < abs(behind) ? ahead : behind;
}

float edgeFactor(vec2 uv) {
    float inside = min(min(uv.x, 1.0 - uv.x), min(uv.y, 1.0 - uv.y));
    return uFade.x > 0.0 ? clamp(inside / uFade.x, 0.0, 1.0) : float(inside >= 0.0);
}

void main() {
    outReflection = vec4(0.0);
    ivec2 pixel = ssrStartPixel(ivec2(gl_FragCoord.xy), uStartShift, uStartJitter);  // half resolution: one pixel of the block
    if (any(greaterThanEqual(pixel, ivec2(uTarget.xy)))) pixel = min(pixel, ivec2(uTarget.xy) - 1);  // an odd size's edge
    float depth = texelFetch(uHiZ, pixel, 0).r;
    vec3 nWorld;
    float roughness;
    if (uFade.w < 0.5 || depth <= 0.0 || !surfaceAt(pixel, nWorld, roughness) || roughness >= uTrace.z) return;
    vec3 P = surfacePoint(pixel, uTarget.xy, depth);
    vec3 n = mat3(uView) * nWorld;
    vec3 v = normalize(-P);
    if (dot(n, v) <= 0.0) return;  // an interpolated normal turned away at a silhouette: the IBL alone
    vec3 r = reflect(-v, n);
    float clamped = clampRoughness(roughness), alpha = clamped * clamped;
    {
        float smoothness = 1.0 - alpha;  // shading.glsl's dominant direction, so SSR and the IBL agree on the lobe
        r = normalize(mix(n, r, smoothness * (sqrt(smoothness) + alpha)));
    }

    // The ray from P to its end (max distance, or just before the near plane), in screen space, clipped to the screen.
    float nearPlane = uProjection[3][2];
    float len = uTrace.w;
    if (r.z > 0.0) len = min(len, (-nearPlane * 1.001 - P.z) / r.z);
    if (!(len > 0.0)) return;
    vec3 O = toScreen(P);
    vec3 D = toScreen(P + r * len) - O;
    float tMax = 1.0;
    vec2 far = uTarget.xy - 1e-3;
    if (D.x > 0.0) tMax = min(tMax, (far.x - O.x) / D.x); else if (D.x < 0.0) tMax = min(tMax, (1e-3 - O.x) / D.x);
    if (D.y > 0.0) tMax = min(tMax, (far.y - O.y) / D.y); else if (D.y < 0.0) tMax = min(tMax, (1e-3 - O.y) / D.y);
    float pixelsPerT = length(D.xy);
    if (pixelsPerT * tMax < 1.0) return;  // straight along the view ray: nothing on screen to find

    // Hierarchical-Z walk, from the next pixel on (the surface's own pixel would hit itself).
    vec2 invD = vec2(D.x != 0.0 ? 1.0 / D.x : 3.0e38, D.y != 0.0 ? 1.0 / D.y : 3.0e38);
    vec2 stepSide = step(0.0, D.xy);
    float epsilon = 1e-3 / pixelsPerT;  // a thousandth of a pixel past a cell's boundary
    float t = 1.0 / pixelsPerT;
    int level = 0, topLevel = int(uTarget.z);
    bool found = false;
    vec3 h = vec3(0.0);
    float behind = 0.0, surfaceDistance = 1.0;
    for (int i = 0; i < int(uTrace.x) && t < tMax; ++i) {
        vec3 p = O + D * t;
        ivec2 cell = ivec2(floor(p.xy)) >> level;
        vec2 tBoundary = ((vec2(cell) + stepSide) * float(1 << level) - p.xy) * invD;
        float tExit = t + max(min(tBoundary.x, tBoundary.y), 0.0) + epsilon;
        float nearest = texelFetch(uHiZ, cell, level).r;
        float tCross = p.z <= nearest ? t : (D.z < 0.0 ? t + (nearest - p.z) / D.z : 3.0e38);
        if (tCross >= tExit) {  // in front of everything in the cell: on to the next, a level up
            t = tExit;
            level = min(level + 1, topLevel);
            continue;
        }
        if (level > 0) {
            t = tCross;
            --level;
            continue;
        }
        // Level 0: the ray reaches this pixel's depth. Refine against the pixel's depth plane.
        vec2 centre = vec2(cell) + 0.5;
        vec2 slope = vec2(depthSlope(cell, ivec2(1, 0), nearest), depthSlope(cell, ivec2(0, 1), nearest));
        float denominator = D.z - dot(slope, D.xy);
        float s = abs(denominator) > 1e-20 ? (nearest + dot(slope, O.xy - centre) - O.z) / denominator : tCross;
        s = clamp(s, t, tExit - epsilon);
        vec3 q = O + D * s;
        float planeDepth = max(nearest + dot(slope, q.xy - centre), 1e-30);
        surfaceDistance = nearPlane / planeDepth;
        behind = nearPlane / q.z - surfaceDistance;
        vec3 nHit;
        float unusedRoughness;
        bool facing = surfaceAt(cell, nHit, unusedRoughness) && dot(mat3(uView) * nHit, r) < 0.0;
        if (behind <= uTrace.y * surfaceDistance && facing) {
            found = true;
            h = q;
            break;
        }
        t = tExit;  // behind a thin surface, or the back or the side of one: walk on past it
    }
    if (!found) return;

    vec3 hitView = toView(h);
    vec4 previous = uReproject * vec4(viewToWorld(hitView), 1.0);
    if (previous.w <= 0.0) return;
    vec2 uvPrevious = previous.xy / previous.w * 0.5 + 0.5;
    if (any(lessThan(uvPrevious, vec2(0.0))) || any(greaterThan(uvPrevious, vec2(1.0)))) return;

    float hitDistance = length(hitView - P);
    float confidence = min(edgeFactor(h.xy / uTarget.xy), edgeFactor(uvPrevious));
    confidence *= 1.0 - smoothstep(0.8 * uTrace.w, uTrace.w, hitDistance);
    confidence *= 1.0 - smoothstep(0.5, 0.9, r.z);  // towards the camera: what it would hit is mostly behind it
    confidence *= 1.0 - smoothstep(0.8 * uTrace.z, uTrace.z, roughness);
    confidence *= 1.0 - smoothstep(0.5, 1.0, max(behind, 0.0) / max(uTrace.y * surfaceDistance, 1e-30));

    // The lobe's cone (Uludag 2014, GPU Pro 5 "Hi-Z Screen-Space Cone-Traced Reflections": the Phong-equivalent
    // exponent 2 / alpha^2 - 2 and the angle holding 75.6% of it, cos = 0.244^(1 / (n + 1))), its diameter at
    // the hit in pixels, and the level whose texels are that wide: log2(1 + d), the 1 making a zero footprint
    // level 0 (Godot PR #115904: log2(d) made rough reflections glossier with distance).
    // The unclamped roughness: a perfect mirror reads level 0 (the BRDF's 0.045 clamp, there for punctual
    // highlights, reads half a level up at 5 m; facet bench ssr's mirror floor: 0.0446 with it, 0.0444 without).
    float coneAlpha = roughness * roughness;
    float exponent = 2.0 / max(coneAlpha * coneAlpha, 1e-12) - 2.0;
    float cosCone = pow(0.244, 1.0 / (exponent + 1.0));
    float tanCone = sqrt(max(1.0 - cosCone * cosCone, 0.0)) / cosCone;
    float footprint = 2.0 * hitDistance * tanCone * 0.5 * uTarget.y * uProjection[1][1] / max(-hitView.z, nearPlane);
    float lod = min(log2(1.0 + footprint), uFade.y);
    vec3 radiance = textureLod(uHistory, uvPrevious, lod).rgb * uFade.z;
    if (any(isnan(radiance)) || any(isinf(radiance)) || !(confidence > 0.0)) return;
    outReflection = vec4(min(radiance, vec3(MAX_REFLECTION)), confidence);
}
