#pragma once
// Sphere tracing of SDF shapes (render/shaders/include/sdf.glsl). Defaults chosen with `facet bench sdf` on the
// cages scene (table in docs/architecture.md): error stops falling past 32-64 steps there, and 128 costs no more
// (rays end early in their roots' bounds) while rays grazing a plane need it; half-pixel hits cost a few percent
// more GPU time than one-pixel hits for a third of the hit error.
namespace facet::render {

struct SdfSettings {
    int maxSteps = 128;            // per root and pixel
    float pixelEpsilon = 0.5f;     // a hit is a distance below this many pixel footprints (half-angle x distance)
    float relaxation = 1.6f;       // over-relaxation factor omega (Keinert et al. 2014); 1 turns it off
    float maxDistance = 1.0e5f;    // metres: unbounded roots (planes) are traced this far
    // Trace with GLSL generated for the scene's tree instead of the node interpreter: measured slower to trace and
    // 16x slower to compile on the cages scene, faster only for shadow rays (docs/architecture.md).
    bool generatedShader = false;
    // Angular radius (radians) that SDF shadows give every light, for their penumbrae: visibility is the
    // narrowest free cone along the shadow ray against a source of that size (Quilez 2010). 0: hard shadows.
    float shadowSoftness = 0.03f;
};

}  // namespace facet::render
