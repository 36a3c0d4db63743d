// Temporal anti-aliasing's resolve (TemporalPass, RendererSettings::taa). This frame was rendered with its
// projection jittered by a Halton (2, 3) offset; each pixel blends its new sample into the history, the
// accumulated earlier frames:
// - motion: where the previous frame saw this pixel's surface. The pixel of the nearest depth in the 3x3 around
//   it decides (so edges take the foreground's motion): a moving mesh's own (taa/motion.frag), else its depth
//   reprojected with the camera's motion into the previous frame;
// - off screen there, or disoccluded (every depth of the previous frame's 3x3 around that place lay in front of
//   what the surface's would have been, by more than the threshold in relative 1 / z; not for moving meshes),
//   the history is dropped;
// - the history is read with a 4x4 Catmull-Rom filter (sharper than bilinear, so repeated resampling does not
//   blur), scaled by the exposure ratio, and clipped towards the mean of the 3x3 neighbourhood's box of mean +-
//   gamma standard deviations in YCoCg (Salvi 2016; the clip along the line to the mean, Playdead's INSIDE TAA),
//   which rejects stale colours a surface no longer has;
// - the blend runs on Karis's tonemapped c / (1 + luma) (luminance-weighted, so a bright sample does not
//   dominate its pixel's average), with the current frame's weight max(blend, 1 / (frames + 1)): a running mean
//   while the history is young.
// - where the previous frame saw a moving mesh and this pixel is not on one (what it leaves behind), the clip's
//   floor is dropped: over a flat background the floor would keep a ghost of the mesh at its level for the
//   ~20 frames the blend takes to fade it (measured: the sub-pixel lights case of facet bench aa).
// Outputs the new history (pre-exposed with this frame's exposure) and this frame's depth for the next, negated
// where a moving mesh covers the pixel (reversed-Z depth is never negative).
#include "frame.glsl"

layout(binding = UNIT_TAA_CURRENT) uniform sampler2D uCurrent;
layout(binding = UNIT_SCENE_DEPTH) uniform sampler2D uDepth;
layout(binding = UNIT_TAA_MOTION) uniform sampler2D uMotion;
layout(binding = UNIT_TAA_HISTORY) uniform sampler2D uHistory;
layout(binding = UNIT_TAA_HISTORY_DEPTH) uniform sampler2D uHistoryDepth;
layout(location = 0) uniform mat4 uReproject;  // this frame's render space -> the previous frame's clip space
layout(location = 1) uniform vec4 uBlend;      // current weight floor, exposure ratio, history valid, gamma
layout(location = 2) uniform vec4 uFlags;      // frames accumulated, motion target bound, disocclusion threshold, clip floor
layout(location = 3) uniform mat4 uUnjittered; // this frame's view-projection without the jitter
layout(location = 0) out vec4 outHistory;
layout(location = 1) out float outDepth;

vec3 toYCoCg(vec3 c) { return vec3(0.25 * c.r + 0.5 * c.g + 0.25 * c.b, 0.5 * c.r - 0.5 * c.b, -0.25 * c.r + 0.5 * c.g - 0.25 * c.b); }
vec3 fromYCoCg(vec3 c) { return vec3(c.x + c.y - c.z, c.x + c.z, c.x - c.y - c.z); }
float luma(vec3 c) { return dot(c, vec3(0.2126, 0.7152, 0.0722)); }
vec3 tonemap(vec3 c) { return c / (1.0 + luma(c)); }
vec3 untonemap(vec3 c) { return c / max(1.0 - luma(c), 1e-4); }

// Catmull-Rom weights of a sample at fractional position t for the 4 texels at -1, 0, 1, 2.
vec4 catmullRom(float t) {
    float t2 = t * t, t3 = t2 * t;
    return vec4(-0.5 * t3 + t2 - 0.5 * t, 1.5 * t3 - 2.5 * t2 + 1.0, -1.5 * t3 + 2.0 * t2 + 0.5 * t, 0.5 * t3 - 0.5 * t2);
}

vec3 sampleHistory(vec2 uv, ivec2 size) {
    vec2 p = uv * vec2(size) - 0.5;
    ivec2 base = ivec2(floor(p));
    vec2 f = p - vec2(base);
    vec4 wx = catmullRom(f.x), wy = catmullRom(f.y);
    vec3 sum = vec3(0.0);
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
            ivec2 t = clamp(base + ivec2(i - 1, j - 1), ivec2(0), size - 1);
            sum += texelFetch(uHistory, t, 0).rgb * (wx[i] * wy[j]);
        }
    return max(sum, vec3(0.0));  // the filter's negative lobes can ring below zero at hard edges
}

// The history clipped along the line to the box's centre (Playdead's clip_aabb).
vec3 clipToBox(vec3 history, vec3 centre, vec3 extent) {
    vec3 offset = history - centre;
    vec3 units = abs(offset / max(extent, vec3(1e-6)));
    float largest = max(units.x, max(units.y, units.z));
    return largest > 1.0 ? centre + offset / largest : history;
}

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    ivec2 size = textureSize(uCurrent, 0);
    vec3 current = texelFetch(uCurrent, pixel, 0).rgb;
    float depth = texelFetch(uDepth, pixel, 0).r;
    bool movingHere = uFlags.y > 0.5 && texelFetch(uMotion, pixel, 0).a > 0.5;
    outDepth = movingHere ? -max(depth, 1e-30) : depth;

    // The neighbourhood's moments in tonemapped YCoCg, and its nearest depth.
    vec3 m1 = vec3(0.0), m2 = vec3(0.0);
    ivec2 nearest = pixel;
    float nearestDepth = depth;
    for (int j = -1; j <= 1; ++j)
        for (int i = -1; i <= 1; ++i) {
            ivec2 q = clamp(pixel + ivec2(i, j), ivec2(0), size - 1);
            vec3 c = toYCoCg(tonemap(texelFetch(uCurrent, q, 0).rgb));
            m1 += c;
            m2 += c * c;
            float d = texelFetch(uDepth, q, 0).r;
            if (d > nearestDepth) {
                nearestDepth = d;
                nearest = q;
            }
        }
    m1 /= 9.0;
    vec3 sigma = sqrt(max(m2 / 9.0 - m1 * m1, vec3(0.0)));

    float alpha = max(uBlend.x, 1.0 / (uFlags.x + 1.0));
    vec3 currentMapped = tonemap(current);
    if (uBlend.z < 0.5 || alpha >= 1.0) {
        outHistory = vec4(current, 1.0);
        return;
    }
    // Where the previous frame saw this surface.
    // The motion (uv) of the nearest surface between the previous frame and this one, both unjittered: the
    // history pixel under this pixel's centre is at the centre plus it (the jitter moves samples, not pixels).
    vec2 pixelUv = (vec2(pixel) + 0.5) / vec2(size);
    vec2 previousUv;
    bool moving = false;
    float expectedDepth = 0.0;
    vec4 motion = uFlags.y > 0.5 ? texelFetch(uMotion, nearest, 0) : vec4(0.0);
    if (motion.a > 0.5) {
        previousUv = pixelUv + motion.xy;
        moving = true;
    } else {
        vec3 P = nearestDepth > 0.0 ? viewToWorld(surfacePoint(nearest, vec2(size), nearestDepth))
                                    : transpose(mat3(uView)) * (surfacePoint(nearest, vec2(size), 1.0) * 1e6);  // sky: far away
        vec4 previous = uReproject * vec4(P, 1.0), now = uUnjittered * vec4(P, 1.0);
        previousUv = pixelUv + (previous.xy / previous.w - now.xy / now.w) * 0.5;
        expectedDepth = nearestDepth > 0.0 ? previous.z / previous.w : 0.0;
    }
    bool onScreen = all(greaterThanEqual(previousUv, vec2(0.0))) && all(lessThanEqual(previousUv, vec2(1.0)));
    ivec2 at = clamp(ivec2(previousUv * vec2(size)), ivec2(0), size - 1);  // the history pixel there
    bool disoccluded = false;
    if (onScreen && !moving && depth > 0.0) {
        // Disoccluded when every depth the previous frame had around that place (3x3: its samples were jittered
        // too, so an edge's pixels alternate between the surfaces on either side) lay in front of the surface:
        // something covered it. Farther depths are no disocclusion: a thin or newly sampled surface now in front
        // of what was there (the clip handles its colour). Reversed-Z depth is near / distance, so the threshold
        // is a relative difference of 1 / z.
        disoccluded = true;
        for (int j = -1; j <= 1 && disoccluded; ++j)
            for (int i = -1; i <= 1; ++i) {
                float stored = abs(texelFetch(uHistoryDepth, clamp(at + ivec2(i, j), ivec2(0), size - 1), 0).r);
                if (stored <= expectedDepth * (1.0 + uFlags.z)) {
                    disoccluded = false;
                    break;
                }
            }
    }
    if (!onScreen || disoccluded) {
        outHistory = vec4(current, 1.0);
        return;
    }
    vec3 history = tonemap(sampleHistory(previousUv, size) * uBlend.y);
    // The box's half extent never below the floor: a flat neighbourhood (every sample missed a sub-pixel bar this
    // frame) would otherwise collapse the box onto its mean and erase what the history accumulated of the bar.
    bool wasMoving = texelFetch(uHistoryDepth, at, 0).r < 0.0;
    float clipFloor = wasMoving && !movingHere ? 0.0 : uFlags.w;
    history = fromYCoCg(clipToBox(toYCoCg(history), m1, max(uBlend.w * sigma, vec3(clipFloor))));
    vec3 blended = mix(history, currentMapped, alpha);
    outHistory = vec4(min(untonemap(blended), vec3(64512.0)), 1.0);
}
