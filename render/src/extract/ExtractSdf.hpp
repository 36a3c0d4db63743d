#pragma once
#include <facet/core/OnceLog.hpp>
// ECS SDF entities -> RenderWorld::sdf (the postfix programs of render/include/facet/render/RenderWorld.hpp).
#include <facet/ecs/Registry.hpp>
#include <facet/render/RenderWorld.hpp>

namespace facet::render {

// Compiles every SDF root (an entity with SdfShape or SdfOp whose parent has neither) with its subtree, in
// render space relative to `origin`. Subtrees with a non-finite or singular transform, and operations without
// SDF children, are skipped with a warning naming the entity.
// `warnings` (may be null) reports each broken shape once across frames.
void extractSdf(const ecs::Registry& registry, const vec3& origin, SdfScene& out, core::OnceLog* warnings);

}  // namespace facet::render
