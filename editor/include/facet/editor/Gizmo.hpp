#pragma once
// Translate, rotate and scale handles over the viewport, drawn with ImGui's draw lists (Debian ships no gizmo
// library). Handles are a constant size on screen. A drag works on the ray under the mouse, not on pixel deltas:
// translation follows the point of the axis nearest the ray (so the grabbed point stays under the cursor when
// the axis lies in the view plane), rotation the angle of the ray's hit on the ring's plane, scale the axis
// parameter relative to the handle length. Snapping rounds the drag's total to the grid step, angle step or
// scale step. World space moves and rotates along the world axes, local along the entity's; scale is always
// along the entity's own axes.
#include <optional>

#include <glm/glm.hpp>

#include <facet/ecs/Components.hpp>

#include <facet/editor/EditorCamera.hpp>

struct ImDrawList;  // Dear ImGui's, which the editor's headers do not include

namespace facet::editor {

enum class GizmoMode { Translate, Rotate, Scale };
enum class GizmoSpace { World, Local };

struct GizmoSnap {
    bool enabled = false;
    float grid = 0.25f;          // metres
    float angleDegrees = 15.0f;
    float scale = 0.1f;          // of the starting scale
};

// Where the viewport is: the image's top-left in ImGui screen coordinates and its size in pixels.
struct ViewportRect {
    glm::vec2 origin{0.0f};
    glm::vec2 size{1.0f};
};

class Gizmo {
public:
    GizmoMode mode = GizmoMode::Translate;
    GizmoSpace space = GizmoSpace::World;
    GizmoSnap snap;
    float handlePixels = 90.0f;  // handle length on screen

    // Draws the handles for an entity whose local transform is `local` under a parent world matrix, hit-tests
    // the mouse and runs a drag (begun only while the viewport image is hovered). Returns the new local transform
    // while a drag changes it.
    std::optional<ecs::Transform> update(const EditorCamera& camera, const ViewportRect& viewport, const glm::mat4& parentWorld,
                                         const ecs::Transform& local, ImDrawList* draw, bool viewportHovered);
    bool hovered() const { return hoveredAxis_ >= 0; }
    bool dragging() const { return activeAxis_ >= 0; }

private:
    int hoveredAxis_ = -1, activeAxis_ = -1;
    ecs::Transform start_;
    glm::vec3 startPoint_{0.0f};  // translate, scale: axis parameter at the press (x); rotate: the hit vector
    float startParam_ = 0.0f;
};

}  // namespace facet::editor
