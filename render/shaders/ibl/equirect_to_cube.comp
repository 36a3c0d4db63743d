// Equirectangular (latitude-longitude) HDR image -> cube map. Direction convention (shared with
// render/src/ibl/EnvironmentMapping.hpp): u = 0.5 + atan(d.x, -d.z) / 2pi, v = acos(d.y) / pi, so the image's
// centre column faces -Z (the default camera's view) and its top row is straight up.
#include "layouts.glsl"
#include "cubemap.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(rgba16f, binding = UNIT_BAKE_OUTPUT) uniform writeonly imageCube uOut;
layout(binding = UNIT_BAKE_SOURCE) uniform sampler2D uEquirect;
layout(location = 0) uniform int uSize;
layout(location = 1) uniform float uSourceLod;  // mip of the equirect whose texels match 2x2 samples per cube texel

const float PI = 3.14159265358979;

void main() {
    ivec3 id = ivec3(gl_GlobalInvocationID);
    if (id.x >= uSize || id.y >= uSize) return;
    // Average a 2x2 grid inside the texel so a source finer than the cube is not point-sampled.
    vec3 sum = vec3(0.0);
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
            vec3 d = cubeDirection(id.z, (vec2(id.xy) + (vec2(i, j) + 0.5) * 0.5) / float(uSize));
            vec2 uv = vec2(0.5 + atan(d.x, -d.z) / (2.0 * PI), acos(clamp(d.y, -1.0, 1.0)) / PI);
            sum += textureLod(uEquirect, uv, uSourceLod).rgb;
        }
    imageStore(uOut, id, vec4(min(sum * 0.25, vec3(64512.0)), 1.0));
}
