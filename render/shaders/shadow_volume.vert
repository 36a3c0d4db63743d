// Shadow volume triangles (render/src/shadows/ShadowVolumes.hpp): homogeneous render-space vertices, w = 0 for
// those extruded to infinity, which the reversed-Z infinite projection keeps in front of the far plane.
#include "frame.glsl"

layout(location = 0) in vec4 aPosition;

void main() { gl_Position = uViewProjection * aPosition; }
