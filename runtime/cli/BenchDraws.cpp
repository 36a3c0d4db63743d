#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include <facet/bench/BenchScenes.hpp>
#include <facet/runtime/SceneRenderer.hpp>

#include "BenchDraws.hpp"
#include "Headless.hpp"
#include "OptionTable.hpp"

namespace facet::cli {
namespace {

constexpr const char* kUsage =
    "usage: facet bench draws [--size WxH] [--counts N,N,...] [--frames N] [--paths P,P,...] [--prepass]\n"
    "                         [--mesh cube|tile] [--no-gpu-timers]\n"
    "Renders bench::buildDrawField (N cubes, one mesh, a material each, one directional light) on each path\n"
    "(forward, forward_plus, deferred) and prints, as the mean of frames 2..N (the first compiles and uploads):\n"
    "the renderer's CPU ms per frame; the CPU ms of the passes that draw meshes (depth prepass, opaque, G-buffer),\n"
    "split into Facet's submission work (sorting, batching, per-draw records and uploads, state: 'submit') and\n"
    "the time inside the mesh draw calls ('draw calls': a GPU driver's per-call cost; llvmpipe also shades\n"
    "vertices there); extraction ms; GPU ms; the draw calls submitted; submit microseconds per entity.\n"
    "--mesh tile draws a 2-triangle quad per entity instead of a 12-triangle cube: on a software rasteriser\n"
    "(llvmpipe runs vertex shaders on the CPU inside the draw call) that leaves the submission cost to measure.\n"
    "--no-gpu-timers turns GPU timer queries off (CPU times without their cost).\n"
    "Defaults: --size 320x180 --counts 1000,10000,50000,200000 --frames 4 --paths forward,deferred --mesh cube.\n";

const char* pathName(render::RenderPath path) {
    return path == render::RenderPath::Forward ? "forward" : path == render::RenderPath::ForwardPlus ? "forward_plus" : "deferred";
}

}  // namespace

int runBenchDraws(const std::vector<std::string>& args) {
    int width = 320, height = 180, frames = 4;
    bool prepass = false, tiles = false, timers = true;
    std::vector<int> counts{1000, 10000, 50000, 200000};
    std::vector<render::RenderPath> paths{render::RenderPath::Forward, render::RenderPath::Deferred};
    const OptionTable table =
        OptionTable("bench draws", kUsage)
            .value({"--size"}, intoSize(width, height))
            .value({"--frames"}, intoInt(frames, 2, 1000))
            .value({"--counts"}, into(counts, [](const std::string& v) { return integerList(v, 1, 1 << 22); }))
            .value({"--paths"}, into(paths, renderPaths))
            .value({"--mesh"}, into(tiles, [](const std::string& v) { return oneOf<bool>(v, {{"cube", false}, {"tile", true}}); }))
            .flag({"--prepass"}, [&] { prepass = true; })
            .flag({"--no-gpu-timers"}, [&] { timers = false; });
    if (const auto exit = table.run(std::span(args).subspan(1))) return *exit;
    const auto context = headlessContextOrReport();
    if (!context) return 1;
    const auto info = render::gl::queryContextInfo();
    std::printf("facet bench draws: %dx%d, %d frames, %s per entity, depth prepass %s, GL renderer %s\n", width, height, frames,
                tiles ? "a 2-triangle tile" : "a 12-triangle cube", prepass ? "on" : "off", info.renderer.c_str());
    std::printf("%8s  %-13s %13s %10s %11s %10s %10s %8s %14s\n", "entities", "path", "render cpu ms", "submit ms",
                "draw calls", "extract ms", "gpu ms", "batches", "submit us/ent");
    for (int count : counts) {
        for (render::RenderPath path : paths) {
            runtime::Engine engine;
            bench::buildDrawField(engine, count, 1, tiles);
            render::RendererSettings settings;
            settings.width = width;
            settings.height = height;
            settings.path = path;
            settings.depthPrepass = prepass;
            if (!timers) settings.gpuTimings = render::RendererSettings::GpuTimings::Off;
            const auto run = benchFrames(engine, settings, frames);
            if (!run) return 1;
            const runtime::SceneRenderResult* result = &run->frames;
            double cpu = 0.0, submit = 0.0, drawCalls = 0.0, extract = 0.0, gpu = 0.0;
            int gpuFrames = 0;
            const std::size_t measured = result->frames.size() - 1;
            for (std::size_t f = 1; f < result->frames.size(); ++f) {
                const render::FrameStats& s = result->frames[f];
                cpu += s.cpuMs;
                submit += s.meshSubmitMs;
                drawCalls += s.meshDrawCallMs;
                extract += f < result->extractMs.size() ? result->extractMs[f] : 0.0;
                double frameGpu = 0.0;
                bool complete = true;
                for (const render::PassTiming& p : s.passes) {
                    if (p.gpuMs < 0.0) complete = false;
                    frameGpu += p.gpuMs;
                }
                if (complete) {
                    gpu += frameGpu;
                    ++gpuFrames;
                }
            }
            const double n = double(std::max<std::size_t>(measured, 1));
            std::printf("%8d  %-13s %13.2f %10.2f %11.2f %10.2f %10.2f %8zu %14.3f\n", count, pathName(path), cpu / n, submit / n,
                        drawCalls / n, extract / n, gpuFrames ? gpu / gpuFrames : -1.0, result->frames.back().drawBatches,
                        1000.0 * submit / n / double(count));
            std::fflush(stdout);
        }
    }
    return 0;
}

}  // namespace facet::cli
