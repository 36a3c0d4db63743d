// Depth prepass: depth is all it writes (the fixed-function depth test does the work). Alpha-masked materials
// (ALPHA_MASK) discard below their cutoff, so the prepass holds their exact depth too.
#ifdef ALPHA_MASK
#include "material.glsl"
#endif

void main() {
#ifdef ALPHA_MASK
    sampleSurface();
#endif
}
