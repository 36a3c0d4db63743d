#pragma once
// Speed against error of the IBL bakes (facet bench ibl). The specular prefilter: for each sample count, with and without
// filtered importance sampling, the GPU time of the prefilter and, per roughness level, the error against a
// brute-force quadrature of the same GGX lobe over the environment's texels.
#include <cstdint>
#include <vector>

#include <facet/content/AssetCache.hpp>
#include <facet/core/Error.hpp>
#include <facet/render/IblSettings.hpp>
#include <facet/render/RenderWorld.hpp>

namespace facet::render {

struct PrefilterErrorRow {
    std::uint32_t samples = 0;
    bool filtered = false;
    double gpuMs = 0.0;
    std::vector<double> relativeRmse;  // per level 1 .. levels-1 (level 0 is a near-mirror): RMSE / mean, luminance
};

// Needs a current GL context. `directions` texels per level are compared (spread over all faces).
core::Expected<std::vector<PrefilterErrorRow>> measurePrefilterError(const RenderEnvironment& environment,
                                                                     const content::AssetCache& assets,
                                                                     const std::vector<std::uint32_t>& sampleCounts,
                                                                     const IblSettings& settings = {}, int directions = 96);

struct IrradianceErrorRow {
    int cubeSize = 0;     // 0: the 9 SH coefficients
    int sourceSize = 0;   // face size of the source mip integrated
    double gpuMs = 0.0;   // the cube's quadrature (0 for SH: its projection is part of every bake)
    double meanRelative = 0.0, worstRelative = 0.0;  // luminance, against the reference
};

// Speed against error of diffuse irradiance: the SH and irradiance cubes of each size in `cubeSizes` (multiples
// of 8) integrated from each source level in `sourceLevels`, evaluated by the shading's own function
// (diffuseIrradiance) at `directions` Fibonacci directions, against a quadrature over the source's 128^2 level.
core::Expected<std::vector<IrradianceErrorRow>> measureIrradianceError(const RenderEnvironment& environment,
                                                                       const content::AssetCache& assets,
                                                                       const std::vector<int>& cubeSizes,
                                                                       const std::vector<int>& sourceLevels,
                                                                       const IblSettings& settings = {}, int directions = 512);

}  // namespace facet::render
