// Screen-space reflections' resolve (ReflectionSettings::resolve): the traced reflections (ssr/trace.frag, a ray
// per pixel or per 2x2 block) filtered into a full-resolution target that shading and the composite read. Each
// pixel gathers the rays started around it (ssr_start.glsl: 3x3 pixels, or the 3x3 blocks around its own at
// half resolution) with a joint bilateral weight: a Gaussian of the distance from the pixel to where each ray
// started (sigma wider at half resolution, and with roughness, whose reflections the cone already blurs), the
// relative difference of their view depths (within 5%) and the agreement of their normals, so a reflection does
// not bleed across silhouettes or creases. Confidence is averaged, radiance weighted by it (a miss carries no
// radiance) and by 1 / (1 + luminance). With jittered half-resolution starts this turns the blocks' fixed corner into noise and removes it.
#include "frame.glsl"
#include "octahedral.glsl"
#include "ssr_start.glsl"

layout(binding = UNIT_SSR_HI_Z) uniform sampler2D uHiZ;
#ifdef SSR_GBUFFER
layout(binding = UNIT_GBUFFER_NORMAL) uniform sampler2D uNormals;
layout(binding = UNIT_GBUFFER_MATERIAL) uniform sampler2D uMaterial;
#else
layout(binding = UNIT_SSR_SURFACE) uniform sampler2D uSurface;  // octahedral normal, roughness, 1 where a surface is
#endif
layout(binding = UNIT_SSR_TRACED) uniform sampler2D uTraced;
layout(location = 0) uniform vec4 uTarget;  // width, height, -, -
layout(location = 4) uniform int uStartShift;
layout(location = 5) uniform int uStartJitter;
layout(location = 0) out vec4 outReflection;

bool surfaceAt(ivec2 pixel, out vec3 n, out float roughness) {
#ifdef SSR_GBUFFER
    n = octDecode(texelFetch(uNormals, pixel, 0).rg);
    roughness = texelFetch(uMaterial, pixel, 0).g;
    return texelFetch(uHiZ, pixel, 0).r > 0.0;
#else
    vec4 s = texelFetch(uSurface, pixel, 0);
    n = octDecode(s.rg);
    roughness = s.b;
    return s.a > 0.5;
#endif
}

void main() {
    outReflection = vec4(0.0);
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    float depth = texelFetch(uHiZ, pixel, 0).r;
    vec3 n;
    float roughness;
    if (depth <= 0.0 || !surfaceAt(pixel, n, roughness)) return;
    float nearPlane = uProjection[3][2];
    float distance = nearPlane / depth;
    float sigma = (uStartShift > 0 ? 0.6 : 0.35) + 1.5 * roughness;
    ivec2 size = ivec2(uTarget.xy), tracedSize = textureSize(uTraced, 0);
    ivec2 own = pixel >> uStartShift;
    float weights = 0.0, confidence = 0.0, radianceWeights = 0.0;
    vec3 radiance = vec3(0.0);
    for (int j = -1; j <= 1; ++j)
        for (int i = -1; i <= 1; ++i) {
            ivec2 block = own + ivec2(i, j);
            if (any(lessThan(block, ivec2(0))) || any(greaterThanEqual(block, tracedSize))) continue;
            ivec2 start = min(ssrStartPixel(block, uStartShift, uStartJitter), size - 1);
            float startDepth = texelFetch(uHiZ, start, 0).r;
            vec3 startNormal;
            float unusedRoughness;
            if (startDepth <= 0.0 || !surfaceAt(start, startNormal, unusedRoughness)) continue;
            vec2 offset = vec2(start - pixel);
            float w = exp(-dot(offset, offset) / (2.0 * sigma * sigma));
            w *= max(1.0 - abs(nearPlane / startDepth - distance) / (0.05 * distance), 0.0);
            w *= pow(max(dot(startNormal, n), 0.0), 16.0);
            if (!(w > 0.0)) continue;
            vec4 traced = texelFetch(uTraced, block, 0);
            weights += w;
            confidence += traced.a * w;
            // Radiance weighted by 1 / (1 + luminance) of the pre-exposed value (Karis 2014): a bright neighbour
            // (a light's reflection) does not spread its energy over pixels whose own rays missed it.
            float r = traced.a * w / (1.0 + dot(traced.rgb, vec3(0.2126, 0.7152, 0.0722)));
            radiance += traced.rgb * r;
            radianceWeights += r;
        }
    if (!(weights > 0.0) || !(radianceWeights > 0.0)) return;
    outReflection = vec4(radiance / radianceWeights, confidence / weights);
}
