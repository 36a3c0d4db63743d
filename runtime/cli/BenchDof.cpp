#include <cmath>
#include <cstdio>

#include <facet/bench/BenchScenes.hpp>
#include <facet/reference/PathTracer.hpp>
#include <facet/render/extract/ExtractRenderWorld.hpp>

#include "BenchDof.hpp"
#include "ReferenceBench.hpp"

namespace facet::cli {
namespace {

constexpr const char* kUsage =
    "usage: facet bench dof [--size WxH] [--frames N] [--spp N]\n"
    "Renders two depth-of-field edge scenes on the forward path: a white edge at 1 m focused at 2 m (a far-blurred\n"
    "background of black), and a red edge at 2 m over a green wall at 6 m focused on the wall (the near field over a\n"
    "sharp background). For gather sample counts 8 ... 256 and largest blur radii of 3%, 6% and 12% of the image\n"
    "height it prints the GPU ms of the depth-of-field passes (mean of frames 2..N, timer queries) and the mean\n"
    "absolute error (linear radiance, RGB, every pixel) against the reference tracer's thin lens at N samples per\n"
    "pixel, with the pinhole frame's error beside, the fast mode's (a blur pyramid) at each radius, and the gather's\n"
    "at half resolution (rows N/2) at the default radius.\n"
    "Defaults: --size 320x180 --frames 3 --spp 256.\n";

struct Scene {
    const char* name;
    float depth, focus, background;
};

// Mean absolute RGB difference per pixel channel.
double meanAbsolute(const content::ImageRgbaF& a, const content::ImageRgbaF& b) {
    if (a.pixels.size() != b.pixels.size() || a.pixels.empty()) return -1.0;
    double sum = 0.0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i)
        if (i % 4 != 3) sum += std::abs(double(a.pixels[i]) - double(b.pixels[i]));
    return sum / double(a.pixels.size() / 4 * 3);
}

}  // namespace

int runBenchDof(const std::vector<std::string>& args) {
    ReferenceBench bench;
    bench.spp = 256;
    if (const auto exit = startReferenceBench("bench dof", kUsage, args, bench)) return *exit;
    const int width = bench.width, height = bench.height, frames = bench.frames;
    const auto info = render::gl::queryContextInfo();
    std::printf("facet bench dof: %dx%d, forward path, %d frames, reference %d spp, GL renderer %s\n", width, height, frames, bench.spp,
                info.renderer.c_str());
    const render::RendererSettings defaults;
    for (const Scene& scene : {Scene{"edge at 1 m, focus 2 m", 1.0f, 2.0f, 0.0f}, Scene{"red at 2 m over a wall at 6 m, focus 6 m", 2.0f, 6.0f, 6.0f}}) {
        runtime::Engine engine;
        bench::buildDepthOfFieldEdge(engine, scene.depth, true, scene.focus, scene.background);
        const auto reference = referenceOrReport(engine, bench);
        if (!reference) return 1;
        render::ExtractSettings es;
        es.aspect = float(width) / float(height);
        const double radius = std::abs(render::CircleOfConfusion::of(render::extractRenderWorld(engine.registry(), es).camera, height).radius(scene.depth));
        std::printf("\n%s: the edge's circle of confusion %.1f px; reference %.1f s\n", scene.name, radius, reference->seconds);
        render::RendererSettings settings;
        settings.width = width;
        settings.height = height;
        settings.depthOfField = false;
        const auto pinhole = benchFrames(engine, settings, 2, true);
        if (!pinhole) return 1;
        std::printf("  pinhole (no pass)                              error %.5f\n", meanAbsolute(pinhole->frames.hdr, reference->radiance));
        std::printf("  %8s %12s %10s %10s\n", "samples", "max radius", "dof ms", "error");
        settings.depthOfField = true;
        settings.dofMode = render::RendererSettings::DepthOfFieldMode::Pyramid;
        for (float maxRadius : {0.03f, 0.06f, 0.12f}) {
            settings.dofMaxRadius = maxRadius;
            const auto run = benchFrames(engine, settings, frames, true);
            if (!run) return 1;
            std::printf("  %8s %11.0f%% %10.3f %10.5f %s\n", "fast", 100.0 * double(maxRadius), passGpuMs(run->frames, "dof"),
                        meanAbsolute(run->frames.hdr, reference->radiance), maxRadius == defaults.dofMaxRadius ? "(fast mode)" : "");
        }
        settings.dofMode = render::RendererSettings::DepthOfFieldMode::Gather;
        for (float maxRadius : {0.03f, 0.06f, 0.12f})
            for (int samples : {8, 16, 32, 64, 128, 256}) {
                settings.dofSamples = samples;
                settings.dofMaxRadius = maxRadius;
                const auto run = benchFrames(engine, settings, frames, true);
                if (!run) return 1;
                const bool isDefault = samples == defaults.dofSamples && maxRadius == defaults.dofMaxRadius;
                std::printf("  %8d %11.0f%% %10.3f %10.5f %s\n", samples, 100.0 * double(maxRadius), passGpuMs(run->frames, "dof"),
                            meanAbsolute(run->frames.hdr, reference->radiance), isDefault ? "(default)" : "");
                std::fflush(stdout);
            }
        settings.dofHalfResolution = true;
        settings.dofMaxRadius = defaults.dofMaxRadius;
        for (int samples : {16, 32, 64, 128}) {
            settings.dofSamples = samples;
            const auto run = benchFrames(engine, settings, frames, true);
            if (!run) return 1;
            std::printf("  %6d/2 %11.0f%% %10.3f %10.5f %s\n", samples, 100.0 * double(settings.dofMaxRadius), passGpuMs(run->frames, "dof"),
                        meanAbsolute(run->frames.hdr, reference->radiance), "(half resolution)");
            std::fflush(stdout);
        }
        settings.dofHalfResolution = false;
    }
    return 0;
}

}  // namespace facet::cli
