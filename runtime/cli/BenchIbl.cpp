#include <cmath>
#include <cstdio>
#include <filesystem>

#include <facet/render/IblAnalysis.hpp>
#include <facet/render/gl/Gl.hpp>
#include <facet/runtime/GlContext.hpp>

#include "BenchIbl.hpp"
#include "Headless.hpp"
#include "OptionTable.hpp"

namespace facet::cli {
namespace {
constexpr const char* kUsage =
    "usage: facet bench ibl [--hdr FILE]\n"
    "Prefilters the environment (an equirectangular .hdr/.exr, default: the procedural sky with a sun) with 8 to\n"
    "1024 GGX samples, with and without filtered importance sampling, and prints the prefilter time (submit to finish) and, per roughness\n"
    "level, the RMSE (relative to the mean, luminance) against a brute-force quadrature of the lobe over the\n"
    "source's 128^2 texels (96 texels per level). Then diffuse irradiance: the 9 SH coefficients and irradiance\n"
    "cubes of 8 to 64 texels per face integrated from the 32^2 and 64^2 source mips, evaluated by the shading's\n"
    "own function at 512 directions: quadrature time and mean / worst relative error against a quadrature over\n"
    "the source's 128^2 texels.\n";
}  // namespace

int runBenchIbl(const std::vector<std::string>& args) {
    std::string hdr;
    if (const auto exit = OptionTable("bench ibl", kUsage).value({"--hdr"}, intoString(hdr)).run(std::span(args).subspan(1))) return *exit;
    const auto context = headlessContextOrReport();
    if (!context) return 1;
    content::AssetCache assets;
    render::RenderEnvironment env;
    if (!hdr.empty()) {
        const std::filesystem::path path = std::filesystem::absolute(hdr);
        std::error_code ec;
        if (!std::filesystem::is_regular_file(path, ec)) {  // loadTexture would substitute the placeholder
            std::fprintf(stderr, "facet: error: %s: --hdr: file not found\n", hdr.c_str());
            return 1;
        }
        auto map = assets.loadTexture(path.filename().string(), path.parent_path(), content::ColorSpace::Linear, "--hdr");
        if (!map) {
            printError(map.error());
            return 1;
        }
        env.map = *map;
    } else {
        env.zenith = vec3(0.25f, 0.45f, 0.9f);
        env.horizon = vec3(0.8f, 0.85f, 0.9f);
        env.ground = vec3(0.3f, 0.27f, 0.24f);
        env.sunDirection = glm::normalize(vec3(0.4f, 0.6f, -0.7f));
        env.sunCosRadius = std::cos(0.03f);
        env.sunRadiance = 2000.0f;
    }
    const std::vector<std::uint32_t> counts{8, 16, 32, 64, 128, 256, 512, 1024};
    auto rows = render::measurePrefilterError(env, assets, counts);
    if (!rows) {
        printError(rows.error());
        return 1;
    }
    std::printf("facet bench ibl: %s; GL renderer %s\n", hdr.empty() ? "procedural sky with sun" : hdr.c_str(),
                render::gl::queryContextInfo().renderer.c_str());
    std::printf("%8s %4s %10s   relative RMSE per level (roughness 0.2, 0.4, 0.6, 0.8, 1.0)\n", "samples", "FIS", "ms");
    for (const render::PrefilterErrorRow& r : *rows) {
        std::printf("%8u %4s %10.2f  ", r.samples, r.filtered ? "on" : "off", r.gpuMs);
        for (double e : r.relativeRmse) std::printf(" %8.4f", e);
        std::printf("\n");
    }
    auto irradiance = render::measureIrradianceError(env, assets, {8, 16, 32, 64}, {3, 2});
    if (!irradiance) {
        printError(irradiance.error());
        return 1;
    }
    std::printf("\ndiffuse irradiance\n%-16s %8s %10s %14s %14s\n", "representation", "source", "ms", "mean rel err", "worst rel err");
    for (const render::IrradianceErrorRow& r : *irradiance) {
        char name[32];
        if (r.cubeSize) std::snprintf(name, sizeof name, "cube %d^2", r.cubeSize);
        else std::snprintf(name, sizeof name, "SH (9)");
        std::printf("%-16s %6d^2 %10.2f %13.3f%% %13.3f%%\n", name, r.sourceSize, r.gpuMs, r.meanRelative * 100.0, r.worstRelative * 100.0);
    }
    return 0;
}

}  // namespace facet::cli
