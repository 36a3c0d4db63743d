// One level of a blur pyramid (render/src/passes/BlurPyramid.hpp) from the level above: a 2x downsample with
// the binomial weights (1 3 3 1) / 8 per axis over the 4x4 texels around the 2x2 block (a separable Gaussian of
// sigma ~ 0.87 texels of the finer level, so level k is close to a Gaussian of level 0 with sigma ~ 2^(k-1) px:
// "progressively blurred", not box-filtered). Reads clamp at the borders. Non-finite texels (none should exist;
// the HDR target is clamped below fp16's ceiling) would spread, so they read as black.
#include "layouts.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(rgba16f, binding = UNIT_PYRAMID_FINER) uniform readonly image2D uFiner;
layout(rgba16f, binding = UNIT_PYRAMID_OUTPUT) uniform writeonly image2D uOut;

const float WEIGHTS[4] = float[4](0.125, 0.375, 0.375, 0.125);

void main() {
    ivec2 id = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(uOut);
    if (id.x >= size.x || id.y >= size.y) return;
    ivec2 finer = imageSize(uFiner) - 1;
    vec3 sum = vec3(0.0);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) {
            vec3 c = imageLoad(uFiner, clamp(id * 2 + ivec2(x - 1, y - 1), ivec2(0), finer)).rgb;
            if (any(isnan(c)) || any(isinf(c))) c = vec3(0.0);
            sum += c * (WEIGHTS[x] * WEIGHTS[y]);
        }
    imageStore(uOut, id, vec4(sum, 1.0));
}
