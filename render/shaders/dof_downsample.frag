// Depth of field at half resolution, first step: each half-resolution texel takes the mean colour of its 2x2
// full-resolution pixels and the nearest of their depths (reversed-Z: the largest), so a foreground edge keeps
// its silhouette in the half-resolution gather (dof_gather.frag with DOF_HALF) rather than averaging into the
// background behind it.
#include "layouts.glsl"

layout(binding = UNIT_DOF_COLOR) uniform sampler2D uColor;
layout(binding = UNIT_SCENE_DEPTH) uniform sampler2D uDepth;
layout(location = 0) out vec4 outColor;
layout(location = 1) out float outDepth;

void main() {
    ivec2 size = textureSize(uColor, 0);
    ivec2 base = ivec2(gl_FragCoord.xy) * 2;
    vec3 sum = vec3(0.0);
    float nearest = 0.0, count = 0.0;
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
            ivec2 p = base + ivec2(i, j);
            if (any(greaterThanEqual(p, size))) continue;  // an odd size's last column or row
            sum += texelFetch(uColor, p, 0).rgb;
            nearest = max(nearest, texelFetch(uDepth, p, 0).r);
            count += 1.0;
        }
    outColor = vec4(sum / count, 1.0);
    outDepth = nearest;
}
