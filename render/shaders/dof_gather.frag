// Depth of field by gathering (scatter as gather), in two fields. Every pixel visits the samples of a
// golden-angle spiral over a disk of the largest blur radius and takes those whose own circle of confusion
// reaches it, each weighted by its disk's density area / (pi r^2), so a blurred point spreads its energy over
// its disk as the thin lens spreads it.
// - The far field (at or behind the focus plane): a sample behind the pixel reaches it only within the pixel's
//   own circle, so a blurred background does not bleed onto an in-focus foreground.
// - The near field (in front of the focus plane) is gathered apart, and its summed density is the share of the
//   pixel its disks cover: composited over the far field with that alpha, a blurred foreground spreads over
//   what is behind it and turns translucent at its own edge. Where no far sample reaches a pixel (behind a
//   blurred foreground), the far field is the mean of the far samples around it: what the foreground hides is
//   not in the frame, and the nearest visible background stands in for it.
// At half resolution the colour and depth are dof_downsample.frag's and the radii are in half-resolution pixels.
// Radii as DepthOfFieldPass's CircleOfConfusion (the reference tracer's thin lens); depth is reversed-Z with
// an infinite far plane.
#include "layouts.glsl"

layout(binding = UNIT_DOF_COLOR) uniform sampler2D uColor;
layout(binding = UNIT_SCENE_DEPTH) uniform sampler2D uDepth;
layout(location = 0) uniform vec4 uLens;  // radius scale (pixels), 1 / focus distance, near plane, max radius (pixels)
layout(location = 1) uniform int uSamples;
#ifdef DOF_HALF
// Half resolution (DepthOfFieldPass): the fields stay apart for dof_upsample.frag to blend over the sharp frame.
layout(location = 0) out vec4 outNear;  // rgb near colour times its coverage, a the coverage
layout(location = 1) out vec4 outFar;
#else
layout(location = 0) out vec4 outColor;
#endif

const float PI = 3.14159265358979;
const float GOLDEN_ANGLE = 2.39996322972865;
const float NEAR_THRESHOLD = 0.5;  // pixels: a circle smaller than half a pixel is in focus

// 1 / view depth at a pixel (0 for the sky at infinity: depth = near / z).
float inverseDepth(ivec2 p) { return texelFetch(uDepth, p, 0).r / uLens.z; }

// Signed radius in pixels (< 0 in front of the focus plane), clamped to the largest.
float cocRadius(float invZ) { return clamp(uLens.x * (uLens.y - invZ), -uLens.w, uLens.w); }

float density(float radius) { return 1.0 / (PI * max(radius * radius, 0.25)); }

void main() {
    ivec2 size = textureSize(uColor, 0);
    ivec2 centre = ivec2(gl_FragCoord.xy);
    float centreInvZ = inverseDepth(centre);
    float centreRadius = cocRadius(centreInvZ);
    vec3 centreColor = texelFetch(uColor, centre, 0).rgb;
    vec3 nearSum = vec3(0.0), farSum = vec3(0.0), farAny = vec3(0.0);
    float nearWeight = 0.0, farWeight = 0.0, farCount = 0.0;
    if (centreRadius < -NEAR_THRESHOLD) {
        nearSum = centreColor * density(centreRadius);
        nearWeight = density(centreRadius);
    } else {
        farSum = centreColor * density(centreRadius);
        farWeight = density(centreRadius);
    }
    float sampleArea = PI * uLens.w * uLens.w / float(uSamples);  // pixels each sample stands for
    for (int i = 0; i < uSamples; ++i) {
        float r = uLens.w * sqrt((float(i) + 0.5) / float(uSamples));
        float a = float(i) * GOLDEN_ANGLE;
        vec2 offset = r * vec2(cos(a), sin(a));
        ivec2 p = clamp(centre + ivec2(round(offset)), ivec2(0), size - 1);
        float invZ = inverseDepth(p);
        float signedRadius = cocRadius(invZ);
        vec3 color = texelFetch(uColor, p, 0).rgb;
        if (signedRadius < -NEAR_THRESHOLD) {
            float radius = -signedRadius;
            float w = sampleArea * clamp(radius - length(offset) + 0.5, 0.0, 1.0) * density(radius);
            nearSum += color * w;
            nearWeight += w;
        } else {
            float radius = abs(signedRadius);
            if (invZ < centreInvZ) radius = min(radius, abs(centreRadius));  // behind the pixel
            float w = sampleArea * clamp(radius - length(offset) + 0.5, 0.0, 1.0) * density(radius);
            farSum += color * w;
            farWeight += w;
            farAny += color;
            farCount += 1.0;
        }
    }
    vec3 near = nearWeight > 0.0 ? nearSum / nearWeight : vec3(0.0);
    vec3 far = farWeight > 1e-4 ? farSum / farWeight : (farCount > 0.0 ? farAny / farCount : near);
    float coverage = clamp(nearWeight, 0.0, 1.0);
#ifdef DOF_HALF
    outNear = vec4(near * coverage, coverage);
    outFar = vec4(far, 1.0);
#else
    outColor = vec4(mix(far, near, coverage), 1.0);
#endif
}
