#include <cstdio>
#include <cstdlib>

#include <facet/bench/BenchScenes.hpp>
#include <facet/render/RendererDiagnostics.hpp>
#include <facet/render/extract/ExtractRenderWorld.hpp>
#include <facet/runtime/GlContext.hpp>
#include <facet/runtime/SceneRenderer.hpp>

#include "BenchLights.hpp"
#include "Headless.hpp"
#include "OptionTable.hpp"

namespace facet::cli {
namespace {

constexpr const char* kUsage =
    "usage: facet bench lights [--size WxH] [--lights N,N,...] [--frames N] [--paths P,P,...] [--tiles T,T,...]\n"
    "                          [--slices S,S,...] [--surface-tiles T,T,...]\n"
    "Renders bench::buildLightField (40 boxes on a 40 m ground, N point and spot lights whose range shrinks as\n"
    "sqrt(1024 / N)) on each path (forward, forward_plus, deferred) and prints the GPU time per frame (mean of\n"
    "frames 2..N, GL timer queries), the light-culling share, and light evaluations per covered pixel against the\n"
    "exact count (lights whose range and cone contain the pixel's surface point).\n"
    "--prepass adds the depth prepass on the forward paths.\n"
    "--tiles and --slices sweep the cluster grid (tile size in pixels, depth slices) for the clustered paths,\n"
    "--surface-tiles the surface light lists' tile size (8, 16; 0: off, opaque shading reads the froxel lists).\n"
    "Defaults: --size 1280x720 --lights 1024,16384 --frames 3 --paths forward,forward_plus,deferred, and the\n"
    "renderer's default grid.\n";

}  // namespace

int runBenchLights(const std::vector<std::string>& args) {
    int width = 1280, height = 720, frames = 3;
    std::vector<int> counts{1024, 16384};
    const render::ClusterSettings defaults;
    bool prepass = false;
    std::vector<int> tiles{defaults.tileSize}, slices{defaults.slices}, surfaceTiles{defaults.surfaceTileSize};
    std::vector<render::RenderPath> paths{render::RenderPath::Forward, render::RenderPath::ForwardPlus, render::RenderPath::Deferred};
    const OptionTable table = OptionTable("bench lights", kUsage)
                                  .value({"--size"}, intoSize(width, height))
                                  .value({"--lights"}, into(counts, [](const std::string& v) { return integerList(v, 1, 1 << 20); }))
                                  .value({"--frames"}, intoInt(frames, 2, 1000))
                                  .value({"--tiles"}, into(tiles, [](const std::string& v) { return integerList(v, 1, 512); }))
                                  .value({"--slices"}, into(slices, [](const std::string& v) { return integerList(v, 1, 512); }))
                                  .value({"--surface-tiles"}, into(surfaceTiles, [](const std::string& v) { return integerList(v, 0, 512); }))
                                  .flag({"--prepass"}, [&] { prepass = true; })
                                  .value({"--paths"}, into(paths, renderPaths));
    if (const auto exit = table.run(std::span(args).subspan(1))) return *exit;
    const auto context = headlessContextOrReport();
    if (!context) return 1;
    const auto info = render::gl::queryContextInfo();
    std::printf("facet bench lights: %dx%d, %d frames, depth prepass %s, GL renderer %s\n", width, height, frames,
                prepass ? "on" : "off", info.renderer.c_str());
    std::printf("%8s  %-13s %5s %6s %7s %12s %12s %12s %14s %14s %10s\n", "lights", "path", "tile", "slices", "surface",
                "gpu ms/frame", "culling ms", "surface ms", "evals/pixel", "exact/pixel", "evals/exact");
    struct Config {
        render::RenderPath path;
        int tile, slices, surfaceTile;
    };
    std::vector<Config> configs;
    for (render::RenderPath path : paths) {
        if (path == render::RenderPath::Forward) {
            configs.push_back({path, 0, 0, 0});
            continue;
        }
        for (int t : tiles)
            for (int s : slices)
                for (int st : surfaceTiles) configs.push_back({path, t, s, st});
    }
    for (int count : counts) {
        double forwardMs = 0.0;
        for (const Config& config : configs) {
            const render::RenderPath path = config.path;
            runtime::Engine engine;
            bench::buildLightField(engine, count, 1);
            render::RendererSettings settings;
            settings.width = width;
            settings.height = height;
            settings.path = path;
            settings.depthPrepass = prepass;
            if (config.tile) {
                settings.clusters.tileSize = config.tile;
                settings.clusters.slices = config.slices;
                settings.clusters.surfaceTileSize = config.surfaceTile;
            }
            const auto run = benchFrames(engine, settings, frames);
            if (!run) return 1;
            const runtime::SceneRenderResult* result = &run->frames;
            double gpu = 0.0, culling = 0.0, surface = 0.0;
            int measured = 0;
            for (std::size_t f = 1; f < result->frames.size(); ++f) {
                double frame = 0.0;
                bool complete = true;
                for (const render::PassTiming& p : result->frames[f].passes) {
                    if (p.gpuMs < 0.0) complete = false;
                    frame += p.gpuMs;
                    if (p.name == "light culling") culling += p.gpuMs;
                    if (p.name == "surface light culling") surface += p.gpuMs;
                }
                if (!complete) continue;
                gpu += frame;
                ++measured;
            }
            gpu /= std::max(measured, 1);
            culling /= std::max(measured, 1);
            surface /= std::max(measured, 1);
            render::ExtractSettings es;
            es.aspect = float(width) / float(height);
            es.warnings = &engine.frameWarnings();
            const render::LightEvaluationStats ev = render::diagnostics::measureLightEvaluations(*run->renderer, render::extractRenderWorld(engine.registry(), es));
            const char* name = path == render::RenderPath::Forward ? "forward" : path == render::RenderPath::ForwardPlus ? "forward_plus" : "deferred";
            if (path == render::RenderPath::Forward) forwardMs = gpu;
            std::printf("%8d  %-13s %5d %6d %7d %12.2f %12.2f %12.2f %14.1f %14.2f %10.2f", count, name, config.tile, config.slices,
                        config.surfaceTile, gpu, culling, surface, ev.evaluatedPerPixel, ev.exactPerPixel, ev.evaluatedPerPixel / std::max(ev.exactPerPixel, 1e-9));
            if (path != render::RenderPath::Forward && forwardMs > 0.0) std::printf("   %.1fx faster than forward", forwardMs / gpu);
            const render::FrameStats& last = result->frames.back();
            if (last.clusterDroppedEntries) std::printf("   (%u cluster entries over capacity)", last.clusterDroppedEntries);
            std::printf("\n");
            std::fflush(stdout);
        }
    }
    return 0;
}

}  // namespace facet::cli
