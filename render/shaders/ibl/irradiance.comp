// Diffuse irradiance cube by direct quadrature: E(n) = sum over every texel of one source level of
// L(w) max(0, n.w) dOmega(w), with each texel's exact solid angle. Used instead of the 9 SH coefficients when
// their band limit misrepresents an environment (small bright sources; EnvironmentLighting.hpp). 8x8 output
// texels per work group share each 64-texel tile of the source, so the source is read once per group.
#include "layouts.glsl"
#include "cubemap.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = UNIT_BAKE_SOURCE) uniform samplerCube uSource;
layout(rgba16f, binding = UNIT_BAKE_OUTPUT) uniform writeonly imageCube uOut;
layout(location = 0) uniform int uSize;         // output face size
layout(location = 1) uniform int uSourceLevel;  // source mip integrated
layout(location = 2) uniform int uSourceSize;   // that mip's face size (a multiple of 8)

shared vec4 tileDirection[64];  // xyz: texel direction, w: its solid angle
shared vec3 tileRadiance[64];

void main() {
    ivec3 id = ivec3(gl_GlobalInvocationID);
    uint t = gl_LocalInvocationIndex;
    vec3 n = cubeDirection(id.z, (vec2(id.xy) + 0.5) / float(uSize));
    vec3 sum = vec3(0.0);
    int texels = 6 * uSourceSize * uSourceSize;
    for (int base = 0; base < texels; base += 64) {
        int i = base + int(t);
        int face = i / (uSourceSize * uSourceSize);
        int rest = i - face * uSourceSize * uSourceSize;
        ivec2 xy = ivec2(rest % uSourceSize, rest / uSourceSize);
        vec3 d = cubeDirection(face, (vec2(xy) + 0.5) / float(uSourceSize));
        tileDirection[t] = vec4(d, cubeTexelSolidAngle(xy, uSourceSize));
        tileRadiance[t] = textureLod(uSource, d, float(uSourceLevel)).rgb;
        barrier();
        for (int k = 0; k < 64; ++k) sum += tileRadiance[k] * (max(dot(n, tileDirection[k].xyz), 0.0) * tileDirection[k].w);
        barrier();
    }
    if (id.x < uSize && id.y < uSize) imageStore(uOut, id, vec4(sum, 1.0));
}
