// measureIrradianceError (IblAnalysis.hpp): the reference by quadrature over the source's 128^2 level on the CPU,
// each representation evaluated on the GPU by ibl::evaluateDiffuseIrradiance (environment.glsl's diffuseIrradiance,
// so cube filtering and seams are measured as shading sees them).
#include <algorithm>
#include <cmath>

#include <facet/render/IblAnalysis.hpp>
#include <facet/render/internal/ibl/EnvironmentLighting.hpp>

namespace facet::render {

core::Expected<std::vector<IrradianceErrorRow>> measureIrradianceError(const RenderEnvironment& environment,
                                                                       const content::AssetCache& assets,
                                                                       const std::vector<int>& cubeSizes,
                                                                       const std::vector<int>& sourceLevels,
                                                                       const IblSettings& settings, int directions) {
    ShaderLibrary shaders;
    IblSettings shOnly = settings;
    shOnly.diffuse = DiffuseIrradiance::SphericalHarmonics;
    auto baked = ibl::bakeEnvironment(environment, assets, shaders, shOnly);
    if (!baked) return std::unexpected(baked.error());
    const int referenceLevel = 1;
    const int referenceSize = std::max(1, settings.sourceSize >> referenceLevel);
    const std::vector<float> source = baked->source.readRgbaF(referenceLevel);
    const std::vector<vec3> dirs = ibl::fibonacciSphere(directions);
    std::vector<double> reference(dirs.size(), 0.0);
    for (int face = 0; face < 6; ++face)
        for (int y = 0; y < referenceSize; ++y)
            for (int x = 0; x < referenceSize; ++x) {
                const vec3 w = ibl::cubeTexelDirection(face, x, y, referenceSize);
                const double omega = ibl::cubeTexelSolidAngle(x, y, referenceSize);
                const float* px = &source[((std::size_t(face) * referenceSize + std::size_t(y)) * referenceSize + std::size_t(x)) * 4];
                const double radiance = ibl::luminance(vec3(px[0], px[1], px[2]));
                for (std::size_t i = 0; i < dirs.size(); ++i) reference[i] += radiance * std::max(0.0, double(glm::dot(dirs[i], w))) * omega;
            }
    auto score = [&](const std::vector<vec3>& got, IrradianceErrorRow& row) {
        double sum = 0.0;
        std::size_t n = 0;
        for (std::size_t i = 0; i < dirs.size(); ++i) {
            if (!(reference[i] > 0.0)) continue;
            const double rel = std::abs(ibl::luminance(got[i]) - reference[i]) / reference[i];
            sum += rel;
            row.worstRelative = std::max(row.worstRelative, rel);
            ++n;
        }
        row.meanRelative = n ? sum / double(n) : 0.0;
    };
    std::vector<IrradianceErrorRow> rows;
    IrradianceErrorRow shRow{0, std::max(1, settings.sourceSize >> settings.shSourceLevel), 0.0, 0.0, 0.0};
    auto fromSh = ibl::evaluateDiffuseIrradiance(shaders, baked->sh, nullptr, dirs);
    if (!fromSh) return std::unexpected(fromSh.error());
    score(*fromSh, shRow);
    rows.push_back(shRow);
    for (int level : sourceLevels)
        for (int size : cubeSizes) {
            IrradianceErrorRow row{size, std::max(1, settings.sourceSize >> level), 0.0, 0.0, 0.0};
            auto cube = ibl::bakeIrradianceCube(shaders, baked->source, level, size, &row.gpuMs);
            if (!cube) return std::unexpected(cube.error());
            auto got = ibl::evaluateDiffuseIrradiance(shaders, baked->sh, &*cube, dirs);
            if (!got) return std::unexpected(got.error());
            score(*got, row);
            rows.push_back(row);
        }
    return rows;
}

}  // namespace facet::render
