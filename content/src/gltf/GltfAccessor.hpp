#pragma once
// Bounds-checked reading of glTF accessors into plain arrays (float vectors or 32-bit indices), including byte
// strides, normalised integer components (glTF 2.0 section 3.11) and sparse substitution.
#include <tiny_gltf.h>

#include <cstdint>
#include <string>
#include <vector>

#include <facet/core/Error.hpp>

namespace facet::content::gltf {

inline constexpr std::size_t kMaxAccessorCount = std::size_t(1) << 26;  // 67M elements: refuse absurd counts

// Reads accessor `index` as `components` floats per element. `field` names it in errors (e.g. "meshes/0/...").
core::Expected<std::vector<float>> readFloats(const tinygltf::Model& model, int index, int components,
                                              const std::string& file, const std::string& field);
// Reads an index accessor (unsigned byte, short or int).
core::Expected<std::vector<std::uint32_t>> readIndices(const tinygltf::Model& model, int index, const std::string& file,
                                                       const std::string& field);

}  // namespace facet::content::gltf
