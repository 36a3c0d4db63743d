// Stencil shadow volumes' result for the lighting shaders: one bit per shadowed light and pixel, 32 lights per
// layer (render/src/passes/ShadowPass.hpp). A light's slot is GpuLight.colorIntensity.w - 1 (0: unshadowed).
// Needs frame.glsl. Opaque surfaces only: the mask holds the depth buffer's surface at each pixel.
layout(binding = 12) uniform usampler2DArray uShadowMask;

bool inStencilShadow(GpuLight light, vec2 fragCoord) {
    int slot = int(light.colorIntensity.w) - 1;
    if (slot < 0) return false;
    uint bits = texelFetch(uShadowMask, ivec3(ivec2(fragCoord), slot >> 5), 0).r;
    return ((bits >> uint(slot & 31)) & 1u) != 0u;
}
