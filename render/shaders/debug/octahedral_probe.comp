// Round trip of unit normals through the G-buffer's encoding: octahedral (octahedral.glsl), quantised to 16-bit
// unorm by packUnorm2x16 (round(clamp(c, 0, 1) * 65535), the conversion GL specifies for RG16 colour targets),
// decoded again; so tests measure the GLSL functions the passes use, not a copy.
#include "layouts.glsl"
#include "octahedral.glsl"

layout(local_size_x = 64) in;
layout(std430, binding = SSBO_COMPUTE_INPUT) readonly buffer Directions { vec4 directions[]; };
layout(std430, binding = SSBO_COMPUTE_OUTPUT) writeonly buffer Results { vec4 results[]; };  // 1 per input: the decoded normal
layout(location = 0) uniform uint uCount;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= uCount) return;
    vec2 stored = unpackUnorm2x16(packUnorm2x16(octEncode(directions[i].xyz)));
    results[i] = vec4(octDecode(stored), 0.0);
}
