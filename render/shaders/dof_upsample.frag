// Depth of field at half resolution, last step: the half-resolution gather's near and far fields
// (dof_gather.frag with DOF_HALF) are blended over the sharp full-resolution frame. A pixel keeps its own sharp
// colour where its circle of confusion is below half a pixel and takes the half-resolution far field as its
// circle grows to two pixels (about the blur a half-resolution texel already holds); the near field then goes
// over both by its coverage, so a blurred foreground spreads over a sharp background as at full resolution.
// The far field is read from the four nearest half-resolution texels (the targets are point sampled), weighted
// bilinearly and by how close their depth is to the pixel's (relative 1 / z), so a blurred background does not
// pick up the colour of a sharp foreground edge beside it; the near field (premultiplied by its coverage), which
// spreads across depths by design, bilinearly.
// Output alpha is the share of the half-resolution result (blended over the HDR target).
#include "layouts.glsl"

layout(binding = UNIT_DOF_NEAR) uniform sampler2D uNear;  // rgb near colour times a, a its coverage
layout(binding = UNIT_DOF_FAR) uniform sampler2D uFar;
layout(binding = UNIT_DOF_HALF_DEPTH) uniform sampler2D uHalfDepth;
layout(binding = UNIT_SCENE_DEPTH) uniform sampler2D uDepth;
layout(location = 0) uniform vec4 uLens;  // radius scale (full-resolution pixels), 1 / focus distance, near plane, max radius
layout(location = 0) out vec4 outColor;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    float invZ = texelFetch(uDepth, pixel, 0).r / uLens.z;
    float radius = min(abs(uLens.x * (uLens.y - invZ)), uLens.w);
    float own = smoothstep(0.5, 2.0, radius);

    ivec2 halfSize = textureSize(uFar, 0);
    vec2 h = gl_FragCoord.xy * 0.5 - 0.5;  // half-resolution texel coordinates of the pixel's centre
    ivec2 h0 = ivec2(floor(h));
    vec2 f = h - vec2(h0);
    vec3 far = vec3(0.0);
    vec4 near = vec4(0.0);
    float weight = 0.0;
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
            ivec2 t = clamp(h0 + ivec2(i, j), ivec2(0), halfSize - 1);
            float bilinear = (i == 0 ? 1.0 - f.x : f.x) * (j == 0 ? 1.0 - f.y : f.y);
            float other = texelFetch(uHalfDepth, t, 0).r / uLens.z;
            float difference = abs(other - invZ) / max(max(other, invZ), 1e-30);
            float w = bilinear / (0.01 + difference);
            far += texelFetch(uFar, t, 0).rgb * w;
            weight += w;
            near += texelFetch(uNear, t, 0) * bilinear;
        }
    far = weight > 0.0 ? far / weight : vec3(0.0);

    // hdr (1 - own)(1 - a) + far own (1 - a) + near a, as one blend with the result's share as alpha.
    float share = 1.0 - (1.0 - own) * (1.0 - near.a);
    if (share <= 0.0) discard;
    outColor = vec4((far * own * (1.0 - near.a) + near.rgb) / share, share);
}
