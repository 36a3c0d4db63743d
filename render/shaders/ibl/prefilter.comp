// Specular prefilter of one output mip level: radiance convolved with the GGX lobe of that level's roughness,
// with n = v = r (Karis 2013, "Real Shading in Unreal Engine 4", split sum), weighted by n.l. Filtered
// importance sampling (Krivanek and Colbert 2008, "Real-time Shading with Filtered Importance Sampling", eq. 13)
// reads each sample from the source mip whose texel solid angle matches the sample's, removing the noise of
// low sample counts at the cost of a little extra blur. Their +1 lod bias is dropped: `facet bench ibl` measured
// it 1.5-3x worse against the exact lobe on potsdamer_platz and no better on studio_small_03 at 64 samples
// (it only helps a tiny sun on an otherwise flat sky).
#include "layouts.glsl"
#include "cubemap.glsl"
#include "sampling.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = UNIT_BAKE_SOURCE) uniform samplerCube uSource;
layout(rgba16f, binding = UNIT_BAKE_OUTPUT) uniform writeonly imageCube uOut;
layout(location = 0) uniform int uSize;          // output level size
layout(location = 1) uniform float uRoughness;   // perceptual
layout(location = 2) uniform uint uSamples;
layout(location = 3) uniform int uSourceSize;    // source level 0 size
layout(location = 4) uniform int uFiltered;      // 1: filtered importance sampling

const float PI = 3.14159265358979;

void main() {
    ivec3 id = ivec3(gl_GlobalInvocationID);
    if (id.x >= uSize || id.y >= uSize) return;
    vec3 n = cubeDirection(id.z, (vec2(id.xy) + 0.5) / float(uSize));
    float r = max(uRoughness, 0.045);
    float alpha = r * r;
    mat3 frame = basisAround(n);
    float texelSolidAngle = 4.0 * PI / (6.0 * float(uSourceSize * uSourceSize));
    vec3 sum = vec3(0.0);
    float weight = 0.0;
    for (uint i = 0u; i < uSamples; ++i) {
        vec3 h = frame * importanceSampleGgx(hammersley(i, uSamples), alpha);
        float NoH = dot(n, h);
        vec3 l = 2.0 * NoH * h - n;
        float NoL = dot(n, l);
        if (NoL <= 0.0) continue;
        float lod = 0.0;
        if (uFiltered == 1) {
            // pdf(l) = D(h) n.h / (4 v.h) = D(h) / 4 with v = n.
            float a2 = alpha * alpha;
            float denom = NoH * NoH * (a2 - 1.0) + 1.0;
            float pdf = a2 / (PI * denom * denom) * 0.25;
            float sampleSolidAngle = 1.0 / (float(uSamples) * pdf + 1e-6);
            lod = max(0.5 * log2(sampleSolidAngle / texelSolidAngle), 0.0);
        }
        sum += textureLod(uSource, l, lod).rgb * NoL;
        weight += NoL;
    }
    imageStore(uOut, id, vec4(sum / max(weight, 1e-6), 1.0));
}
