// `facet`: the command-line front end of the runtime. Subcommands: render, info, scenes, convert.
// Exit status: 0 on success, 1 on a failure (bad input, missing file, GL error in GL-debug builds), 2 on a usage
// error. A failed render writes no output file.
#include <cstdio>
#include <string>
#include <vector>

#include <facet/content/BuiltinScenes.hpp>
#include <facet/content/GltfExporter.hpp>
#include <facet/content/SceneFormat.hpp>
#include <facet/core/Log.hpp>
#include <facet/render/gl/Gl.hpp>
#include <facet/runtime/Engine.hpp>
#include <facet/runtime/SceneRenderer.hpp>

#include "Options.hpp"

namespace {

using namespace facet;

constexpr const char* kUsage =
    "usage: facet <command> [options]\n"
    "\n"
    "commands:\n"
    "  render [SCENE] -o OUT   render a built-in scene or a scene file to an image\n"
    "  info                    print the OpenGL vendor, renderer, version, limits and platform\n"
    "  scenes                  list the built-in scenes\n"
    "  convert SCENE -o OUT    write a scene as glTF (.glb/.gltf) or the native JSON format (.json)\n"
    "\n"
    "Run 'facet <command> --help' for a command's options.\n";

constexpr const char* kRenderUsage =
    "usage: facet render [SCENE] -o OUT [options]\n"
    "\n"
    "SCENE is a built-in scene name (see 'facet scenes') or a .json scene file; default: showcase.\n"
    "OUT's extension picks the format: .png/.jpg/.tga are 8-bit sRGB after tonemapping; .exr/.hdr hold the\n"
    "linear HDR radiance in nits before exposure and tonemapping.\n"
    "\n"
    "options:\n"
    "  -o, --output FILE   output image (required)\n"
    "  --size WxH          image size in pixels (default 1280x720)\n"
    "  --frames N          frames to simulate and render before capturing the last one (default 1)\n"
    "  --exposure EV       EV100 to expose with, replacing the camera's aperture/shutter/ISO\n"
    "  --hdr-bits 16|32    EXR precision (default 16, half float)\n"
    "  --debug-view MODE   none (default) or lambert (diffuse term only)\n"
    "  --headless          render offscreen through EGL (default when no display exists)\n"
    "  --window            render in a GLFW window\n";

constexpr const char* kInfoUsage =
    "usage: facet info [--headless | --window]\n"
    "Creates an OpenGL 4.5 core context and prints what it is and which platform created it.\n";

constexpr const char* kConvertUsage =
    "usage: facet convert SCENE -o OUT\n"
    "SCENE is a built-in scene name, a .json scene or a .gltf/.glb model. OUT's extension picks the format:\n"
    ".glb/.gltf (glTF 2.0 with embedded buffers and images) or .json (the native scene format). The write is\n"
    "atomic: on failure any previous OUT is untouched.\n";

constexpr const char* kScenesUsage = "usage: facet scenes\nLists the scenes built into this binary.\n";

void printError(const core::Error& e) { std::fprintf(stderr, "facet: error: %s\n", e.toString().c_str()); }

bool isDebugGl() {
#if defined(FACET_GL_DEBUG)
    return true;
#else
    return false;
#endif
}

int checkGlErrors() {
    const int errors = render::gl::takeErrorCount();
    if (errors && isDebugGl()) {
        std::fprintf(stderr, "facet: error: %d OpenGL errors were reported (GL-debug build)\n", errors);
        return 1;
    }
    return 0;
}

int runRender(const std::vector<std::string>& args) {
    auto options = cli::parseRenderOptions(args);
    if (!options) {
        printError(options.error());
        return 2;
    }
    if (options->help) {
        std::fputs(kRenderUsage, stdout);
        return 0;
    }
    runtime::Engine engine;
    if (auto loaded = engine.loadScene(options->scene); !loaded) {
        printError(loaded.error());
        return 1;
    }
    runtime::ContextOptions ctxOptions;
    ctxOptions.kind = options->context;
    ctxOptions.width = options->width;
    ctxOptions.height = options->height;
    ctxOptions.debug = isDebugGl();
    ctxOptions.title = "Facet - " + options->scene;
    auto context = runtime::createGlContext(ctxOptions);
    if (!context) {
        printError(context.error());
        return 1;
    }
    const auto info = render::gl::queryContextInfo();
    std::printf("GL renderer: %s | %s | %s (platform %s)\n", info.renderer.c_str(), info.version.c_str(),
                info.vendor.c_str(), (*context)->platform().c_str());

    render::RendererSettings settings;
    settings.width = options->width;
    settings.height = options->height;
    settings.debugView = options->debugView;
    auto renderer = render::Renderer::create(settings);
    if (!renderer) {
        printError(renderer.error());
        return 1;
    }
    const std::string ext = std::filesystem::path(options->output).extension().string();
    const bool hdr = ext == ".exr" || ext == ".hdr" || ext == ".EXR" || ext == ".HDR";
    runtime::SceneRenderOptions ro;
    ro.frames = options->frames;
    ro.ev100Override = options->ev100;
    ro.readHdr = hdr;
    ro.presentTo = (*context)->isWindow() ? context->get() : nullptr;
    auto result = runtime::renderFrames(engine, **renderer, ro);
    if (!result) {
        printError(result.error());
        return 1;
    }
    if (int rc = checkGlErrors()) return rc;

    auto written = hdr ? content::writeImage(options->output, result->hdr, options->hdrBits == 32)
                       : content::writeImage(options->output, result->color);
    if (!written) {
        printError(written.error());
        return 1;
    }
    const auto& frames = result->frames;
    const auto& last = frames.back();
    std::printf("frames: %zu at %dx%d | draws %zu | lights %zu | shader variants %zu\n", frames.size(),
                options->width, options->height, last.drawCount, last.lightCount, last.shaderVariants);
    // The first frame compiles shaders and uploads meshes, so it is reported on its own; GPU timer results of a
    // context's first frame are unreliable on some drivers (llvmpipe), so GPU times come from later frames.
    std::printf("frame 1 (compiles shaders, uploads meshes): cpu %.3f ms\n", frames.front().cpuMs);
    if (frames.size() > 1) {
        double cpu = 0.0;
        std::vector<double> gpu(last.passes.size(), 0.0);
        for (std::size_t f = 1; f < frames.size(); ++f) {
            cpu += frames[f].cpuMs;
            for (std::size_t p = 0; p < gpu.size() && p < frames[f].passes.size(); ++p) gpu[p] += frames[f].passes[p].gpuMs;
        }
        const double n = double(frames.size() - 1);
        std::printf("frames 2..%zu (mean): cpu %.3f ms", frames.size(), cpu / n);
        double total = 0.0;
        for (std::size_t p = 0; p < gpu.size(); ++p) {
            std::printf(" | gpu %s %.3f ms", last.passes[p].name.c_str(), gpu[p] / n);
            total += gpu[p] / n;
        }
        std::printf(" | gpu total %.3f ms\n", total);
    } else {
        std::printf("(render with --frames 2 or more for steady-state CPU and GPU frame times)\n");
    }
    std::printf("wrote %s\n", options->output.c_str());
    return 0;
}

int runInfo(const std::vector<std::string>& args) {
    auto options = cli::parseInfoOptions(args);
    if (!options) {
        printError(options.error());
        return 2;
    }
    if (options->help) {
        std::fputs(kInfoUsage, stdout);
        return 0;
    }
    runtime::ContextOptions ctxOptions;
    ctxOptions.kind = options->context;
    ctxOptions.visible = false;
    ctxOptions.debug = isDebugGl();
    auto context = runtime::createGlContext(ctxOptions);
    if (!context) {
        printError(context.error());
        return 1;
    }
    const auto info = render::gl::queryContextInfo();
    std::printf("platform:               %s\n", (*context)->platform().c_str());
    std::printf("vendor:                 %s\n", info.vendor.c_str());
    std::printf("renderer:               %s\n", info.renderer.c_str());
    std::printf("version:                %s\n", info.version.c_str());
    std::printf("glsl:                   %s\n", info.glsl.c_str());
    std::printf("max texture size:       %d\n", info.maxTextureSize);
    std::printf("max uniform block size: %d\n", info.maxUniformBlockSize);
    std::printf("max SSBO bindings:      %d\n", info.maxSsboBindings);
    std::printf("max compute invocations:%d\n", info.maxComputeInvocations);
    std::printf("max samples:            %d\n", info.maxSamples);
    std::printf("gl debug build:         %s\n", isDebugGl() ? "yes" : "no");
    return checkGlErrors();
}

int runConvert(const std::vector<std::string>& args) {
    std::string scene, output;
    for (std::size_t i = 0; i < args.size(); ++i) {
        if (args[i] == "-h" || args[i] == "--help") {
            std::fputs(kConvertUsage, stdout);
            return 0;
        }
        if ((args[i] == "-o" || args[i] == "--output") && i + 1 < args.size()) {
            output = args[++i];
        } else if (!args[i].empty() && args[i][0] == '-') {
            std::fprintf(stderr, "facet: error: %s: unknown option (see facet convert --help)\n", args[i].c_str());
            return 2;
        } else if (scene.empty()) {
            scene = args[i];
        } else {
            std::fprintf(stderr, "facet: error: %s: unexpected argument\n", args[i].c_str());
            return 2;
        }
    }
    const std::string ext = std::filesystem::path(output).extension().string();
    if (scene.empty() || output.empty() || (ext != ".glb" && ext != ".gltf" && ext != ".json")) {
        std::fprintf(stderr, "facet: error: --output: expected facet convert SCENE -o OUT.glb|.gltf|.json\n");
        return 2;
    }
    runtime::Engine engine;
    if (auto loaded = engine.loadScene(scene); !loaded) {
        printError(loaded.error());
        return 1;
    }
    auto written = ext == ".json" ? content::saveScene(output, engine.registry(), engine.assets())
                                  : content::exportGltf(output, engine.registry(), engine.assets());
    if (!written) {
        printError(written.error());
        return 1;
    }
    std::printf("wrote %s (%zu entities)\n", output.c_str(), engine.registry().aliveCount());
    return 0;
}

int runScenes(const std::vector<std::string>& args) {
    for (const auto& a : args) {
        if (a == "-h" || a == "--help") {
            std::fputs(kScenesUsage, stdout);
            return 0;
        }
        std::fprintf(stderr, "facet: error: %s: unknown option (see facet scenes --help)\n", a.c_str());
        return 2;
    }
    for (const auto& s : content::builtinScenes()) std::printf("%-16s %s\n", s.name.c_str(), s.description.c_str());
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty() || args[0] == "-h" || args[0] == "--help" || args[0] == "help") {
        std::fputs(kUsage, args.empty() ? stderr : stdout);
        return args.empty() ? 2 : 0;
    }
    const std::string command = args[0];
    args.erase(args.begin());
    if (command == "render") return runRender(args);
    if (command == "info") return runInfo(args);
    if (command == "scenes") return runScenes(args);
    if (command == "convert") return runConvert(args);
    std::fprintf(stderr, "facet: error: unknown command '%s'\n%s", command.c_str(), kUsage);
    return 2;
}
