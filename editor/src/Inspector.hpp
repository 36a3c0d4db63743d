#pragma once
// The inspector, generated from component reflection: every reflected component an entity has gets a panel
// with a widget per field (ranges, units, colours and angles from the field hints), so a newly reflected
// component appears here with no editor code.
#include <functional>
#include <string>

#include <facet/content/AssetCache.hpp>
#include <facet/ecs/Reflection.hpp>
#include <facet/ecs/Registry.hpp>

namespace facet::editor {

// Draws one component's fields; returns the name of the field the user changed, or null.
// Meshes and textures are picked from the asset cache (and the built-in meshes) or loaded from a typed path; a
// load's failure is left in `error`.
const char* inspectComponent(const ecs::ComponentInfo& info, void* component, content::AssetCache& assets,
                             const std::function<void(const std::string&)>& remember, std::string& error);

// What the inspector did this frame: an edit to record (merged while one field is being dragged or typed into).
struct InspectorResult {
    bool edited = false;
    std::string label;     // for the history list: "Light.intensity", "Add Light", ...
    std::string mergeKey;  // field edits: entity, component and field; empty for add and remove
    std::string error;     // an asset that failed to load (shown by the editor)
};

// Panels for every reflected component of `e`, plus an "Add component" menu. Changes are reported to the
// registry through markChanged, so change detection (and transform propagation) sees them. `remember` is called
// after the widgets a test may drive ("inspector.<Component>.<field>", "inspector.add", "inspector.add.<Component>",
// "inspector.<Component>.remove").
InspectorResult inspectEntity(ecs::Registry& registry, ecs::Entity e, content::AssetCache& assets,
                              const std::function<void(const std::string&)>& remember);

}  // namespace facet::editor
