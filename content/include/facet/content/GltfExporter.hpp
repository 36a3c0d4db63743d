#pragma once
// glTF 2.0 export of an ECS scene: every entity with a Transform becomes a node (hierarchy kept), meshes with
// their materials, textures (embedded as PNG), perspective cameras and KHR_lights_punctual lights. `.glb` writes
// one binary file; `.gltf` writes JSON with the buffer and images embedded as data URIs. The write is atomic:
// a failed export leaves any previous file untouched.
//
// An entity that only carries a mesh (identity Transform, MeshRenderer, no children, no other components) under
// a parent is written as a primitive of its parent's mesh, which is how the importer represents multi-primitive
// meshes, so import -> export -> import reproduces the same entities.
#include <filesystem>

#include <facet/content/AssetCache.hpp>
#include <facet/core/Error.hpp>
#include <facet/ecs/Registry.hpp>

namespace facet::content {

core::Expected<void> exportGltf(const std::filesystem::path& file, const ecs::Registry& registry, const AssetCache& assets);

}  // namespace facet::content
