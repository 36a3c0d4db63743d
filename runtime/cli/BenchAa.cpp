#include <algorithm>
#include <cstdio>
#include <functional>

#include <facet/bench/AntiAliasingMeasure.hpp>
#include <facet/bench/BenchScenes.hpp>

#include "BenchAa.hpp"
#include "Headless.hpp"
#include "OptionTable.hpp"

namespace facet::cli {
namespace {

constexpr const char* kUsage =
    "usage: facet bench aa [--size WxH] [--frames N]\n"
    "Renders bench::buildAntiAliasingScene (a bright square turned 0.3 rad before a wall of 1 cm emissive bars, on\n"
    "black) on the forward path with no anti-aliasing, FXAA, and TAA over jitter sequence lengths and clip floors,\n"
    "and prints the mean absolute display error against the same frame rendered at 4x the width and height and\n"
    "box-filtered 4x4 after tonemapping (16 samples a pixel): after 1, 4, 8 and 16 frames at rest (TAA without\n"
    "warm-up frames, so its history grows), then the mean and the worst over N frames with the square moving\n"
    "2 cm (about a pixel at 160x90) a frame, and the GPU ms of the anti-aliasing passes (mean of frames 2..16).\n"
    "Then none, FXAA and the default TAA again for the hard cases: the camera panning (0.01 rad a frame: the same\n"
    "pixels a frame, everything moving) and the wall of bars replaced by sub-pixel lights (2 cm, 2000 nits: half a\n"
    "pixel), with the square moving and with the camera panning; and the square made an SDF box, moving. Last,\n"
    "still frames (16 warm-up frames for TAA) against their own 16x supersampled frame: the cages scene (thin SDF\n"
    "bars and frames) and a polished floor with a high-frequency normal map (bench::buildNormalMappedFloor), each\n"
    "also with specular anti-aliasing.\n"
    "Defaults: --size 160x90 --frames 16.\n";

}  // namespace

int runBenchAa(const std::vector<std::string>& args) {
    int width = 160, height = 90, frames = 16;
    const OptionTable table = OptionTable("bench aa", kUsage).value({"--size"}, intoSize(width, height)).value({"--frames"}, intoInt(frames, 1, 1000));
    if (const auto exit = table.run(std::span(args).subspan(1))) return *exit;
    const auto context = headlessContextOrReport();
    if (!context) return 1;
    const auto info = render::gl::queryContextInfo();
    constexpr float kStep = 0.02f;
    std::printf("facet bench aa: %dx%d, forward path, GL renderer %s; error against 16x supersampling\n", width, height, info.renderer.c_str());
    std::printf("  %-26s %8s %8s %8s %8s %10s %10s %8s\n", "", "1 frame", "4", "8", "16", "motion", "worst", "aa ms");
    struct Row {
        const char* name;
        ecs::AntiAliasing aa;
        int sequence = 8;
        float clipFloor = 0.0f;
        float gamma = 1.0f;
    };
    const render::TaaSettings defaults;
    const Row none{"none", ecs::AntiAliasing::None}, fxaa{"fxaa", ecs::AntiAliasing::Fxaa};
    const Row taa{"taa 16, floor 0.1", ecs::AntiAliasing::Taa, 16, 0.1f};
    struct Case {
        const char* name;
        bench::AntiAliasingCase which;
        std::vector<Row> rows;
    };
    const std::vector<Case> cases{
        {"bars, square moving", {}, {none, fxaa, Row{"taa 8, floor 0", ecs::AntiAliasing::Taa, 8, 0.0f}, Row{"taa 8, floor 0.03", ecs::AntiAliasing::Taa, 8, 0.03f},
                                     Row{"taa 8, floor 0.1", ecs::AntiAliasing::Taa, 8, 0.1f}, taa, Row{"taa 8, floor 0.1, gamma 2", ecs::AntiAliasing::Taa, 8, 0.1f, 2.0f},
                                     Row{"taa 4, floor 0.1", ecs::AntiAliasing::Taa, 4, 0.1f}}},
        {"bars, camera panning", {false, true}, {none, fxaa, taa}},
        {"bars, SDF square moving", {false, false, true}, {none, fxaa, taa}},
        {"sub-pixel lights, square moving", {true, false}, {none, fxaa, taa}},
        {"sub-pixel lights, camera panning", {true, true}, {none, fxaa, taa}},
    };
    for (const Case& c : cases) {
        const bench::AntiAliasingReferences refs = bench::antiAliasingReferences(width, height, frames, kStep, c.which);
        if (refs.atRest.empty()) {
            std::fprintf(stderr, "facet bench aa: the supersampled reference could not be rendered\n");
            return 1;
        }
        std::printf("  %s:\n", c.name);
        for (const Row& row : c.rows) {
            render::RendererSettings settings;
            settings.width = width;
            settings.height = height;
            settings.taa.warmupFrames = 1;
            settings.taa.sequenceLength = row.sequence;
            settings.taa.clipFloor = row.clipFloor;
            settings.taa.varianceGamma = row.gamma;
            const bench::AntiAliasingRun run = bench::measureAntiAliasing(settings, row.aa, refs, 16, kStep, c.which);
            if (run.atRest.size() < 16 || run.inMotion.empty()) return 1;
            double motion = 0.0, worst = 0.0;
            for (double e : run.inMotion) motion += e / double(run.inMotion.size()), worst = std::max(worst, e);
            const bool isDefault = row.aa == ecs::AntiAliasing::Taa && row.sequence == defaults.sequenceLength && row.clipFloor == defaults.clipFloor &&
                                   row.gamma == defaults.varianceGamma;
            std::printf("  %-26s %8.5f %8.5f %8.5f %8.5f %10.5f %10.5f %8.3f %s\n", row.name, run.atRest[0], run.atRest[3], run.atRest[7], run.atRest[15],
                        motion, worst, run.gpuMs, isDefault ? "(default)" : "");
            std::fflush(stdout);
        }
    }
    // Still frames of harder content: one error per choice after the renderer's warm-up.
    struct Still {
        const char* name;
        std::function<bool(runtime::Engine&)> load;
    };
    const std::vector<Still> stills{{"cages", [](runtime::Engine& e) { return bool(e.loadScene("cages")); }},
                                    {"normal-mapped floor", [](runtime::Engine& e) {
                                         bench::buildNormalMappedFloor(e, ecs::AntiAliasing::None);
                                         return true;
                                     }}};
    using AA = render::RendererSettings::AntiAliasing;
    std::printf("  %-26s %8s %8s %8s %12s %12s\n", "still frame", "none", "fxaa", "taa", "none spec-aa", "taa spec-aa");
    for (const Still& still : stills) {
        render::RendererSettings settings;
        settings.width = width;
        settings.height = height;
        const std::vector<double> reference = bench::supersampledStill(still.load, settings);
        if (reference.empty()) {
            std::fprintf(stderr, "facet bench aa: the supersampled %s could not be rendered\n", still.name);
            return 1;
        }
        double errors[5];
        int i = 0;
        for (const auto& [aa, specular] : {std::pair{AA::None, false}, std::pair{AA::Fxaa, false}, std::pair{AA::Taa, false},
                                           std::pair{AA::None, true}, std::pair{AA::Taa, true}}) {
            render::RendererSettings s = settings;
            s.antiAliasing = aa;
            s.specularAntiAliasing = specular;
            errors[i++] = bench::stillFrameError(still.load, s, reference);
        }
        std::printf("  %-26s %8.5f %8.5f %8.5f %12.5f %12.5f\n", still.name, errors[0], errors[1], errors[2], errors[3], errors[4]);
        std::fflush(stdout);
    }
    return 0;
}

}  // namespace facet::cli
