#pragma once
// The editor's viewport camera: not a scene entity, never saved. It orbits a target point (yaw about +Y, pitch
// about the camera's right axis), pans the target in the view plane, zooms by distance, flies (the target moves
// with the eye) and frames a bounding sphere so that it fills the vertical field of view.
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace facet::editor {

struct Ray {
    glm::vec3 origin{0.0f};
    glm::vec3 direction{0.0f, 0.0f, -1.0f};  // unit
};

struct EditorCamera {
    glm::vec3 target{0.0f};
    float distance = 8.0f;   // metres from the target
    float yaw = 0.0f;        // radians about +Y; 0 looks down -Z
    float pitch = -0.3f;     // radians; negative looks down
    float verticalFov = 0.87f;
    float nearPlane = 0.05f;

    glm::quat orientation() const;
    glm::vec3 position() const;
    glm::mat4 world() const;  // camera -> world (rigid)
    glm::mat4 view() const;
    glm::mat4 viewProjection(float aspect) const;  // OpenGL clip space (-1..1 depth), for the UI's projections

    // Mouse deltas in framebuffer pixels over a viewport `height` pixels tall.
    void orbit(glm::vec2 deltaPixels);
    void pan(glm::vec2 deltaPixels, float height);
    void zoom(float wheelSteps);                        // each step is 15% closer (or farther)
    void fly(glm::vec3 cameraSpaceMetres);              // moves eye and target together
    void frame(glm::vec3 centre, float radius);        // the sphere fills the view; orientation kept

    // The ray through framebuffer pixel `pixel` (origin top-left) of a `size` viewport.
    Ray ray(glm::vec2 pixel, glm::vec2 size) const;
    // Where world point p lands in the viewport (pixels, origin top-left); false when behind the camera.
    bool project(glm::vec3 p, glm::vec2 size, glm::vec2& pixel) const;
};

}  // namespace facet::editor
