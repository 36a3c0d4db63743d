// Fuzz target: the mesh readers (OpenMesh: OBJ, OFF, PLY, STL, one executable per FACET_FUZZ_EXTENSION) through
// the asset cache, which validates what OpenMesh returns (indices in range, finite positions) and computes the
// topology shadow volumes need. A load gives a mesh whose indices are all in range, or an error.
#include <cstdlib>

#include <facet/content/AssetCache.hpp>
#include <facet/content/MeshTopology.hpp>

#include "FuzzInput.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto file = facet::fuzz::writeInput(data, size, FACET_FUZZ_EXTENSION);
    facet::content::AssetCache assets;
    auto handle = assets.loadMesh(file.filename().string(), file.parent_path(), "mesh");
    if (!handle) return 0;
    const facet::content::MeshAsset* mesh = assets.mesh(*handle);
    if (!mesh) std::abort();
    for (std::uint32_t i : mesh->data.indices)
        if (i >= mesh->data.positions.size()) std::abort();
    (void)facet::content::computeTopology(mesh->data);
    return 0;
}
