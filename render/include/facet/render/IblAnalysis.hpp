#pragma once
// Speed against error of the specular IBL prefilter (facet bench ibl): for each sample count, with and without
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

}  // namespace facet::render
