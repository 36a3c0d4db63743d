#pragma once
// Inspector widgets for the engine's components. Each returns true when the user changed a value.
// (The ECS issue replaces these hand-written panels with ones generated from component reflection.)
#include <facet/content/AssetCache.hpp>
#include <facet/ecs/Components.hpp>

namespace facet::editor {

bool inspect(ecs::Transform& t);
bool inspect(ecs::Camera& c);
bool inspect(ecs::Light& l);
bool inspect(ecs::Material& m, const content::AssetCache& assets);
bool inspect(ecs::MeshRenderer& mr, const content::AssetCache& assets);

}  // namespace facet::editor
