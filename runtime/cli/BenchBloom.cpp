#include <cmath>
#include <cstdio>

#include <facet/bench/BenchScenes.hpp>
#include <facet/ecs/Components.hpp>

#include "BenchBloom.hpp"
#include "Headless.hpp"
#include "OptionTable.hpp"

namespace facet::cli {
namespace {

constexpr const char* kUsage =
    "usage: facet bench bloom [--size WxH] [--frames N]\n"
    "Renders the white emissive half-plane of bench::buildDepthOfFieldEdge (its edge down the middle of the frame,\n"
    "black to its left, a pinhole camera) with bloom strength 0.5 on the forward path, for chains of 1 ... 8\n"
    "levels with and without the Karis average, and prints the GPU ms of the bloom passes (mean of frames 2..N,\n"
    "timer queries), the share of the frame's radiance kept (1: energy-conserving; less: spread off-screen or\n"
    "taken by the Karis average) and how far left of the edge the glare reaches 1e-3 of the plane's radiance.\n"
    "Defaults: --size 320x180 --frames 3.\n";

double total(const content::ImageRgbaF& im) {
    double sum = 0.0;
    for (std::size_t i = 0; i < im.pixels.size(); ++i)
        if (i % 4 != 3) sum += double(im.pixels[i]);
    return sum;
}

// Columns left of the middle whose red, on the middle row, is above 1e-3 of the plane's (the column right of it).
int reach(const content::ImageRgbaF& im) {
    const std::size_t row = std::size_t(im.height / 2) * std::size_t(im.width);
    const int edge = im.width / 2;
    const float plane = im.pixels[4 * (row + std::size_t(edge + 2))];
    int columns = 0;
    for (int x = edge - 1; x >= 0 && im.pixels[4 * (row + std::size_t(x))] > 1e-3f * plane; --x) ++columns;
    return columns;
}

}  // namespace

int runBenchBloom(const std::vector<std::string>& args) {
    int width = 320, height = 180, frames = 3;
    const OptionTable table = OptionTable("bench bloom", kUsage).value({"--size"}, intoSize(width, height)).value({"--frames"}, intoInt(frames, 2, 1000));
    if (const auto exit = table.run(std::span(args).subspan(1))) return *exit;
    const auto context = headlessContextOrReport();
    if (!context) return 1;
    const auto info = render::gl::queryContextInfo();
    std::printf("facet bench bloom: %dx%d, forward path, strength 0.5, %d frames, GL renderer %s\n", width, height, frames, info.renderer.c_str());
    runtime::Engine engine;
    bench::buildDepthOfFieldEdge(engine, 2.0f, false);
    render::RendererSettings settings;
    settings.width = width;
    settings.height = height;
    const auto without = benchFrames(engine, settings, 2, true);
    if (!without) return 1;
    engine.registry().each<ecs::Camera>([](ecs::Entity, ecs::Camera& c) { c.bloom = 0.5f; });
    const render::BloomSettings defaults;
    std::printf("  %6s %6s %9s %10s %9s\n", "levels", "karis", "bloom ms", "radiance", "reach px");
    for (const bool karis : {false, true})
        for (int levels = 1; levels <= 8; ++levels) {
            settings.bloom = defaults;
            settings.bloom.levels = levels;
            settings.bloom.fireflyAverage = karis;
            const auto run = benchFrames(engine, settings, frames, true);
            if (!run) return 1;
            const double ms = passGpuMs(run->frames, "bloom");
            const bool isDefault = levels == defaults.levels && karis == defaults.fireflyAverage;
            std::printf("  %6d %6s %9.3f %10.4f %9d %s\n", levels, karis ? "on" : "off", ms, total(run->frames.hdr) / total(without->frames.hdr),
                        reach(run->frames.hdr), isDefault ? "(default)" : "");
            std::fflush(stdout);
        }
    return 0;
}

}  // namespace facet::cli
