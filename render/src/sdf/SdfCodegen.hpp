#pragma once
// The scene's SDF programs as straight-line GLSL (SdfSettings::generatedShader): each root becomes a function
// whose primitive kinds, operations and stack slots are constants, so the compiler folds the interpreter's
// branches away; node parameters still come from the node buffer, so moving or resizing shapes needs no new
// shader, only changing the tree does. `facet bench sdf` measures it against the interpreter.
#include <string>

#include <facet/render/RenderWorld.hpp>

namespace facet::render::sdf {

// The definition of `float sdfDistance(uint r, vec3 p)` for every root of `scene`, on one line (it is passed to
// the shader as the body of the SDF_GENERATED_CODE define).
std::string generateDistanceFunction(const SdfScene& scene);

}  // namespace facet::render::sdf
