// Screen-space reflections traced from this frame's lit colour (ReflectionSettings::Source::ThisFrame): the
// opaque shading ran with the image-based light alone (SSR_SPLIT) and left each pixel's specular directional
// albedo W and its environment specular light E = W IBL; once the reflections a, SSR exist this adds
// a (W SSR - E) onto the frame (additive blending), which makes the IBL (1 - a) + SSR a of HAS_SSR's shading
// exactly, inside the same split sum. All pre-exposed; no reflection (a = 0) adds nothing.
#include "frame.glsl"

layout(binding = UNIT_REFLECTIONS) uniform sampler2D uReflections;
layout(binding = UNIT_SSR_SPECULAR_ALBEDO) uniform sampler2D uSpecularAlbedo;
layout(binding = UNIT_SSR_ENVIRONMENT_SPECULAR) uniform sampler2D uEnvironmentSpecular;
layout(location = 0) out vec4 outColor;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec4 ssr = texelFetch(uReflections, pixel >> int(uCounts.z), 0);
    if (!(ssr.a > 0.0)) discard;
    vec3 albedo = texelFetch(uSpecularAlbedo, pixel, 0).rgb;
    vec3 environment = texelFetch(uEnvironmentSpecular, pixel, 0).rgb;
    outColor = vec4(ssr.a * (albedo * ssr.rgb - environment), 0.0);
}
