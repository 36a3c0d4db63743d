#include <cmath>
#include <cstdio>

#include <facet/bench/BenchScenes.hpp>

#include "BenchSsr.hpp"
#include "ReferenceBench.hpp"

namespace facet::cli {
namespace {

constexpr const char* kUsage =
    "usage: facet bench ssr [--size WxH] [--frames N] [--spp N]\n"
    "Renders the reflection scene (bench::buildReflectionScene: three lit spheres on a metal floor under a sun and\n"
    "the sky) on the forward path with floors of roughness 0, 0.3 and 0.5. For max steps 8 ... 128, colour pyramid\n"
    "levels 1, 4 and 7, roughness cutoffs 0.3, 0.6 and 1, half resolution (16 and 32 steps), and this frame's lit\n"
    "colour as the source instead of the previous frame's (full and half resolution), and the resolve (full, half,\n"
    "half with jittered starts), it prints the GPU ms of the\n"
    "reflection passes and of the whole frame (mean of frames 2..N, timer queries; the this-frame source also\n"
    "costs shading two more targets) and the relative mean absolute error over the\n"
    "floor's pixels (linear radiance, RGB) against the reference tracer with two bounces (the floor's one-bounce\n"
    "specular) at N samples per pixel, with the error of the frame without reflections (the IBL alone) beside.\n"
    "Defaults: --size 320x180 --frames 3 --spp 64.\n";

}  // namespace

int runBenchSsr(const std::vector<std::string>& args) {
    ReferenceBench bench;
    if (const auto exit = startReferenceBench("bench ssr", kUsage, args, bench)) return *exit;
    const int width = bench.width, height = bench.height, frames = bench.frames;
    const auto info = render::gl::queryContextInfo();
    std::printf("facet bench ssr: %dx%d, forward path, %d frames, reference %d spp (2 bounces), GL renderer %s\n", width, height, frames,
                bench.spp, info.renderer.c_str());
    const render::ReflectionSettings defaults;
    for (const float roughness : {0.0f, 0.3f, 0.5f}) {
        const bench::ReflectionScene scene{roughness, true, false};
        runtime::Engine engine;
        bench::buildReflectionScene(engine, scene);
        const auto reference = referenceOrReport(engine, bench, 2);
        if (!reference) return 1;
        std::printf("\nfloor roughness %.1f: reference %.1f s\n", double(roughness), reference->seconds);
        render::RendererSettings settings;
        settings.width = width;
        settings.height = height;
        settings.reflections.enabled = false;
        const auto off = benchFrames(engine, settings, 2, true);
        if (!off) return 1;
        std::printf("  reflections off (the IBL alone)                      error %.4f\n", bench::reflectionSceneFloorError(scene, off->frames.hdr, reference->radiance));
        std::printf("  %6s %7s %7s %5s %9s %8s %9s %9s %8s\n", "steps", "levels", "cutoff", "res", "filter", "source", "ssr ms", "frame ms", "error");
        settings.reflections.enabled = true;
        using Source = render::ReflectionSettings::Source;
        auto row = [&](int steps, int levels, float cutoff, bool half = false, Source source = Source::PreviousFrame, bool jitter = false,
                       bool resolve = false) -> bool {
            settings.reflections = defaults;
            settings.reflections.maxSteps = steps;
            settings.reflections.pyramidLevels = levels;
            settings.reflections.roughnessCutoff = cutoff;
            settings.reflections.halfResolution = half;
            settings.reflections.source = source;
            settings.reflections.jitter = jitter;
            settings.reflections.resolve = resolve;
            const auto run = benchFrames(engine, settings, frames, true);
            if (!run) return false;
            const bool isDefault = steps == defaults.maxSteps && levels == defaults.pyramidLevels && cutoff == defaults.roughnessCutoff &&
                                   half == defaults.halfResolution && source == defaults.source && jitter == defaults.jitter &&
                                   resolve == defaults.resolve;
            std::printf("  %6d %7d %7.1f %5s %9s %8s %9.3f %9.3f %8.4f %s\n", steps, levels, double(cutoff), half ? "half" : "full",
                        jitter && resolve ? "both" : jitter ? "jitter" : resolve ? "resolve" : "-",
                        source == Source::ThisFrame ? "this" : "previous", passGpuMs(run->frames, "ssr"), passGpuMs(run->frames, ""), bench::reflectionSceneFloorError(scene, run->frames.hdr, reference->radiance), isDefault ? "(default)" : "");
            std::fflush(stdout);
            return true;
        };
        for (int steps : {8, 16, 32, 64, 128})
            if (!row(steps, defaults.pyramidLevels, defaults.roughnessCutoff)) return 1;
        for (int levels : {1, 4})
            if (!row(defaults.maxSteps, levels, defaults.roughnessCutoff)) return 1;
        for (float cutoff : {0.3f, 1.0f})
            if (!row(defaults.maxSteps, defaults.pyramidLevels, cutoff)) return 1;
        for (int steps : {16, 32})
            if (!row(steps, defaults.pyramidLevels, defaults.roughnessCutoff, true)) return 1;
        for (bool half : {false, true})
            if (!row(defaults.maxSteps, defaults.pyramidLevels, defaults.roughnessCutoff, half, Source::ThisFrame)) return 1;
        for (const auto& [half, jitter] : {std::pair{false, false}, std::pair{true, false}, std::pair{true, true}})
            if (!row(defaults.maxSteps, defaults.pyramidLevels, defaults.roughnessCutoff, half, Source::PreviousFrame, jitter, true)) return 1;
    }
    return 0;
}

}  // namespace facet::cli
