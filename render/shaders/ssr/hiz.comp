// Hierarchical-Z pyramid for reflection rays (ssr_trace.frag): level 0 is the frame's depth, each further level
// holds the nearest depth (the largest, reversed-Z) of the 2x2 texels under it, so a ray in front of a texel's
// value is in front of everything that texel covers. The pyramid's level 0 is padded up to a multiple of
// 2^(levels - 1) (padding reads as the far plane, 0), so every level halves exactly and texel x of level L
// covers level-0 texels [x 2^L, (x + 1) 2^L): the tracer walks cells by integer shifts with no rounding.
#include "layouts.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
#ifdef HIZ_FROM_DEPTH
layout(binding = UNIT_SCENE_DEPTH) uniform sampler2D uDepth;
#else
layout(r32f, binding = UNIT_PYRAMID_FINER) uniform readonly image2D uFiner;
#endif
layout(r32f, binding = UNIT_PYRAMID_OUTPUT) uniform writeonly image2D uOut;

void main() {
    ivec2 id = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(uOut);
    if (id.x >= size.x || id.y >= size.y) return;
#ifdef HIZ_FROM_DEPTH
    ivec2 depthSize = textureSize(uDepth, 0);
    float nearest = all(lessThan(id, depthSize)) ? texelFetch(uDepth, id, 0).r : 0.0;
#else
    ivec2 base = id * 2;
    float nearest = max(max(imageLoad(uFiner, base).r, imageLoad(uFiner, base + ivec2(1, 0)).r),
                        max(imageLoad(uFiner, base + ivec2(0, 1)).r, imageLoad(uFiner, base + ivec2(1, 1)).r));
#endif
    imageStore(uOut, id, vec4(nearest));
}
