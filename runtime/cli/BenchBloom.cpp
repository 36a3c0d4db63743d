#include <cmath>
#include <cstdio>

#include <facet/bench/BenchScenes.hpp>
#include <facet/ecs/Components.hpp>
#include <facet/render/GlareSpread.hpp>

#include "BenchBloom.hpp"
#include "Headless.hpp"
#include "OptionTable.hpp"

namespace facet::cli {
namespace {

constexpr const char* kUsage =
    "usage: facet bench bloom [--size WxH] [--frames N]\n"
    "Renders the white emissive half-plane of bench::buildDepthOfFieldEdge (its edge down the middle of the frame,\n"
    "black to its left, a pinhole camera) with bloom strength 0.5 on the forward path, for chains of 1 ... 8\n"
    "levels with the eye's spread (with and without the Karis average) and the flat one, and prints the GPU ms\n"
    "of the bloom passes (mean of frames 2..N, timer queries), the share of the frame's radiance kept (1:\n"
    "energy-conserving; less: spread off-screen or taken by the Karis average), how far left of the edge the\n"
    "glare reaches 1e-3 of the plane's radiance; and for bench::buildGlareSources (emitters over black, strength\n"
    "0.2) the glare's error against the bloom-less frame convolved with the eye's glare spread over the chain's\n"
    "reach (render/GlareSpread.hpp: the summed absolute difference over the reference's glare).\n"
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
    runtime::Engine glareEngine;
    bench::buildGlareSources(glareEngine, 0.0f);
    const auto glareWithout = benchFrames(glareEngine, settings, 1, true);
    if (!glareWithout) return 1;
    glareEngine.registry().each<ecs::Camera>([](ecs::Entity, ecs::Camera& c) { c.bloom = 0.2f; });
    std::vector<content::ImageRgbaF> references;
    for (int levels = 1; levels <= 8; ++levels)
        references.push_back(render::glareReference(glareWithout->frames.hdr, render::radiansPerPixel(bench::kGlareFov, height), 0.2f,
                                                    render::bloomLevelInnerRadius(levels)));
    std::printf("  %6s %6s %6s %9s %10s %9s %9s\n", "spread", "levels", "karis", "bloom ms", "radiance", "reach px", "error");
    struct Row {
        render::BloomSpread spread;
        bool karis;
    };
    for (const Row row : {Row{render::BloomSpread::Eye, false}, Row{render::BloomSpread::Eye, true}, Row{render::BloomSpread::Flat, false}})
        for (int levels = 1; levels <= 8; ++levels) {
            const bool karis = row.karis;
            settings.bloom = defaults;
            settings.bloom.levels = levels;
            settings.bloom.fireflyAverage = karis;
            settings.bloom.spread = row.spread;
            const auto run = benchFrames(engine, settings, frames, true);
            if (!run) return 1;
            const double ms = passGpuMs(run->frames, "bloom");
            const auto glare = benchFrames(glareEngine, settings, 1, true);
            if (!glare) return 1;
            const bool isDefault = levels == defaults.levels && karis == defaults.fireflyAverage && row.spread == defaults.spread;
            std::printf("  %6s %6d %6s %9.3f %10.4f %9d %9.4f %s\n", row.spread == render::BloomSpread::Eye ? "eye" : "flat", levels,
                        karis ? "on" : "off", ms, total(run->frames.hdr) / total(without->frames.hdr), reach(run->frames.hdr),
                        bench::glareError(glare->frames.hdr, references[std::size_t(levels - 1)], glareWithout->frames.hdr), isDefault ? "(default)" : "");
            std::fflush(stdout);
        }
    return 0;
}

}  // namespace facet::cli
