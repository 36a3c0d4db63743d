#pragma once
// Disk cache of IBL bakes (seed 000's "cache entire hemispheres of incoming light on startup": the second start
// loads instead of baking). A bake is keyed by a 64-bit FNV-1a hash of the environment's texels (or the sky's
// parameters) together with every bake setting, and stored as one file: a header, the nine SH coefficients, and
// both cube maps' mip chains (and the irradiance cube where the bake kept one) as half floats. Loading checks the magic, version, sizes and key; anything off is
// a miss (and is re-baked and rewritten), never an error. Writes are atomic.
#include <cstdint>
#include <filesystem>
#include <optional>

#include <facet/content/AssetCache.hpp>
#include <facet/render/internal/ibl/EnvironmentLighting.hpp>

namespace facet::render::ibl {

std::uint64_t bakeKey(const RenderEnvironment& environment, const content::AssetCache& assets, const IblSettings& settings);
std::filesystem::path bakeCachePath(const std::filesystem::path& directory, std::uint64_t key);

// The cached bake for `key`, or nothing (missing, truncated, other version or key).
std::optional<BakedEnvironment> loadBake(const std::filesystem::path& file, std::uint64_t key, const IblSettings& settings);
core::Expected<void> storeBake(const std::filesystem::path& file, std::uint64_t key, const BakedEnvironment& baked);

}  // namespace facet::render::ibl
