// measureIrradianceError (IblAnalysis.hpp): the reference by quadrature over the source's 128^2 level on the CPU,
// each representation evaluated on the GPU by debug/irradiance_probe.comp (environment.glsl's diffuseIrradiance,
// so cube filtering and seams are measured as shading sees them).
#include <algorithm>
#include <cmath>

#include <facet/render/IblAnalysis.hpp>

#include "../FrameUniforms.hpp"
#include "EnvironmentLighting.hpp"

namespace facet::render {
namespace {

double luminance(const vec3& c) { return 0.2126 * double(c.r) + 0.7152 * double(c.g) + 0.0722 * double(c.b); }

core::Expected<std::vector<vec3>> evaluate(ShaderLibrary& shaders, const std::array<vec4, 9>& sh, const gl::TextureCube* cube,
                                           const std::vector<vec3>& directions) {
    static constexpr std::string_view kFiles[] = {"debug/irradiance_probe.comp"};
    std::vector<std::string> defines;
    if (cube) defines.emplace_back("HAS_IRRADIANCE_CUBE");
    auto program = shaders.program(kFiles, defines);
    if (!program) return std::unexpected(program.error());
    EnvironmentUniforms uniforms{};
    std::copy(sh.begin(), sh.end(), uniforms.sh);
    gl::Buffer block = gl::Buffer::create(sizeof uniforms, &uniforms, false);
    std::vector<vec4> in;
    for (const vec3& d : directions) in.emplace_back(d, 0.0f);
    gl::Buffer input = gl::Buffer::create(in.size() * sizeof(vec4), in.data(), false);
    gl::Buffer output = gl::Buffer::create(in.size() * sizeof(vec4), nullptr, false);
    gl::bindUniformBuffer(kEnvironmentUniformBinding, block);
    if (cube) gl::bindTexture(kIrradianceEnvironmentUnit, *cube);
    gl::bindStorageBuffer(0, input);
    gl::bindStorageBuffer(1, output);
    (*program)->use();
    (*program)->set(0, std::uint32_t(in.size()));
    gl::dispatchCompute(std::uint32_t((in.size() + 63) / 64), 1, 1);
    gl::storageBarrier();
    std::vector<vec4> results(in.size());
    output.read(0, results.size() * sizeof(vec4), results.data());
    std::vector<vec3> out;
    for (const vec4& r : results) out.emplace_back(r);
    return out;
}

}  // namespace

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
                const double radiance = luminance(vec3(px[0], px[1], px[2]));
                for (std::size_t i = 0; i < dirs.size(); ++i) reference[i] += radiance * std::max(0.0, double(glm::dot(dirs[i], w))) * omega;
            }
    auto score = [&](const std::vector<vec3>& got, IrradianceErrorRow& row) {
        double sum = 0.0;
        std::size_t n = 0;
        for (std::size_t i = 0; i < dirs.size(); ++i) {
            if (!(reference[i] > 0.0)) continue;
            const double rel = std::abs(luminance(got[i]) - reference[i]) / reference[i];
            sum += rel;
            row.worstRelative = std::max(row.worstRelative, rel);
            ++n;
        }
        row.meanRelative = n ? sum / double(n) : 0.0;
    };
    std::vector<IrradianceErrorRow> rows;
    IrradianceErrorRow shRow{0, std::max(1, settings.sourceSize >> settings.shSourceLevel), 0.0, 0.0, 0.0};
    auto fromSh = evaluate(shaders, baked->sh, nullptr, dirs);
    if (!fromSh) return std::unexpected(fromSh.error());
    score(*fromSh, shRow);
    rows.push_back(shRow);
    for (int level : sourceLevels)
        for (int size : cubeSizes) {
            IrradianceErrorRow row{size, std::max(1, settings.sourceSize >> level), 0.0, 0.0, 0.0};
            auto cube = ibl::bakeIrradianceCube(shaders, baked->source, level, size, &row.gpuMs);
            if (!cube) return std::unexpected(cube.error());
            auto got = evaluate(shaders, baked->sh, &*cube, dirs);
            if (!got) return std::unexpected(got.error());
            score(*got, row);
            rows.push_back(row);
        }
    return rows;
}

}  // namespace facet::render
