#pragma once
// Render extraction: the only code in render/ that reads the ECS (read-only), as Bevy's extract stage.
// Expects WorldTransform to be up to date (run ecs::updateWorldTransforms first).
#include <optional>

#include <facet/core/OnceLog.hpp>

#include <facet/ecs/Registry.hpp>
#include <facet/render/RenderWorld.hpp>

namespace facet::render {

struct ExtractSettings {
    float aspect = 16.0f / 9.0f;
    std::optional<float> ev100Override;  // replaces the camera's physical exposure when set
    // Reports each warning's cause once across the frames that share it (the caller's frame loop owns it and
    // resets it for a new scene); null: every extraction warns.
    core::OnceLog* warnings = nullptr;
    // Renders from this pose instead of the active camera's (an editor's viewport camera, which is no scene
    // entity); exposure and effects still come from the active camera, or the defaults without one.
    struct View {
        mat4 cameraWorld{1.0f};  // rigid: camera -> world, looking down -Z
        float verticalFov = 0.87f;
        float nearPlane = 0.05f;
    };
    std::optional<View> view = std::nullopt;
};

// The active camera is the Camera entity with the lowest index. A scene with no camera gets a default one that
// frames the scene's draws (and a warning). Entities with non-finite world matrices are skipped with a warning.
RenderWorld extractRenderWorld(const ecs::Registry& registry, const ExtractSettings& settings);

}  // namespace facet::render
