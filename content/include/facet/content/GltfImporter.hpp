#pragma once
// glTF 2.0 import (.gltf with external or data-URI buffers and images, .glb) through tinygltf.
//
// Nodes become entities with Transform and hierarchy (TRS, or a matrix decomposed into TRS; a matrix with shear
// is rejected). Each mesh primitive becomes an entity with MeshRenderer and Material under its node; triangle
// strips and fans are converted to triangles, points and lines are skipped with a warning. Accessors are read
// with bounds checks (strides, normalised integers, sparse accessors); indices past the vertex count and
// non-finite positions are errors. Missing normals are generated (area- and angle-weighted), tangents from the
// UVs (MikkTSpace-style, see MeshData.hpp) unless the file has usable ones.
// Cameras (perspective) become Camera, KHR_lights_punctual lights become Light in the same units. Materials:
// metallic-roughness factors and textures, normal scale, occlusion strength, emissive (+ KHR_materials_emissive
// _strength), alpha mode and cutoff, double-sided. An unsupported extension in extensionsRequired fails with its
// name; an unsupported optional one is a warning. Files referenced by the asset must stay inside its directory.
//
// Nothing is created in the registry unless the whole file imports.
#include <filesystem>
#include <string>
#include <vector>

#include <facet/content/AssetCache.hpp>
#include <facet/core/Error.hpp>
#include <facet/ecs/Registry.hpp>

namespace facet::content {

struct GltfImportTimings {
    double parseMs = 0.0;       // tinygltf: JSON/GLB parse, buffer loads (image decoding excluded)
    double decodeMs = 0.0;      // image decoding (inside tinygltf's image callback)
    double meshMs = 0.0;        // accessor reads, primitive conversion, normals and tangents
    double sceneMs = 0.0;       // materials, textures into the cache, nodes -> entities
};

struct GltfImport {
    std::vector<ecs::Entity> roots;     // the scene's root nodes
    std::vector<ecs::Entity> entities;  // every entity created
    std::vector<std::string> warnings;  // "pointer: what was wrong and what was done instead [rule]"; also logged
    std::vector<std::string> notes;     // the validation's info findings (also logged at info level)
    std::size_t cameras = 0, lights = 0, meshes = 0;
    GltfImportTimings timings;
};

struct GltfImportOptions {
    // Largest data URI (buffer or image, in characters of base64) accepted: a file may be large, but one inline
    // blob decoding to hundreds of MiB is refused before it is decoded.
    std::size_t maxDataUriBytes = std::size_t(256) << 20;
};

core::Expected<GltfImport> importGltf(const std::filesystem::path& file, ecs::Registry& registry, AssetCache& assets,
                                      const GltfImportOptions& options = {});

// Milliseconds tinygltf alone takes to load `file` with its default settings (parse + buffers + image decode),
// the baseline `facet bench import` compares a full import against. Negative when tinygltf fails.
double tinygltfBareLoadMs(const std::filesystem::path& file);

}  // namespace facet::content
