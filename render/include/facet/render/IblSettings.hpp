#pragma once
// Quality settings of the image-based lighting bake (render/src/ibl/EnvironmentLighting.hpp). The defaults sit
// where the measured error stops falling faster than the cost rises (facet bench ibl).
#include <cstdint>
#include <filesystem>

namespace facet::render {

struct IblSettings {
    int sourceSize = 256;      // cube face size of the environment
    int specularSize = 128;    // cube face size of prefiltered level 0
    int specularLevels = 6;    // 128 .. 4; perceptual roughness = level / (levels - 1)
    std::uint32_t specularSamples = 128;  // facet bench ibl: RMSE 0.8-2.9% per level on potsdamer_platz (64: 1.5-6.3%)
    bool filteredImportanceSampling = true;
    int shSourceLevel = 3;     // source mip projected onto SH (256 >> 3 = 32 per face)
    // Directory of the bake cache (render/src/ibl/BakeCache.hpp); empty: no cache. `facet` uses
    // $XDG_CACHE_HOME/facet/ibl (or ~/.cache/facet/ibl) unless --no-cache.
    std::filesystem::path cacheDirectory;
};

}  // namespace facet::render
