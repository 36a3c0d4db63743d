// FXAA (after Lottes 2009, "FXAA", NVIDIA white paper: the quality preset's structure, written here from its
// description): on the tonemapped, display-encoded frame, a pixel whose 3x3 luma contrast is low is left alone;
// otherwise the edge through it is classified horizontal or vertical from second differences, walked both ways
// along it until the luma of the edge pair changes, and the pixel is re-sampled across the edge by the share of
// the edge's span it lies from the nearer end, or by the subpixel blend of its neighbourhood, whichever is larger.
#include "layouts.glsl"

layout(binding = UNIT_TONEMAP_INPUT) uniform sampler2D uImage;  // display-encoded, point sampled (bilinear below)
layout(location = 0) out vec4 outColor;

const float EDGE_THRESHOLD = 0.125;      // contrast relative to the brightest neighbour below which nothing is done
const float EDGE_THRESHOLD_MIN = 0.0312; // absolute contrast below which nothing is done (dark noise)
const float SUBPIXEL_STRENGTH = 0.75;
const int SEARCH_STEPS = 10;
const float STEP_SIZES[SEARCH_STEPS] = float[](1.0, 1.0, 1.0, 1.0, 1.0, 1.5, 2.0, 2.0, 4.0, 8.0);

vec2 gSize;

vec3 fetch(ivec2 p) { return texelFetch(uImage, clamp(p, ivec2(0), ivec2(gSize) - 1), 0).rgb; }
float luma(vec3 c) { return dot(c, vec3(0.299, 0.587, 0.114)); }

// Bilinear read at `pixel` (continuous pixel coordinates, texel centres at + 0.5).
vec3 bilinear(vec2 pixel) {
    vec2 p = pixel - 0.5;
    ivec2 i = ivec2(floor(p));
    vec2 f = p - vec2(i);
    return mix(mix(fetch(i), fetch(i + ivec2(1, 0)), f.x), mix(fetch(i + ivec2(0, 1)), fetch(i + ivec2(1, 1)), f.x), f.y);
}
float lumaAt(vec2 pixel) { return luma(bilinear(pixel)); }

void main() {
    gSize = vec2(textureSize(uImage, 0));
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec3 centre = fetch(p);
    float m = luma(centre);
    float n = luma(fetch(p + ivec2(0, 1))), s = luma(fetch(p + ivec2(0, -1)));
    float e = luma(fetch(p + ivec2(1, 0))), w = luma(fetch(p + ivec2(-1, 0)));
    float highest = max(max(max(n, s), max(e, w)), m), lowest = min(min(min(n, s), min(e, w)), m);
    float range = highest - lowest;
    if (range < max(EDGE_THRESHOLD_MIN, highest * EDGE_THRESHOLD)) {
        outColor = vec4(centre, 1.0);
        return;
    }
    float ne = luma(fetch(p + ivec2(1, 1))), nw = luma(fetch(p + ivec2(-1, 1)));
    float se = luma(fetch(p + ivec2(1, -1))), sw = luma(fetch(p + ivec2(-1, -1)));
    // Horizontal edge: luma changes along y. Second differences of the three columns / rows.
    float horizontal = abs(nw + sw - 2.0 * w) + 2.0 * abs(n + s - 2.0 * m) + abs(ne + se - 2.0 * e);
    float vertical = abs(nw + ne - 2.0 * n) + 2.0 * abs(w + e - 2.0 * m) + abs(sw + se - 2.0 * s);
    bool isHorizontal = horizontal >= vertical;
    // The side of the edge: towards the neighbour across it with the larger gradient.
    float towardsPositive = isHorizontal ? n : e, towardsNegative = isHorizontal ? s : w;
    float gradientPositive = abs(towardsPositive - m), gradientNegative = abs(towardsNegative - m);
    bool positive = gradientPositive >= gradientNegative;
    float gradient = max(gradientPositive, gradientNegative);
    vec2 across = isHorizontal ? vec2(0.0, 1.0) : vec2(1.0, 0.0);
    vec2 along = isHorizontal ? vec2(1.0, 0.0) : vec2(0.0, 1.0);
    float stepAcross = positive ? 1.0 : -1.0;
    float edgeLuma = 0.5 * (m + (positive ? towardsPositive : towardsNegative));
    // Walk along the edge, half a pixel across (between the pixel and its neighbour), both ways.
    vec2 start = vec2(p) + 0.5 + across * (0.5 * stepAcross);
    vec2 forward = start, backward = start;
    float lumaForward = 0.0, lumaBackward = 0.0;
    bool doneForward = false, doneBackward = false;
    float threshold = 0.25 * gradient;
    for (int i = 0; i < SEARCH_STEPS && !(doneForward && doneBackward); ++i) {
        if (!doneForward) {
            forward += along * STEP_SIZES[i];
            lumaForward = lumaAt(forward) - edgeLuma;
            doneForward = abs(lumaForward) >= threshold;
        }
        if (!doneBackward) {
            backward -= along * STEP_SIZES[i];
            lumaBackward = lumaAt(backward) - edgeLuma;
            doneBackward = abs(lumaBackward) >= threshold;
        }
    }
    float distanceForward = dot(forward - start, along), distanceBackward = dot(start - backward, along);
    bool forwardNearer = distanceForward < distanceBackward;
    float nearest = min(distanceForward, distanceBackward), span = distanceForward + distanceBackward;
    // The end nearer the pixel must bend the right way (its luma on the pixel's side of the edge's mean),
    // else the pixel is inside a straight stretch and keeps its value.
    bool centreBelow = m - edgeLuma < 0.0;
    bool endBends = ((forwardNearer ? lumaForward : lumaBackward) < 0.0) != centreBelow;
    float edgeOffset = endBends ? 0.5 - nearest / span : 0.0;
    // Subpixel: the 3x3 low-pass against the centre, for features thinner than a pixel.
    float average = (2.0 * (n + s + e + w) + ne + nw + se + sw) / 12.0;
    float subpixel = clamp(abs(average - m) / range, 0.0, 1.0);
    subpixel = (-2.0 * subpixel + 3.0) * subpixel * subpixel;
    float offset = max(edgeOffset, subpixel * subpixel * SUBPIXEL_STRENGTH);
    outColor = vec4(bilinear(vec2(p) + 0.5 + across * (offset * stepAcross)), 1.0);
}
