#pragma once
// Sphere tracing of SDF shapes (render/shaders/include/sdf.glsl). Defaults chosen with `facet bench sdf`.
namespace facet::render {

struct SdfSettings {
    int maxSteps = 128;            // per root and pixel
    float pixelEpsilon = 1.0f;     // a hit is a distance below this many pixel footprints (half-angle x distance)
    float relaxation = 1.6f;       // over-relaxation factor omega (Keinert et al. 2014); 1 turns it off
    float maxDistance = 1.0e5f;    // metres: unbounded roots (planes) are traced this far
    bool generatedShader = false;  // trace with GLSL generated for the scene's tree instead of the node interpreter
};

}  // namespace facet::render
