// Temporal anti-aliasing's motion vectors of a moving SDF root (TemporalPass): the frame's depth gives each
// pixel's surface point; where it lies on the root (within its bounds and, by the root's distance, within two
// pixel footprints of its surface: the march stops within one, the depth adds rounding) the point is taken
// where the root's previous matrix had it and into the previous frame's clip space, as taa/motion.frag does for
// meshes; elsewhere nothing is written. One full-screen draw per moving root.
#include "frame.glsl"
#include "sdf.glsl"

layout(binding = UNIT_SCENE_DEPTH) uniform sampler2D uDepth;
layout(location = 0) uniform mat4 uReproject;   // this frame's render space -> the previous frame's clip space
layout(location = 1) uniform mat4 uUnjittered;  // this frame's view-projection without the jitter
layout(location = 2) uniform mat4 uToPrevious;  // render space -> where the root's previous matrix put the point
layout(location = 3) uniform float uRoot;
layout(location = 4) uniform vec4 uFootprint;   // half a pixel's angle at the image centre, -, -, -
layout(location = 0) out vec4 outMotion;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    ivec2 size = textureSize(uDepth, 0);
    float depth = texelFetch(uDepth, pixel, 0).r;
    if (depth <= 0.0) discard;  // the sky
    vec3 viewPoint = surfacePoint(pixel, vec2(size), depth);
    vec3 P = viewToWorld(viewPoint);
    uint r = uint(uRoot);
    GpuSdfRoot root = sdfRoots[r];
    float tolerance = max(4.0 * uFootprint.x * length(viewPoint), 1e-5);
    if (root.boundsMin.w < 0.5 && (any(lessThan(P, root.boundsMin.xyz - tolerance)) || any(greaterThan(P, root.boundsMax.xyz + tolerance)))) discard;
    if (abs(sdfDistance(r, P)) > tolerance) discard;
    vec4 previous = uReproject * (uToPrevious * vec4(P, 1.0)), now = uUnjittered * vec4(P, 1.0);
    outMotion = vec4((previous.xy / previous.w - now.xy / now.w) * 0.5, 0.0, 1.0);
}
