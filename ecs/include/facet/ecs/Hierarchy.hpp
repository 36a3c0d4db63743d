#pragma once
// Parent/child hierarchy over the Hierarchy component, and transform propagation.
//
// Links are a doubly linked sibling list per parent: setParent is O(1) plus an O(depth) cycle check. Destroying
// an entity with plain Registry::destroy unlinks it (its children become roots); destroyRecursive removes the
// whole subtree. Traversals visit parents before children.
//
// Transform propagation recomputes only dirty subtrees: an entity is dirty when its Transform was added or
// changed (Registry::patch / markChanged / emplace) or its parent changed since the previous update. Writing a
// Transform through a plain reference does not mark it: use patch() or markChanged<Transform>().
#include <functional>
#include <vector>

#include <facet/ecs/Components.hpp>
#include <facet/ecs/Registry.hpp>

namespace facet::ecs {

// Makes `parent` the parent of `child` (kNullEntity detaches). Refuses (returns false) when either id is stale
// or when the link would create a cycle.
bool setParent(Registry& registry, Entity child, Entity parent);

// The live parent of e, or kNullEntity.
Entity parentOf(const Registry& registry, Entity e);

std::vector<Entity> childrenOf(const Registry& registry, Entity e);

// Calls f(Entity) for `root` and every descendant, parents before children (pre-order).
template <class F>
void forEachInSubtree(const Registry& registry, Entity root, F&& f);

// Calls f(Entity, depth) for every entity in the hierarchy, level by level (all depth-0 roots first).
void forEachByDepth(const Registry& registry, const std::function<void(Entity, std::uint32_t)>& f);

// Destroys e and every descendant.
void destroyRecursive(Registry& registry, Entity e);

// Updates WorldTransform for entities whose Transform or parent changed since the last call, and for their
// descendants; the first call on a registry updates everything. A cyclic chain cannot be built through
// setParent; a non-finite local transform makes the world matrices of the entity and its subtree NaN, which
// render extraction skips (reported once per call). Returns the number of entities updated.
std::size_t updateWorldTransforms(Registry& registry);

// Recomputes every WorldTransform (the reference the incremental update is tested against).
std::size_t updateAllWorldTransforms(Registry& registry);

// T * R * S for a local transform.
mat4 localMatrix(const Transform& t);

template <class F>
void forEachInSubtree(const Registry& registry, Entity root, F&& f) {
    if (!registry.valid(root)) return;
    std::vector<Entity> stack{root};
    while (!stack.empty()) {
        const Entity e = stack.back();
        stack.pop_back();
        f(e);
        if (const Hierarchy* h = registry.tryGet<Hierarchy>(e))
            for (Entity c = h->firstChild; registry.valid(c); c = registry.get<Hierarchy>(c).nextSibling) stack.push_back(c);
    }
}

}  // namespace facet::ecs
