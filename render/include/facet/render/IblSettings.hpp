#pragma once
// Quality settings of the image-based lighting bake (render/src/ibl/EnvironmentLighting.hpp). The defaults sit
// where the measured error stops falling faster than the cost rises (facet bench ibl).
#include <cstdint>
#include <filesystem>

namespace facet::render {

// How diffuse image-based light is represented. 9 SH coefficients cannot represent every environment: small
// bright sources (a studio's softboxes) leave a band-limit error no bake can remove (studio_small_03: 28% mean
// relative error for the exact projection). Automatic measures the SH against a quadrature irradiance cube at
// bake time and keeps the cube only where the SH is off by more than `shMaxError`.
enum class DiffuseIrradiance : std::uint8_t { Automatic, SphericalHarmonics, Cube };

struct IblSettings {
    int sourceSize = 256;      // cube face size of the environment
    int specularSize = 128;    // cube face size of prefiltered level 0
    int specularLevels = 6;    // 128 .. 4; perceptual roughness = level / (levels - 1)
    std::uint32_t specularSamples = 128;  // facet bench ibl: RMSE 0.8-2.9% per level on potsdamer_platz (64: 1.5-6.3%)
    bool filteredImportanceSampling = true;
    int shSourceLevel = 3;     // source mip projected onto SH and integrated into the irradiance cube (32 per face)
    DiffuseIrradiance diffuse = DiffuseIrradiance::Automatic;
    float shMaxError = 0.015f;  // Automatic: largest mean relative SH irradiance error kept (the bound is 2%)
    int irradianceSize = 32;    // face size of the irradiance cube (a multiple of 8); facet bench ibl measures it
    // Directory of the bake cache (render/src/ibl/BakeCache.hpp); empty: no cache. `facet` uses
    // $XDG_CACHE_HOME/facet/ibl (or ~/.cache/facet/ibl) unless --no-cache.
    std::filesystem::path cacheDirectory;
};

}  // namespace facet::render
