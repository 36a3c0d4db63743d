#pragma once
// The inspector, generated from component reflection: every reflected component an entity has gets a panel
// with a widget per field (ranges, units, colours and angles from the field hints), so a newly reflected
// component appears here with no editor code.
#include <facet/content/AssetCache.hpp>
#include <facet/ecs/Reflection.hpp>
#include <facet/ecs/Registry.hpp>

namespace facet::editor {

// Draws one component's fields; returns true when the user changed a value.
bool inspectComponent(const ecs::ComponentInfo& info, void* component, const content::AssetCache& assets);

// Panels for every reflected component of `e`, plus an "Add component" menu. Changes are reported to the
// registry through markChanged, so change detection (and transform propagation) sees them.
void inspectEntity(ecs::Registry& registry, ecs::Entity e, content::AssetCache& assets);

}  // namespace facet::editor
