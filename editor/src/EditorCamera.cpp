#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include <facet/editor/EditorCamera.hpp>

namespace facet::editor {

glm::quat EditorCamera::orientation() const {
    return glm::angleAxis(yaw, glm::vec3(0.0f, 1.0f, 0.0f)) * glm::angleAxis(pitch, glm::vec3(1.0f, 0.0f, 0.0f));
}

glm::vec3 EditorCamera::position() const { return target + orientation() * glm::vec3(0.0f, 0.0f, distance); }

glm::mat4 EditorCamera::world() const {
    glm::mat4 m = glm::mat4_cast(orientation());
    m[3] = glm::vec4(position(), 1.0f);
    return m;
}

glm::mat4 EditorCamera::view() const { return glm::inverse(world()); }

glm::mat4 EditorCamera::viewProjection(float aspect) const {
    return glm::perspective(verticalFov, aspect, nearPlane, 1e5f) * view();
}

void EditorCamera::orbit(glm::vec2 deltaPixels) {
    constexpr float kRadiansPerPixel = 0.005f;
    yaw -= deltaPixels.x * kRadiansPerPixel;
    pitch = std::clamp(pitch - deltaPixels.y * kRadiansPerPixel, -1.55f, 1.55f);  // short of the poles
}

void EditorCamera::pan(glm::vec2 deltaPixels, float height) {
    // One pixel is this many metres at the target's depth, so the point under the cursor stays under it.
    const float metresPerPixel = 2.0f * distance * std::tan(verticalFov * 0.5f) / std::max(height, 1.0f);
    target += orientation() * glm::vec3(-deltaPixels.x * metresPerPixel, deltaPixels.y * metresPerPixel, 0.0f);
}

void EditorCamera::zoom(float wheelSteps) { distance = std::clamp(distance * std::pow(0.85f, wheelSteps), 1e-3f, 1e5f); }

void EditorCamera::fly(glm::vec3 cameraSpaceMetres) { target += orientation() * cameraSpaceMetres; }

void EditorCamera::frame(glm::vec3 centre, float radius) {
    target = centre;
    distance = std::max(radius, 1e-3f) / std::sin(verticalFov * 0.5f);
}

Ray EditorCamera::ray(glm::vec2 pixel, glm::vec2 size) const {
    const float aspect = size.x / std::max(size.y, 1.0f);
    const float t = std::tan(verticalFov * 0.5f);
    const glm::vec2 ndc(2.0f * pixel.x / size.x - 1.0f, 1.0f - 2.0f * pixel.y / size.y);
    const glm::vec3 dir = glm::normalize(glm::vec3(ndc.x * t * aspect, ndc.y * t, -1.0f));
    return Ray{position(), glm::normalize(orientation() * dir)};
}

bool EditorCamera::project(glm::vec3 p, glm::vec2 size, glm::vec2& pixel) const {
    const glm::vec4 clip = viewProjection(size.x / std::max(size.y, 1.0f)) * glm::vec4(p, 1.0f);
    if (clip.w <= 1e-6f) return false;
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    pixel = glm::vec2((ndc.x + 1.0f) * 0.5f * size.x, (1.0f - ndc.y) * 0.5f * size.y);
    return true;
}

}  // namespace facet::editor
