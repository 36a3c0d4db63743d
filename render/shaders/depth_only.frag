// Depth prepass: depth is all it writes (the fixed-function depth test does the work). Alpha-masked materials
// (ALPHA_MASK) discard below their cutoff, so the prepass holds their exact depth too. With SSR_SURFACE (a frame
// with screen-space reflections on a forward path) it also writes the thin target the reflection rays start
// from: the shading normal (octahedral) and perceptual roughness, as the opaque pass will shade them.
#if defined(ALPHA_MASK) || defined(SSR_SURFACE)
#include "material.glsl"
#endif
#ifdef SSR_SURFACE
#include "octahedral.glsl"
layout(location = 0) out vec4 outSurface;  // RGBA16: octahedral normal, roughness, 1 (a surface)
#endif

void main() {
#ifdef SSR_SURFACE
    Surface s = sampleSurface();
    outSurface = vec4(octEncode(s.n), clamp(s.roughness, 0.0, 1.0), 1.0);
#elif defined(ALPHA_MASK)
    sampleSurface();
#endif
}
