#pragma once
// Scenes compiled into the binary (content/scenes/*.json), loadable by name with no file on disk.
#include <string>
#include <string_view>
#include <vector>

#include <facet/content/SceneFormat.hpp>

namespace facet::content {

struct BuiltinScene {
    std::string name;         // e.g. "showcase"
    std::string description;  // the scene file's "description" field
};

std::vector<BuiltinScene> builtinScenes();
bool isBuiltinScene(std::string_view name);

// Loads built-in scene `name` into the registry; built-in scenes reference only builtin: assets.
core::Expected<std::vector<ecs::Entity>> loadBuiltinScene(std::string_view name, ecs::Registry& registry,
                                                          AssetCache& assets);

}  // namespace facet::content
