// Fuzz target: the glTF importer (validation, tinygltf's parse, accessors, meshes, materials, images) on one
// input taken as a .glb when it starts with the GLB magic, else as a .gltf. Whatever the bytes, the import either
// succeeds or fails with an error naming the file; a failed import creates no entity.
#include <cstdlib>
#include <cstring>

#include <facet/content/GltfImporter.hpp>

#include "FuzzInput.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const bool glb = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
    const auto file = facet::fuzz::writeInput(data, size, glb ? ".glb" : ".gltf");
    facet::ecs::Registry registry;
    facet::content::AssetCache assets;
    // Small limits keep each run fast; the limits themselves are tested elsewhere.
    auto result = facet::content::importGltf(file, registry, assets, {.maxDataUriBytes = std::size_t(1) << 20});
    if (!result && (result.error().file != file.string() || registry.aliveCount() != 0)) std::abort();
    return 0;
}
