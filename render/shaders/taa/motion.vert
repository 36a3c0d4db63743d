// Temporal anti-aliasing's motion vectors of a moving mesh (TemporalPass): drawn over the frame's depth with
// the same transform as forward.vert (so the depth test GEQUAL passes exactly where the mesh is visible), each
// vertex also taken through its previous frame's matrix into the previous frame's clip space.
#include "frame.glsl"

invariant gl_Position;

layout(location = 0) in vec3 aPosition;
layout(location = 0) uniform mat4 uModel;          // render space, this frame
layout(location = 1) uniform mat4 uPreviousModel;  // render space of this frame, the previous frame's matrix
layout(location = 2) uniform mat4 uReproject;      // this frame's render space -> the previous frame's clip space
layout(location = 3) uniform mat4 uUnjittered;     // this frame's view-projection without the jitter

out vec4 vPreviousClip;
out vec4 vCurrentClip;

void main() {
    vec4 world = uModel * vec4(aPosition, 1.0);
    vPreviousClip = uReproject * (uPreviousModel * vec4(aPosition, 1.0));
    vCurrentClip = uUnjittered * world;
    gl_Position = uViewProjection * world;
}
