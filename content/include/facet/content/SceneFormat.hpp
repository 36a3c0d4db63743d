#pragma once
// The native scene format: readable, diff-friendly JSON.
//
//   {
//     "version": 1,
//     "entities": [
//       { "id": 0, "name": "Key light",
//         "components": { "Transform": { "translation": [0, 4, 2] }, "Light": { "type": "spot", "intensity": 800 } } },
//       { "id": 1, "name": "Ball", "parent": "Key light",            // parent by unique name, or by id: "parent": 0
//         "components": { "MeshRenderer": { "mesh": "builtin:sphere" }, "Material": { "roughness": 0.2 } } }
//     ]
//   }
//
// Components and their fields are listed in docs/scene-format.md; fields left out take the component's default.
// Vectors are JSON arrays; quaternions are [x, y, z, w] as in glTF; enums are lower-case strings. Asset paths are
// relative to the scene file and may not leave its directory.
//
// Bad input never half-loads: the whole file is parsed and validated first, and only then are entities created.
// Errors name the file, the JSON pointer of the field, and what was expected.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <facet/content/AssetCache.hpp>
#include <facet/core/Error.hpp>
#include <facet/ecs/Registry.hpp>

namespace facet::content {

inline constexpr int kSceneFormatVersion = 1;

// Loads a scene file into `registry`, adding to what is there. Returns the created entities in file order.
core::Expected<std::vector<ecs::Entity>> loadScene(const std::filesystem::path& file, ecs::Registry& registry,
                                                   AssetCache& assets);

// Same, from text. `displayName` is used in errors; `contentRoot` resolves asset paths (empty: file paths refused).
core::Expected<std::vector<ecs::Entity>> loadSceneFromText(std::string_view text, const std::string& displayName,
                                                           const std::filesystem::path& contentRoot,
                                                           ecs::Registry& registry, AssetCache& assets);

// Serialises every live entity. Asset paths are written relative to `sceneDir`.
core::Expected<std::string> sceneToText(const ecs::Registry& registry, const AssetCache& assets,
                                        const std::filesystem::path& sceneDir);

// Writes the scene atomically: on any failure the previous file is untouched.
core::Expected<void> saveScene(const std::filesystem::path& file, const ecs::Registry& registry,
                               const AssetCache& assets);

}  // namespace facet::content
