#pragma once
// Prefab-style instancing: copy an entity subtree. Every copyable component is copied (Hierarchy links are rebuilt
// for the copies, WorldTransform is recomputed by the next propagation); the copy's root is attached to
// `parent` (kNullEntity: a new root). Used for glTF sub-scenes and the editor's duplicate.
#include <facet/ecs/Registry.hpp>

namespace facet::ecs {

// Returns the copy of `root`, or kNullEntity when `root` is stale.
Entity instantiate(Registry& registry, Entity root, Entity parent = kNullEntity);

// Whether instancing copies components of this type: copyable and default-constructible ones, but Hierarchy and
// WorldTransform (links are rebuilt, world matrices recomputed). The editor's undo snapshots the same set.
bool copiedByInstancing(ComponentId id);
// Copies every component of `src` that instancing copies onto `dst` (same or another registry), marking each
// changed; `dst` must not hold them yet.
void copyComponents(const Registry& from, Entity src, Registry& to, Entity dst);

}  // namespace facet::ecs
