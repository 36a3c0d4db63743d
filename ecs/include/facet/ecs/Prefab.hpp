#pragma once
// Prefab-style instancing: copy an entity subtree. Every copyable component is copied (Hierarchy links are rebuilt
// for the copies, WorldTransform is recomputed by the next propagation); the copy's root is attached to
// `parent` (kNullEntity: a new root). Used for glTF sub-scenes and the editor's duplicate.
#include <facet/ecs/Registry.hpp>

namespace facet::ecs {

// Returns the copy of `root`, or kNullEntity when `root` is stale.
Entity instantiate(Registry& registry, Entity root, Entity parent = kNullEntity);

}  // namespace facet::ecs
