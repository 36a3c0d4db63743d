#include <cstdio>
#include <cstdlib>

#include <facet/bench/BenchScenes.hpp>
#include <facet/runtime/GlContext.hpp>
#include <facet/runtime/SceneRenderer.hpp>

#include "BenchShadows.hpp"
#include "Headless.hpp"
#include "OptionTable.hpp"

namespace facet::cli {
namespace {

constexpr const char* kUsage =
    "usage: facet bench shadows [--size WxH] [--lights N] [--grid N] [--segments N] [--frames N]\n"
    "Renders bench::buildShadowField (a grid x grid field of UV spheres with `segments` x segments/2 quads each,\n"
    "under N shadow-casting point and spot lights) and prints, as means of frames 2..N:\n"
    "  - CPU shadow volume extraction (culling, placement, silhouettes, caps) per frame, on one thread and on the\n"
    "    job system, and per million caster triangles per light;\n"
    "  - GPU ms of the shadow volume pass per shadowed light, and the whole frame against shadows off;\n"
    "  - stencil fragments the volumes rasterise per pixel per light, with and without the scissor rectangle and\n"
    "    with volumes truncated at the light's range or extruded to infinity.\n"
    "Defaults: --size 1280x720 --lights 8 --grid 16 --segments 64 (1,032,192 triangles) --frames 4.\n";

struct Run {
    double frameGpuMs = 0.0, shadowGpuMs = 0.0, extractionMs = 0.0;
    render::ShadowStats last;
    bool ok = false;
};

struct Mode {
    bool shadows = true, scissor = true, truncate = true, threaded = false, measureFill = false;
};

Run runOnce(int width, int height, int lights, int grid, int segments, int frames, const Mode& mode) {
    Run run;
    runtime::Engine engine;
    bench::buildShadowField(engine, lights, grid, segments);
    render::RendererSettings settings;
    settings.width = width;
    settings.height = height;
    settings.shadows = mode.shadows;
    settings.shadowScissor = mode.scissor;
    settings.truncateShadowVolumes = mode.truncate;
    settings.measureShadowFill = mode.measureFill;
    settings.jobs = mode.threaded ? &engine.jobs() : nullptr;
    const auto rendered = benchFrames(engine, settings, frames);
    if (!rendered) return run;
    const runtime::SceneRenderResult* result = &rendered->frames;
    int measured = 0;
    for (std::size_t f = 1; f < result->frames.size(); ++f) {
        const render::FrameStats& s = result->frames[f];
        double frame = 0.0;
        bool complete = true;
        for (const render::PassTiming& p : s.passes) {
            complete &= p.gpuMs >= 0.0;
            frame += p.gpuMs;
            if (p.name == "shadow volumes") run.shadowGpuMs += p.gpuMs;
        }
        run.extractionMs += s.shadows.extractionMs;
        if (complete) {
            run.frameGpuMs += frame;
            ++measured;
        }
    }
    const double n = double(std::max<std::size_t>(result->frames.size() - 1, 1));
    run.extractionMs /= n;
    run.shadowGpuMs /= std::max(measured, 1);
    run.frameGpuMs /= std::max(measured, 1);
    run.last = result->frames.back().shadows;
    run.ok = true;
    return run;
}

}  // namespace

int runBenchShadows(const std::vector<std::string>& args) {
    int width = 1280, height = 720, lights = 8, grid = 16, segments = 64, frames = 4;
    const OptionTable table = OptionTable("bench shadows", kUsage)
                                  .value({"--size"}, intoSize(width, height))
                                  .value({"--lights"}, intoInt(lights, 1, 4096))
                                  .value({"--grid"}, intoInt(grid, 1, 256))
                                  .value({"--segments"}, intoInt(segments, 4, 1024))
                                  .value({"--frames"}, intoInt(frames, 2, 1000));
    if (const auto exit = table.run(std::span(args).subspan(1))) return *exit;
    const auto context = headlessContextOrReport();
    if (!context) return 1;
    const auto info = render::gl::queryContextInfo();
    runtime::Engine probe;
    const std::size_t triangles = bench::buildShadowField(probe, lights, grid, segments);
    std::printf("facet bench shadows: %dx%d, %zu caster triangles (%d spheres), %d lights, %d frames, GL renderer %s\n", width,
                height, triangles, grid * grid, lights, frames, info.renderer.c_str());

    const Run off = runOnce(width, height, lights, grid, segments, frames, {.shadows = false});
    const Run single = runOnce(width, height, lights, grid, segments, frames, {});
    const Run threaded = runOnce(width, height, lights, grid, segments, frames, {.threaded = true});
    if (!off.ok || !single.ok || !threaded.ok) return 1;
    const double mtri = double(single.last.casterTriangles) / 1e6;  // over all (light, caster) pairs extracted
    std::printf("\nCPU extraction per frame (%u lights shadowed, %u volumes, %.2f M caster triangles through extraction, "
                "%zu volume triangles):\n", single.last.shadowedLights, single.last.volumes, mtri, single.last.volumeTriangles);
    std::printf("  %-24s %10.2f ms   %8.2f ms per M triangles\n", "1 thread", single.extractionMs, single.extractionMs / std::max(mtri, 1e-9));
    std::printf("  %-24s %10.2f ms   %8.2f ms per M triangles   (%.2fx)\n",
                ("job system, " + std::to_string(probe.jobs().threadCount()) + " threads").c_str(), threaded.extractionMs,
                threaded.extractionMs / std::max(mtri, 1e-9), single.extractionMs / std::max(threaded.extractionMs, 1e-9));

    std::printf("\nGPU (mean of frames 2..%d):\n", frames);
    std::printf("  %-9s %-10s %10s %16s %14s %22s\n", "scissor", "volumes", "frame ms", "shadow pass ms", "ms per light",
                "fragments/pixel/light");
    std::printf("  %-9s %-10s %10.2f %16s %14s %22s\n", "-", "no shadows", off.frameGpuMs, "-", "-", "-");
    for (bool truncate : {true, false})
        for (bool scissor : {true, false}) {
            const Mode mode{.scissor = scissor, .truncate = truncate};
            const Run timed = scissor && truncate ? single : runOnce(width, height, lights, grid, segments, frames, mode);
            Mode measure = mode;
            measure.measureFill = true;
            const Run fill = runOnce(width, height, lights, grid, segments, 2, measure);
            if (!timed.ok || !fill.ok) return 1;
            const double perLight = timed.shadowGpuMs / std::max<double>(timed.last.shadowedLights, 1.0);
            const double fragments = double(fill.last.volumeFragments) /
                                     (double(width) * double(height) * std::max<double>(fill.last.shadowedLights, 1.0));
            std::printf("  %-9s %-10s %10.2f %16.2f %14.2f %22.2f   (scissor: %.0f%% of the target per light)\n",
                        scissor ? "on" : "off", truncate ? "truncated" : "infinite", timed.frameGpuMs, timed.shadowGpuMs,
                        perLight, fragments, 100.0 * timed.last.scissorFraction);
        }
    std::printf("\nShadowed frames always lay depth down first (depth prepass); the frame's cost over 'no shadows' is\n"
                "that prepass plus the shadow pass.\n");
    return 0;
}

}  // namespace facet::cli
