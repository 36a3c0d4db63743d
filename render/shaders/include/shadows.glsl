// Stencil shadow volumes' result for the lighting shaders: one bit per shadowed light and pixel, 32 lights per
// layer (render/src/passes/ShadowPass.hpp), and with HAS_SDF_SHADOWS the SDF casters' visibility, one layer per
// shadowed light. A light's slot is GpuLight.colorIntensity.w - 1 (0: unshadowed).
// Needs frame.glsl. Opaque surfaces only: the mask holds the depth buffer's surface at each pixel.
layout(binding = UNIT_SHADOW_MASK) uniform usampler2DArray uShadowMask;

#ifdef HAS_SDF_SHADOWS
// Per shadowed light (layer = slot): the fraction of the light that passes SDF casters, penumbrae included.
layout(binding = UNIT_SDF_SHADOWS) uniform sampler2DArray uSdfShadows;
#endif

// The fraction of `light` that reaches this pixel's surface: 0 inside a stencil (mesh) shadow, else the SDF
// casters' visibility (1 without SDF shadows).
float shadowVisibility(GpuLight light, vec2 fragCoord) {
    int slot = int(light.colorIntensity.w) - 1;
    if (slot < 0) return 1.0;
    uint bits = texelFetch(uShadowMask, ivec3(ivec2(fragCoord), slot >> 5), 0).r;
    if (((bits >> uint(slot & 31)) & 1u) != 0u) return 0.0;
#ifdef HAS_SDF_SHADOWS
    return texelFetch(uSdfShadows, ivec3(ivec2(fragCoord), slot), 0).r;
#else
    return 1.0;
#endif
}
