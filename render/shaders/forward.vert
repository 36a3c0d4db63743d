#include "frame.glsl"

// The depth prepass and the shading pass must produce bit-identical depth for the EQUAL test.
invariant gl_Position;

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 aTangent;
layout(location = 3) in vec2 aUv;
layout(location = 4) in vec2 aUv1;

// A batch is one instanced draw of one mesh (render/src/passes/DrawBatches.hpp): its instance i draws
// draws[drawOrder[uDrawBase + i]].
layout(std430, binding = SSBO_DRAWS) readonly buffer Draws { GpuDraw draws[]; };
layout(std430, binding = SSBO_DRAW_ORDER) readonly buffer DrawOrder { uint drawOrder[]; };
layout(location = 0) uniform uint uDrawBase;

out vec3 vWorldPosition;
out vec3 vNormal;
out vec4 vTangent;
out vec2 vUv;
out vec2 vUv1;
flat out uint vMaterial;

void main() {
    GpuDraw d = draws[drawOrder[uDrawBase + uint(gl_InstanceID)]];
    vec4 world = d.model * vec4(aPosition, 1.0);
    vWorldPosition = world.xyz;
    vNormal = mat3(d.normal0.xyz, d.normal1.xyz, d.normal2.xyz) * aNormal;
    // normal0.w: the determinant's sign, -1 for mirrored transforms (the bitangent flips too).
    vTangent = vec4(mat3(d.model) * aTangent.xyz, aTangent.w * d.normal0.w);
    vMaterial = d.info.x;
    vUv = aUv;
    vUv1 = aUv1;
    gl_Position = uViewProjection * world;
}
