// measurePrefilterError (IblAnalysis.hpp): reference texels by quadrature over the source's 128^2 level, then
// every configuration's prefiltered cube read back and compared at the same texels.
#include <cmath>

#include <facet/render/IblAnalysis.hpp>
#include <facet/render/internal/ibl/EnvironmentLighting.hpp>

namespace facet::render {
core::Expected<std::vector<PrefilterErrorRow>> measurePrefilterError(const RenderEnvironment& environment,
                                                                     const content::AssetCache& assets,
                                                                     const std::vector<std::uint32_t>& sampleCounts,
                                                                     const IblSettings& settings, int directions) {
    ShaderLibrary shaders;
    auto baked = ibl::bakeEnvironment(environment, assets, shaders, settings);
    if (!baked) return std::unexpected(baked.error());
    const int referenceLevel = 1;
    const int referenceSize = std::max(1, settings.sourceSize >> referenceLevel);
    const std::vector<float> source = baked->source.readRgbaF(referenceLevel);

    struct Probe {
        int level, face, x, y;
        vec3 reference;
    };
    std::vector<Probe> probes;
    for (int level = 1; level < settings.specularLevels; ++level) {
        const int size = std::max(1, settings.specularSize >> level);
        const float roughness = float(level) / float(settings.specularLevels - 1);
        for (int i = 0; i < directions; ++i) {
            // Deterministic spread: faces round-robin, texels on a coprime stride.
            const int face = i % 6;
            const int texel = (i / 6 * 7919 + level * 104729) % (size * size);
            const int x = texel % size, y = texel / size;
            probes.push_back({level, face, x, y,
                              ibl::referencePrefiltered(source, referenceSize, ibl::cubeTexelDirection(face, x, y, size), roughness)});
        }
    }
    std::vector<PrefilterErrorRow> rows;
    for (std::uint32_t samples : sampleCounts)
        for (bool filtered : {false, true}) {
            IblSettings s = settings;
            s.specularSamples = samples;
            s.filteredImportanceSampling = filtered;
            PrefilterErrorRow row{samples, filtered, 0.0, {}};
            auto specular = ibl::prefilterSpecular(shaders, baked->source, s, &row.gpuMs);
            if (!specular) return std::unexpected(specular.error());
            for (int level = 1; level < settings.specularLevels; ++level) {
                const int size = std::max(1, settings.specularSize >> level);
                const std::vector<float> texels = specular->readRgbaF(level);
                double squared = 0.0, mean = 0.0;
                int n = 0;
                for (const Probe& p : probes) {
                    if (p.level != level) continue;
                    const float* t = &texels[((std::size_t(p.face) * size + std::size_t(p.y)) * size + std::size_t(p.x)) * 4];
                    const double diff = ibl::luminance(vec3(t[0], t[1], t[2])) - ibl::luminance(p.reference);
                    squared += diff * diff;
                    mean += ibl::luminance(p.reference);
                    ++n;
                }
                row.relativeRmse.push_back(n && mean > 0.0 ? std::sqrt(squared / n) / (mean / n) : 0.0);
            }
            rows.push_back(std::move(row));
        }
    return rows;
}

}  // namespace facet::render
