#pragma once
// The editor's scene operations, each recorded in the History as one undoable step: create, delete and duplicate
// subtrees, reparent keeping the world transform, import a glTF (expanded, or as a SceneInstance reference).
// Also what Play/Stop, framing and export need: the whole world's state, bounding spheres, a subtree export.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <facet/content/AssetCache.hpp>
#include <facet/core/Error.hpp>
#include <facet/ecs/Components.hpp>
#include <facet/ecs/Registry.hpp>

#include <facet/editor/EditorCamera.hpp>
#include <facet/editor/History.hpp>

namespace facet::editor {

ecs::Entity createEntity(ecs::Registry& registry, History& history, const std::string& name, ecs::Entity parent);
// Subtrees of `roots` (a root inside another selected subtree goes with that one).
void deleteSubtrees(ecs::Registry& registry, History& history, const std::vector<ecs::Entity>& roots);
// Copies (ecs::instantiate) under each root's parent, named "<name> copy"; returns the copies' roots.
std::vector<ecs::Entity> duplicateSubtrees(ecs::Registry& registry, History& history, const std::vector<ecs::Entity>& roots);
// `parent` null: make a root. False (and nothing recorded) when a link would make a cycle or an id is stale.
bool reparentKeepingWorld(ecs::Registry& registry, History& history, ecs::Entity child, ecs::Entity parent);
// Writes a transform (a gizmo drag): merged into one step per drag by mergeKey.
void setTransform(ecs::Registry& registry, History& history, ecs::Entity e, const ecs::Transform& t, const std::string& mergeKey);

// Imports a glTF file: its entities under a new root named after the file. asReference: that root holds a
// SceneInstance whose source is the path relative to the scene file's directory (saved as the reference alone,
// re-imported on load). Returns the new root.
core::Expected<ecs::Entity> importModel(ecs::Registry& registry, content::AssetCache& assets, History& history,
                                        const std::string& path, bool asReference, const std::string& scenePath);
// Exports the subtrees to a .glb/.gltf (their world transforms kept: each root's world matrix becomes its local).
core::Expected<void> exportSubtrees(const std::string& path, const ecs::Registry& registry, const content::AssetCache& assets,
                                    const std::vector<ecs::Entity>& roots);

// Every live entity's state (Play), and putting it back (Stop): entities created since are destroyed, destroyed
// ones re-created (the history's aliases follow them).
std::vector<EntityChange> captureWorld(const ecs::Registry& registry, const History& history);
void restoreWorld(ecs::Registry& registry, History& history, const std::vector<EntityChange>& world);

std::vector<ecs::Entity> allEntities(const ecs::Registry& registry);
// World-space bounding sphere of the entities' meshes, SDF shapes and positions (world transforms current).
std::optional<std::pair<glm::vec3, float>> boundingSphere(const ecs::Registry& registry, const content::AssetCache& assets,
                                                          const std::vector<ecs::Entity>& entities);
// World-space box corners of an entity's mesh or SDF shape (8 corners), or nothing when it has neither.
std::optional<std::array<glm::vec3, 8>> worldBox(const ecs::Registry& registry, const content::AssetCache& assets, ecs::Entity e);
// The editor camera looking from the scene's active camera (lowest-index Camera entity), or an overview.
EditorCamera cameraFromScene(const ecs::Registry& registry);
// T * R * S parts of an affine matrix (shear is dropped; a negative determinant goes to scale.x).
ecs::Transform decompose(const glm::mat4& m);

}  // namespace facet::editor
