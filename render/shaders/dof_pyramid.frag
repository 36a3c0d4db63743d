// Depth of field's fast mode (the seed's cheap variant): every pixel reads a blur pyramid of the lit frame
// (blur_pyramid.comp) at the level whose Gaussian matches its circle of confusion's disk, trilinearly between
// levels. A disk of radius r has the variance of a Gaussian of sigma r / 2, and level k's sigma is ~2^(k-1)
// pixels, so the level is log2(r); in-focus pixels (r below half a pixel) read level 0 texel for texel, the
// pinhole frame. There are no near and far fields: a blurred foreground does not spread over what is behind it,
// a blurred background bleeds onto a sharp foreground, and the Gaussian is not the disk; that error is what the
// speed buys (facet bench dof prints both). Radii as dof_gather.frag's.
#include "layouts.glsl"

layout(binding = UNIT_DOF_COLOR) uniform sampler2D uPyramid;
layout(binding = UNIT_SCENE_DEPTH) uniform sampler2D uDepth;
layout(location = 0) uniform vec4 uLens;  // radius scale (pixels), 1 / focus distance, near plane, max radius (pixels)
layout(location = 0) out vec4 outColor;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    float inverseDepth = texelFetch(uDepth, pixel, 0).r / uLens.z;  // 0 for the sky at infinity
    float radius = min(abs(uLens.x * (uLens.y - inverseDepth)), uLens.w);
    if (radius < 0.5) {
        outColor = vec4(texelFetch(uPyramid, pixel, 0).rgb, 1.0);
        return;
    }
    vec2 uv = gl_FragCoord.xy / vec2(textureSize(uPyramid, 0));
    float lod = clamp(log2(radius), 0.0, float(textureQueryLevels(uPyramid) - 1));
    outColor = vec4(textureLod(uPyramid, uv, lod).rgb, 1.0);
}
