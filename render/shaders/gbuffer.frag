// Deferred geometry pass: material inputs into the G-buffer (12 bytes per pixel, layout in docs/architecture.md)
// and emitted radiance straight into the HDR target, which the lighting pass then adds to.
#include "frame.glsl"
#include "material.glsl"
#include "octahedral.glsl"

layout(location = 0) out vec4 outBaseColor;  // SRGB8_ALPHA8: base colour (a unused)
layout(location = 1) out vec2 outNormal;     // RG16: octahedral world normal
layout(location = 2) out vec4 outMaterial;   // RGBA8: metallic, perceptual roughness, occlusion, SDF flag
layout(location = 3) out vec4 outEmission;   // the HDR target: pre-exposed emitted radiance

void main() {
    Surface s = sampleSurface();
    outBaseColor = vec4(s.baseColor.rgb, 1.0);
    outNormal = octEncode(s.n);
    outMaterial = vec4(s.metallic, s.roughness, s.occlusion, 0.0);  // alpha 0: a mesh pixel (sdf_march.frag writes 1)
#ifdef DEBUG_LAMBERT
    outEmission = vec4(0.0, 0.0, 0.0, 1.0);
#else
    // Half the fp16 ceiling: the lighting pass adds at most as much again, so the blended sum stays finite.
    outEmission = vec4(min(s.emissive * uCameraPositionExposure.w, vec3(32256.0)), 1.0);
#endif
}
