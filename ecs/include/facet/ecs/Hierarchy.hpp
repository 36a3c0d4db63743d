#pragma once
// Parent/child hierarchy over the Parent component, and the transform system producing WorldTransform.
// First cut: children are found by scanning Parent components (O(n)); the ECS issue makes this O(1).
#include <vector>

#include <facet/ecs/Components.hpp>
#include <facet/ecs/Registry.hpp>

namespace facet::ecs {

// Makes `parent` the parent of `child` (kNullEntity detaches). Refuses (returns false) when either id is stale
// or when the link would create a cycle.
bool setParent(Registry& registry, Entity child, Entity parent);

// The live parent of e, or kNullEntity (no Parent component, or a stale parent id).
Entity parentOf(const Registry& registry, Entity e);

std::vector<Entity> childrenOf(const Registry& registry, Entity e);

// Destroys e and every descendant.
void destroyRecursive(Registry& registry, Entity e);

// Computes WorldTransform for every entity with a Transform, parents before children. A cyclic parent chain is
// cut (the entity where it closes acts as a root); a non-finite local transform makes the world matrices of the
// entity and its subtree NaN, which extraction skips. Both are reported once per call.
// Returns the number of entities updated.
std::size_t updateWorldTransforms(Registry& registry);

// T * R * S for a local transform.
mat4 localMatrix(const Transform& t);

}  // namespace facet::ecs
