#pragma once
// Quality settings of the image-based lighting bake (render/src/ibl/EnvironmentLighting.hpp). The defaults sit
// where the measured error stops falling faster than the cost rises (facet bench ibl).
#include <cstdint>

namespace facet::render {

struct IblSettings {
    int sourceSize = 256;      // cube face size of the environment
    int specularSize = 128;    // cube face size of prefiltered level 0
    int specularLevels = 6;    // 128 .. 4; perceptual roughness = level / (levels - 1)
    std::uint32_t specularSamples = 128;  // facet bench ibl: RMSE 0.8-2.9% per level on potsdamer_platz (64: 1.5-6.3%)
    bool filteredImportanceSampling = true;
    int shSourceLevel = 3;     // source mip projected onto SH (256 >> 3 = 32 per face)
};

}  // namespace facet::render
