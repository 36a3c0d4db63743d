#pragma once
// What the benches measured against the reference tracer share (facet bench dof, facet bench ssr): their options
// (--size, --frames, --spp), the headless context, and the engine's scene through the reference tracer.
#include <cstdio>
#include <optional>

#include <facet/reference/PathTracer.hpp>
#include <facet/render/extract/ExtractRenderWorld.hpp>

#include "Headless.hpp"

namespace facet::cli {

struct ReferenceBench {
    int width = 320, height = 180, frames = 3, spp = 64;
    std::unique_ptr<runtime::GlContext> context;
};

// Parses the options into `bench` (its values are the defaults) and opens the context; an exit code when the
// command is done (help, a usage error, no context).
inline std::optional<int> startReferenceBench(const char* name, const char* usage, const std::vector<std::string>& args, ReferenceBench& bench) {
    const OptionTable table = OptionTable(name, usage)
                                  .value({"--size"}, intoSize(bench.width, bench.height))
                                  .value({"--frames"}, intoInt(bench.frames, 2, 1000))
                                  .value({"--spp"}, intoInt(bench.spp, 1, 1 << 16));
    if (const auto exit = table.run(std::span(args).subspan(1))) return *exit;
    bench.context = headlessContextOrReport();
    if (!bench.context) return 1;
    return std::nullopt;
}

// The engine's scene after one frame's update through the reference tracer; prints the error on failure.
inline std::optional<reference::ReferenceImage> referenceOrReport(runtime::Engine& engine, const ReferenceBench& bench, int maxBounces = 1) {
    engine.update(1.0 / 60.0);
    render::ExtractSettings es;
    es.aspect = float(bench.width) / float(bench.height);
    const render::RenderWorld world = render::extractRenderWorld(engine.registry(), es);
    reference::ReferenceSettings rs;
    rs.width = bench.width;
    rs.height = bench.height;
    rs.samplesPerPixel = bench.spp;
    rs.maxBounces = maxBounces;
    auto image = reference::renderReference(world, engine.assets(), rs, &engine.jobs());
    if (!image) {
        printError(image.error());
        return std::nullopt;
    }
    return std::move(*image);
}

}  // namespace facet::cli
