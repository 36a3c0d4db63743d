// Background: the environment seen through each pixel, drawn only where no geometry wrote depth (depth test
// EQUAL against the cleared far value). Pre-exposed like the forward pass.
#include "frame.glsl"
#include "environment.glsl"

in vec2 vUv;
layout(location = 0) out vec4 outColor;

const float MAX_PRE_EXPOSED = 64512.0;

void main() {
    // View-space ray through the pixel from the projection's focal lengths (infinite reversed-Z perspective).
    vec2 ndc = vUv * 2.0 - 1.0 + vec2(uProjection[2][0], uProjection[2][1]);  // + an off-centre projection's shift (TAA jitter)
    vec3 viewRay = vec3(ndc.x / uProjection[0][0], ndc.y / uProjection[1][1], -1.0);
    vec3 worldRay = normalize(transpose(mat3(uView)) * viewRay);
    vec3 radiance = textureLod(uSourceEnvironment, toEnvironment(worldRay), 0.0).rgb * uEnvironmentParams.x;
    outColor = vec4(min(radiance * uCameraPositionExposure.w, vec3(MAX_PRE_EXPOSED)), 1.0);
}
