#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <facet/runtime/GlContext.hpp>
#include <facet/runtime/SceneRenderer.hpp>

#include "BenchSdf.hpp"
#include "Headless.hpp"
#include "OptionTable.hpp"

namespace facet::cli {
namespace {

constexpr const char* kUsage =
    "usage: facet bench sdf [--size WxH] [--frames N] [--scene NAME|FILE]\n"
    "Renders the cages scene (or SCENE) on the forward path for max step counts 16 ... 512, hit epsilons 0.25 ... 2\n"
    "pixel footprints and over-relaxation off (omega 1) and on (1.6), and prints the GPU ms (mean of frames 2..N, timer\n"
    "queries) of the SDF march and shading passes, of the shadow pass (stencil volumes and the SDF shadow rays) and of\n"
    "the frame, the mean relative hit-distance error and the mean image error (8-bit RGB) against a\n"
    "converged reference (2048 steps, 0.25 px, no relaxation), then the node interpreter against GLSL generated for\n"
    "the scene's tree at the defaults. Defaults: --size 640x360 --frames 3 --scene cages.\n";

struct Result {
    double sdfMs = 0.0, shadowMs = 0.0, frameMs = 0.0, firstFrameCpuMs = 0.0;
    std::vector<float> depth;
    content::ImageRgba8 color;
    bool ok = false;
};

Result renderWith(const std::string& scene, int width, int height, int frames, const render::SdfSettings& sdf) {
    Result out;
    runtime::Engine engine;
    if (auto loaded = engine.loadScene(scene); !loaded) {
        printError(loaded.error());
        return out;
    }
    render::RendererSettings settings;
    settings.width = width;
    settings.height = height;
    settings.sdf = sdf;
    const auto run = benchFrames(engine, settings, frames);
    if (!run) return out;
    const runtime::SceneRenderResult* result = &run->frames;
    out.firstFrameCpuMs = result->frames.front().cpuMs;  // shader compilation included
    int measured = 0;
    for (std::size_t f = 1; f < result->frames.size(); ++f) {
        double sdfMs = 0.0, shadowMs = 0.0, frame = 0.0;
        bool complete = true;
        for (const render::PassTiming& p : result->frames[f].passes) {
            complete &= p.gpuMs >= 0.0;
            frame += p.gpuMs;
            if (p.name.starts_with("sdf")) sdfMs += p.gpuMs;
            if (p.name == "shadow volumes") shadowMs += p.gpuMs;
        }
        if (!complete) continue;
        out.sdfMs += sdfMs;
        out.shadowMs += shadowMs;
        out.frameMs += frame;
        ++measured;
    }
    out.sdfMs /= std::max(measured, 1);
    out.shadowMs /= std::max(measured, 1);
    out.frameMs /= std::max(measured, 1);
    out.depth = run->renderer->readDepth();
    out.color = result->color;
    out.ok = true;
    return out;
}

// Mean relative depth (= hit distance along each pixel's ray) error over pixels covered in both, and the share of
// pixels covered in only one; mean absolute 8-bit RGB error.
void errors(const Result& a, const Result& reference, double& hit, double& coverage, double& image) {
    double sum = 0.0;
    std::size_t both = 0, one = 0;
    for (std::size_t i = 0; i < a.depth.size(); ++i) {
        const float d = a.depth[i], r = reference.depth[i];
        if (d > 0.0f && r > 0.0f) {
            sum += std::abs(double(r) / double(d) - 1.0);  // depth = near / distance
            ++both;
        } else if ((d > 0.0f) != (r > 0.0f)) {
            ++one;
        }
    }
    hit = both ? sum / double(both) : 0.0;
    coverage = double(one) / double(std::max<std::size_t>(a.depth.size(), 1));
    double pixelSum = 0.0;
    for (std::size_t i = 0; i < a.color.pixels.size(); ++i)
        if (i % 4 != 3) pixelSum += std::abs(double(a.color.pixels[i]) - double(reference.color.pixels[i]));
    image = pixelSum / double(std::max<std::size_t>(a.color.pixels.size() / 4 * 3, 1));
}

}  // namespace

int runBenchSdf(const std::vector<std::string>& args) {
    int width = 640, height = 360, frames = 3;
    std::string scene = "cages";
    const OptionTable table = OptionTable("bench sdf", kUsage)
                                  .value({"--size"}, intoSize(width, height))
                                  .value({"--frames"}, intoInt(frames, 2, 1000))
                                  .value({"--scene"}, intoString(scene));
    if (const auto exit = table.run(std::span(args).subspan(1))) return *exit;
    const auto context = headlessContextOrReport();
    if (!context) return 1;
    const auto info = render::gl::queryContextInfo();
    std::printf("facet bench sdf: %s at %dx%d, forward path, %d frames, GL renderer %s\n", scene.c_str(), width, height, frames,
                info.renderer.c_str());
    render::SdfSettings converged;
    converged.maxSteps = 2048;
    converged.pixelEpsilon = 0.25f;
    converged.relaxation = 1.0f;
    const Result reference = renderWith(scene, width, height, 2, converged);
    if (!reference.ok) return 1;
    std::printf("%6s %8s %10s %12s %12s %12s %12s %15s %12s\n", "steps", "epsilon", "relaxation", "march+shade", "shadows ms",
                "frame ms", "hit error", "coverage diff", "image error");
    auto row = [&](const render::SdfSettings& s, const char* note) {
        const Result r = renderWith(scene, width, height, frames, s);
        if (!r.ok) return false;
        double hit = 0.0, coverage = 0.0, image = 0.0;
        errors(r, reference, hit, coverage, image);
        std::printf("%6d %8.2f %10.1f %12.2f %12.2f %12.2f %12.2e %14.3f%% %12.3f %s\n", s.maxSteps, double(s.pixelEpsilon),
                    double(s.relaxation), r.sdfMs, r.shadowMs, r.frameMs, hit, 100.0 * coverage, image, note);
        std::fflush(stdout);
        return true;
    };
    const render::SdfSettings defaults;
    for (float relaxation : {1.0f, 1.6f})
        for (int steps : {16, 32, 64, 128, 256, 512}) {
            render::SdfSettings s = defaults;
            s.maxSteps = steps;
            s.relaxation = relaxation;
            if (!row(s, steps == defaults.maxSteps && relaxation == defaults.relaxation ? "(default)" : "")) return 1;
        }
    for (float epsilon : {0.25f, 1.0f, 2.0f}) {
        render::SdfSettings s = defaults;
        s.pixelEpsilon = epsilon;
        if (!row(s, "")) return 1;
    }
    std::printf("\ninterpreter against generated GLSL, at the defaults:\n");
    render::SdfSettings generated = defaults;
    generated.generatedShader = true;
    for (const render::SdfSettings& s : {defaults, generated}) {
        const Result r = renderWith(scene, width, height, frames, s);
        if (!r.ok) return 1;
        std::printf("  %-18s march+shade %8.2f ms | shadows %8.2f ms | frame %8.2f ms | first frame (compiles) %9.1f ms CPU\n",
                    s.generatedShader ? "generated GLSL" : "node interpreter", r.sdfMs, r.shadowMs, r.frameMs, r.firstFrameCpuMs);
    }
    return 0;
}

}  // namespace facet::cli
