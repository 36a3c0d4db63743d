#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <imgui.h>

#include <facet/ecs/Hierarchy.hpp>

#include <facet/editor/Gizmo.hpp>

namespace facet::editor {
namespace {

constexpr float kPickPixels = 7.0f;  // how near the cursor must be to a handle
constexpr int kRingSegments = 64;

ImU32 axisColour(int axis, bool hot) {
    if (hot) return IM_COL32(255, 220, 40, 255);
    const ImU32 colours[3] = {IM_COL32(230, 60, 60, 255), IM_COL32(80, 200, 80, 255), IM_COL32(70, 120, 240, 255)};
    return colours[axis];
}

float distanceToSegment(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
    const glm::vec2 ab = b - a;
    const float len2 = glm::dot(ab, ab);
    const float t = len2 > 0.0f ? std::clamp(glm::dot(p - a, ab) / len2, 0.0f, 1.0f) : 0.0f;
    return glm::length(p - (a + ab * t));
}

// Parameter along the line (point, unit axis) of its point nearest the ray; false when they are parallel.
bool nearestOnAxis(const Ray& ray, glm::vec3 point, glm::vec3 axis, float& t) {
    const glm::vec3 w = point - ray.origin;
    const float b = glm::dot(axis, ray.direction);
    const float denom = 1.0f - b * b;
    if (denom < 1e-6f) return false;
    t = (b * glm::dot(ray.direction, w) - glm::dot(axis, w)) / denom;
    return true;
}

bool hitPlane(const Ray& ray, glm::vec3 point, glm::vec3 normal, glm::vec3& hit) {
    const float d = glm::dot(ray.direction, normal);
    if (std::abs(d) < 1e-6f) return false;
    const float t = glm::dot(point - ray.origin, normal) / d;
    if (t <= 0.0f) return false;
    hit = ray.origin + ray.direction * t;
    return true;
}

float snapTo(float v, float step) { return step > 0.0f ? std::round(v / step) * step : v; }

}  // namespace

std::optional<ecs::Transform> Gizmo::update(const EditorCamera& camera, const ViewportRect& viewport, const glm::mat4& parentWorld,
                                            const ecs::Transform& local, ImDrawList* draw, bool viewportHovered) {
    // A parent with a zero scale has no inverse: no drag could be expressed in its frame.
    if (std::abs(glm::determinant(glm::mat3(parentWorld))) < 1e-12f) {
        hoveredAxis_ = activeAxis_ = -1;
        return std::nullopt;
    }
    const glm::mat4 world = parentWorld * ecs::localMatrix(local);
    const glm::vec3 centre(world[3]);
    glm::vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    if (space == GizmoSpace::Local || mode == GizmoMode::Scale)
        for (int i = 0; i < 3; ++i) {
            const glm::vec3 a(world[i]);
            const float len = glm::length(a);
            if (len > 1e-12f) axes[i] = a / len;
        }
    // A constant size on screen: metres per pixel at the centre's depth.
    const float depth = std::max(glm::dot(centre - camera.position(), camera.orientation() * glm::vec3(0, 0, -1)), camera.nearPlane);
    const float metresPerPixel = 2.0f * depth * std::tan(camera.verticalFov * 0.5f) / std::max(viewport.size.y, 1.0f);
    const float handle = handlePixels * metresPerPixel;

    const ImGuiIO& io = ImGui::GetIO();
    const glm::vec2 mouse = glm::vec2(io.MousePos.x, io.MousePos.y) - viewport.origin;
    const Ray ray = camera.ray(mouse, viewport.size);
    auto toScreen = [&](glm::vec3 p, glm::vec2& s) {
        if (!camera.project(p, viewport.size, s)) return false;
        s += viewport.origin;
        return true;
    };
    auto ringPoint = [&](int axis, float angle) {
        const glm::vec3 u = axes[(axis + 1) % 3], v = axes[(axis + 2) % 3];
        return centre + (u * std::cos(angle) + v * std::sin(angle)) * handle;
    };
    // Each handle as screen segments, once: hit-tested below and drawn at the end (a ring, or centre to tip).
    std::vector<std::pair<glm::vec2, glm::vec2>> segments[3];
    for (int axis = 0; axis < 3; ++axis) {
        glm::vec2 a, b;
        if (mode == GizmoMode::Rotate) {
            for (int seg = 0; seg < kRingSegments; ++seg) {
                const float a0 = float(seg) / kRingSegments * 6.2831853f, a1 = float(seg + 1) / kRingSegments * 6.2831853f;
                if (toScreen(ringPoint(axis, a0), a) && toScreen(ringPoint(axis, a1), b)) segments[axis].emplace_back(a, b);
            }
        } else if (toScreen(centre, a) && toScreen(centre + axes[axis] * handle, b)) {
            segments[axis].emplace_back(a, b);
        }
    }

    // Hit test (not while dragging: the grabbed handle stays active).
    if (activeAxis_ < 0) {
        hoveredAxis_ = -1;
        float best = kPickPixels;
        const glm::vec2 m = mouse + viewport.origin;
        for (int axis = 0; axis < 3; ++axis)
            for (const auto& [a, b] : segments[axis])
                if (const float d = distanceToSegment(m, a, b); d < best) best = d, hoveredAxis_ = axis;
    }

    std::optional<ecs::Transform> result;
    const glm::mat3 parentLinear(parentWorld);
    // A press starts a drag only on the viewport itself (not on a popup or widget drawn over a handle).
    if (activeAxis_ < 0 && hoveredAxis_ >= 0 && viewportHovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
        const int axis = hoveredAxis_;
        bool grabbed = false;
        if (mode == GizmoMode::Rotate) {
            glm::vec3 hit;
            grabbed = hitPlane(ray, centre, axes[axis], hit);
            startPoint_ = hit - centre;
        } else {
            grabbed = nearestOnAxis(ray, centre, axes[axis], startParam_);
        }
        if (grabbed) {
            activeAxis_ = axis;
            start_ = local;
        }
    } else if (activeAxis_ >= 0 && !ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
        activeAxis_ = -1;
    } else if (activeAxis_ >= 0) {
        const int axis = activeAxis_;
        // The drag is measured from the press, with the start's axes (the entity moves; the handle's frame does not).
        const glm::mat4 startWorld = parentWorld * ecs::localMatrix(start_);
        const glm::vec3 startCentre(startWorld[3]);
        ecs::Transform next = start_;
        if (mode == GizmoMode::Translate) {
            float t = 0.0f;
            if (nearestOnAxis(ray, startCentre, axes[axis], t)) {
                float moved = t - startParam_;
                if (snap.enabled) moved = snapTo(moved, snap.grid);
                const glm::vec3 worldDelta = axes[axis] * moved;
                next.translation = start_.translation + glm::inverse(parentLinear) * worldDelta;
                result = next;
            }
        } else if (mode == GizmoMode::Rotate) {
            glm::vec3 hit;
            if (hitPlane(ray, startCentre, axes[axis], hit)) {
                const glm::vec3 v = hit - startCentre;
                float angle = std::atan2(glm::dot(glm::cross(startPoint_, v), axes[axis]), glm::dot(startPoint_, v));
                if (snap.enabled) angle = glm::radians(snapTo(glm::degrees(angle), snap.angleDegrees));
                // The world-space turn expressed in the parent's frame (P^-1 turn P, with P the parent's linear part
                // with unit columns, mirrored or not: conjugating a rotation by a reflection is still a rotation),
                // applied before the start rotation.
                const glm::mat3 p(glm::normalize(parentLinear[0]), glm::normalize(parentLinear[1]), glm::normalize(parentLinear[2]));
                const glm::mat3 turn = glm::mat3_cast(glm::angleAxis(angle, axes[axis]));
                next.rotation = glm::normalize(glm::quat_cast(glm::inverse(p) * turn * p) * start_.rotation);
                result = next;
            }
        } else {
            float t = 0.0f;
            if (nearestOnAxis(ray, startCentre, axes[axis], t)) {
                float factor = 1.0f + (t - startParam_) / handle;
                if (snap.enabled) factor = snapTo(factor, snap.scale);
                factor = std::max(factor, 1e-3f);  // a drag through the centre does not mirror or collapse the entity
                next.scale[axis] = start_.scale[axis] * factor;
                result = next;
            }
        }
    }

    // Drawing, on the drawn frame's transform.
    if (draw) {
        for (int axis = 0; axis < 3; ++axis) {
            const bool hot = axis == activeAxis_ || (activeAxis_ < 0 && axis == hoveredAxis_);
            const ImU32 colour = axisColour(axis, hot);
            for (const auto& [a, b] : segments[axis])
                draw->AddLine(ImVec2(a.x, a.y), ImVec2(b.x, b.y), colour, mode == GizmoMode::Rotate ? (hot ? 3.0f : 2.0f) : (hot ? 4.0f : 2.5f));
            if (mode == GizmoMode::Rotate || segments[axis].empty()) continue;
            const glm::vec2 tip = segments[axis].front().second;
            if (mode == GizmoMode::Scale) draw->AddRectFilled(ImVec2(tip.x - 4, tip.y - 4), ImVec2(tip.x + 4, tip.y + 4), colour);
            else draw->AddCircleFilled(ImVec2(tip.x, tip.y), 5.0f, colour);
        }
    }
    return result;
}

}  // namespace facet::editor
