// Projects a cube map level onto 9 real SH coefficients of radiance: L_lm = sum over texels of L * Y_lm * dOmega,
// with each texel's exact solid angle. One work group; the coefficient sums are reduced in shared memory.
#include "layouts.glsl"
#include "cubemap.glsl"
#include "sh.glsl"

layout(local_size_x = 128) in;
layout(binding = UNIT_BAKE_SOURCE) uniform samplerCube uSource;
layout(std430, binding = SSBO_COMPUTE_OUTPUT) writeonly buffer Coefficients { vec4 coefficients[9]; };
layout(location = 0) uniform int uLevel;
layout(location = 1) uniform int uSize;  // size of that level

shared vec3 partial[128][9];

void main() {
    uint t = gl_LocalInvocationID.x;
    vec3 sum[9];
    for (int k = 0; k < 9; ++k) sum[k] = vec3(0.0);
    int texels = 6 * uSize * uSize;
    for (int i = int(t); i < texels; i += 128) {
        int face = i / (uSize * uSize);
        int rest = i - face * uSize * uSize;
        ivec2 xy = ivec2(rest % uSize, rest / uSize);
        vec3 d = cubeDirection(face, (vec2(xy) + 0.5) / float(uSize));
        vec3 radiance = textureLod(uSource, d, float(uLevel)).rgb;
        float w = cubeTexelSolidAngle(xy, uSize);
        float y[9];
        shBasis(d, y);
        for (int k = 0; k < 9; ++k) sum[k] += radiance * (y[k] * w);
    }
    for (int k = 0; k < 9; ++k) partial[t][k] = sum[k];
    barrier();
    for (uint stride = 64u; stride > 0u; stride >>= 1u) {
        if (t < stride)
            for (int k = 0; k < 9; ++k) partial[t][k] += partial[t + stride][k];
        barrier();
    }
    if (t == 0u)
        for (int k = 0; k < 9; ++k) coefficients[k] = vec4(partial[0][k], 0.0);
}
