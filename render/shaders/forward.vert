#include "frame.glsl"

// The depth prepass and the shading pass must produce bit-identical depth for the EQUAL test.
invariant gl_Position;

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 aTangent;
layout(location = 3) in vec2 aUv;
layout(location = 4) in vec2 aUv1;

layout(location = 0) uniform mat4 uModel;
layout(location = 1) uniform mat3 uNormalMatrix;
layout(location = 6) uniform float uDeterminantSign;  // -1 for mirrored transforms: the bitangent flips too

out vec3 vWorldPosition;
out vec3 vNormal;
out vec4 vTangent;
out vec2 vUv;
out vec2 vUv1;

void main() {
    vec4 world = uModel * vec4(aPosition, 1.0);
    vWorldPosition = world.xyz;
    vNormal = uNormalMatrix * aNormal;
    vTangent = vec4(mat3(uModel) * aTangent.xyz, aTangent.w * uDeterminantSign);
    vUv = aUv;
    vUv1 = aUv1;
    gl_Position = uViewProjection * world;
}
