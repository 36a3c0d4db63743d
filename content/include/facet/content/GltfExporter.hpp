#pragma once
// glTF 2.0 export of an ECS scene: every entity with a Transform becomes a node (hierarchy kept), meshes with
// their materials, textures, perspective cameras and KHR_lights_punctual lights. `.glb` writes one self-contained
// binary file. `.gltf` writes JSON with the buffer and images embedded as data URIs, or, with the options, the
// buffer as `<name>.bin` beside it and textures that come from image files referenced by relative URI (textures
// without a file of their own, such as procedural ones or a model's embedded images, are always embedded as PNG).
// Writes are atomic: a failed export leaves any previous file untouched.
//
// An entity that only carries a mesh (identity Transform, MeshRenderer, no children, no other components) under
// a parent is written as a primitive of its parent's mesh, which is how the importer represents multi-primitive
// meshes, so import -> export -> import reproduces the same entities.
#include <filesystem>

#include <facet/content/AssetCache.hpp>
#include <facet/core/Error.hpp>
#include <facet/ecs/Registry.hpp>

namespace facet::content {

struct GltfExportOptions {
    bool separateBinary = false;     // .gltf: the buffer in <name>.bin instead of a data URI
    bool referenceTextures = false;  // .gltf: file-backed textures by relative URI instead of embedded PNG
};

core::Expected<void> exportGltf(const std::filesystem::path& file, const ecs::Registry& registry, const AssetCache& assets,
                                const GltfExportOptions& options = {});

}  // namespace facet::content
