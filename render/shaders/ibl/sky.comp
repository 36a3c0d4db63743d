// Procedural sky into a cube map: a zenith-to-horizon gradient over a ground colour, plus a sun disc. Radiance
// in nits. Used when a scene's Environment names no image (the embedded showcase needs no file).
#include "layouts.glsl"
#include "cubemap.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(rgba16f, binding = UNIT_BAKE_OUTPUT) uniform writeonly imageCube uOut;

layout(location = 0) uniform int uSize;
layout(location = 1) uniform vec3 uZenith;
layout(location = 2) uniform vec3 uHorizon;
layout(location = 3) uniform vec3 uGround;
layout(location = 4) uniform vec4 uSunDirectionCos;  // xyz: unit direction towards the sun; w: cos(angular radius)
layout(location = 5) uniform vec3 uSunRadiance;

vec3 sky(vec3 d) {
    vec3 l;
    if (d.y >= 0.0) {
        l = mix(uZenith, uHorizon, pow(1.0 - d.y, 4.0));
    } else {
        l = mix(uHorizon, uGround, smoothstep(0.0, 0.1, -d.y));  // a soft horizon line, no seam at y = 0
    }
    float cosAngle = dot(d, uSunDirectionCos.xyz);
    if (uSunDirectionCos.w < 1.0 && cosAngle >= uSunDirectionCos.w) l += uSunRadiance;
    return l;
}

void main() {
    ivec3 id = ivec3(gl_GlobalInvocationID);
    if (id.x >= uSize || id.y >= uSize) return;
    vec3 d = cubeDirection(id.z, (vec2(id.xy) + 0.5) / float(uSize));
    imageStore(uOut, id, vec4(min(sky(d), vec3(64512.0)), 1.0));
}
