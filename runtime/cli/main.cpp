// `facet`: the command-line front end of the runtime. Subcommands: render, info, scenes, convert, compare, merge,
// bench.
// Exit status: 0 on success, 1 on a failure (bad input, missing file, GL error in GL-debug builds), 2 on a usage
// error. A failed render writes no output file.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <facet/core/Version.hpp>
#include <facet/runtime/App.hpp>
#include <facet/content/BuiltinScenes.hpp>
#include <facet/content/FileFormat.hpp>
#include <facet/content/Flip.hpp>
#include <facet/content/GltfExporter.hpp>
#include <facet/content/GltfImporter.hpp>
#include <facet/content/ImageMetrics.hpp>
#include <facet/content/SceneFormat.hpp>
#include <facet/core/File.hpp>
#include <facet/core/Log.hpp>
#include <facet/ecs/Components.hpp>
#include <facet/render/GlareSpread.hpp>
#include <facet/render/LensAccumulation.hpp>
#include <facet/render/extract/ExtractRenderWorld.hpp>
#include <facet/render/gl/Gl.hpp>
#include <facet/runtime/Engine.hpp>
#include <facet/runtime/SceneRenderer.hpp>

#include "BenchIbl.hpp"
#include "BenchLights.hpp"
#include "BenchSdf.hpp"
#include "BenchDof.hpp"
#include "BenchSsr.hpp"
#include "BenchAa.hpp"
#include "BenchBloom.hpp"
#include "BenchDraws.hpp"
#include "BenchShadows.hpp"
#include "OptionTable.hpp"
#include "Options.hpp"
#include "RenderReference.hpp"

namespace {

using namespace facet;

constexpr const char* kUsage =
    "usage: facet <command> [options]\n"
    "       facet --version\n"
    "\n"
    "commands:\n"
    "  render [SCENE] -o OUT   render a built-in scene or a scene file to an image\n"
    "  info                    print the OpenGL vendor, renderer, version, limits and platform\n"
    "  scenes                  list the built-in scenes\n"
    "  convert SCENE -o OUT    write a scene as glTF (.glb/.gltf) or the native JSON format (.json)\n"
    "  merge -o OUT PIECE...   combine reference render pieces (--tile, --samples-from) by their sample counts\n"
    "  compare TEST REF        error of a linear HDR image against a reference: relative MSE, relative luminance\n"
    "  bench import FILE       time a glTF import phase by phase against tinygltf's bare load\n"
    "  bench lights            many-light GPU times and light evaluations per pixel on every render path\n"
    "  bench ibl               specular prefilter GPU time against error per sample count\n"
    "  bench shadows           stencil shadow volumes: extraction per million triangles, GPU ms and fill per light\n"
    "  bench draws             draw submission: renderer CPU ms per frame against entity count, per path\n"
    "  bench sdf               SDF sphere tracing GPU time against hit and image error per step count and epsilon\n"
    "  bench dof               depth of field GPU time against error (the reference's thin lens) per sample count\n"
    "  bench ssr               screen-space reflections' GPU time against error (the reference's one-bounce\n"
    "                          specular) per max steps, pyramid levels and roughness cutoff\n"
    "  bench bloom             bloom's GPU time, the radiance it keeps and its reach per chain length\n"
    "  bench aa                anti-aliasing's error against 16x supersampling at rest and in motion, GPU ms\n"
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
    "  --tonemap CURVE     aces (default, ACES fitted), neutral (Khronos PBR Neutral) or agx\n"
    "  --path PATH         forward (default: every light per fragment), forward_plus (clustered light culling)\n"
    "                      or deferred (G-buffer + clustered lighting pass; transparent surfaces forward+)\n"
    "  --depth-prepass     forward paths: depth first, then shade each pixel once\n"
    "  --specular-aa       geometric specular anti-aliasing of normal maps and curvature (Kaplanyan-Hill)\n"
    "  --dof on|off|fast|half|accumulate  depth of field of a camera with depthOfField (default on: the camera\n"
    "                      decides, by gathering; half: gathering at half resolution; fast: from a blur pyramid;\n"
    "                      accumulate: the mean of --lens-grid N (default 8) squared pinhole frames from points\n"
    "                      of the aperture, the rasterised scene's exact thin lens, meshes only; off: a pinhole\n"
    "                      frame); the reference tracer follows on and off\n"
    "  --ssr on|off|this-frame  screen-space reflections of a camera with screenSpaceReflections (default on:\n"
    "                      the camera decides, from the previous frame's colour; this-frame: from this frame's\n"
    "                      lit colour, composited after shading; off: none, the environment's specular light)\n"
    "  --bloom on|off|flat|reference  bloom of a camera with bloom > 0 (default on: the camera decides, the\n"
    "                      levels weighted to the eye's glare spread; off: none; flat: every level the same;\n"
    "                      reference: the frame without bloom convolved on the CPU with the eye's glare spread)\n"
    "  --aa none|fxaa|taa  anti-aliasing instead of the camera's antiAliasing (default: the camera's)\n"
    "  --auto-exposure on|off  automatic exposure of a camera with autoExposure (default on: the camera\n"
    "                      decides; off: its physical exposure); --exposure EV turns it off\n"
    "  --no-cache          bake image-based lighting even when a cached bake exists ($FACET_CACHE_DIR,\n"
    "                      else $XDG_CACHE_HOME/facet/ibl or ~/.cache/facet/ibl), and do not store it\n"
    "  --stats             per-pass GPU and CPU times, culled passes, CPU stages and GPU memory\n"
    "  --allow-outside-content-root\n"
    "                      let the scene reference files outside its own directory (refused otherwise, so that a\n"
    "                      scene from elsewhere cannot read what it likes); see facet convert --reference-outside\n"
    "  --reference         render with the reference path tracer on the CPU (no GL context): linear radiance\n"
    "                      and, beside HDR output, its per-pixel standard error (OUT.stderr.exr)\n"
    "  --spp N             reference: samples per pixel (default 64)\n"
    "  --bounces N         reference: scattering events per path (default 1: direct light, what the real-time\n"
    "                      frame models; more: global illumination)\n"
    "  --seed N            reference: random seed (default 1); the image does not depend on the thread count\n"
    "  --time-limit S      reference: stop after the pass of samples that crosses S seconds\n"
    "  --preview           reference: rewrite OUT after every pass of samples (1/16 of them), a progressive preview\n"
    "  --tile I/N          reference: render only tile I of N horizontal bands (combine with facet merge)\n"
    "  --samples-from K    reference: sample indices from K on (batches to combine with facet merge)\n"
    "  --filter F          reference: pixel filter, box (default) or blackman-harris (4 px wide)\n"
    "  --headless          render offscreen through EGL (default when no display exists)\n"
    "  --window            render in a GLFW window\n";

constexpr const char* kInfoUsage =
    "usage: facet info [--headless | --window]\n"
    "Creates an OpenGL 4.5 core context and prints what it is and which platform created it.\n";

constexpr const char* kConvertUsage =
    "usage: facet convert SCENE -o OUT [--separate-bin] [--reference-textures] [--reference-outside]\n"
    "                     [--allow-outside-content-root]\n"
    "SCENE is a built-in scene name, a .json scene or a .gltf/.glb model. OUT's extension picks the format:\n"
    ".glb/.gltf (glTF 2.0 with embedded buffers and images) or .json (the native scene format). For .gltf,\n"
    "--separate-bin writes the buffer to OUT's name with .bin, and --reference-textures references textures that\n"
    "come from image files by relative URI instead of embedding them. Writes are atomic: on failure any previous\n"
    "OUT is untouched.\n"
    "A model converted to .json becomes a scene that references it by a path relative to OUT. A scene may only\n"
    "reference files below its own directory unless its loader allows more, so a model elsewhere needs\n"
    "--reference-outside: the reference then leaves OUT's directory ('../models/a.glb'), and loading the scene\n"
    "needs --allow-outside-content-root (facet render and convert take it; AssetCache::setAllowOutsideContentRoot).\n";

constexpr const char* kBenchUsage =
    "usage: facet bench import FILE [--runs N]\n"
    "       facet bench lights [--size WxH] [--lights N,N] [--frames N] [--paths P,P] (see facet bench lights --help)\n"
    "       facet bench ibl [--hdr FILE] (prefilter speed against error; see facet bench ibl --help)\n"
    "       facet bench shadows [--size WxH] [--lights N] [--grid N] [--segments N] (see facet bench shadows --help)\n"
    "       facet bench sdf [--size WxH] [--frames N] [--scene NAME|FILE] (see facet bench sdf --help)\n"
    "       facet bench dof [--size WxH] [--frames N] [--spp N] (see facet bench dof --help)\n"
    "       facet bench ssr [--size WxH] [--frames N] [--spp N] (see facet bench ssr --help)\n"
    "       facet bench bloom [--size WxH] [--frames N] (see facet bench bloom --help)\n"
    "       facet bench aa [--size WxH] [--frames N] (see facet bench aa --help)\n"
    "       facet bench draws [--size WxH] [--counts N,N] [--frames N] [--paths P,P] (see facet bench draws --help)\n"
    "Imports a .gltf/.glb N times (default 7) and prints the median of each phase: parse, image decode, mesh\n"
    "processing (primitives, normals, tangents), scene building, mesh topology (welding + adjacency), the GPU's\n"
    "first frame (upload + shader variants), and the ratio of the full import to tinygltf's bare load.\n";

constexpr const char* kCompareUsage =
    "usage: facet compare TEST.exr REFERENCE.exr [--metric rel|mse|flip] [-o DIFF.png] [--scale E] [--mask MASK.png]\n"
    "                     [--ppd N]\n"
    "Both images hold linear radiance (.exr/.hdr, as 'facet render -o X.exr' writes them) of the same size.\n"
    "Prints the relative MSE over pixels and channels, (t - r)^2 / (r^2 + 0.01) (Rousselle et al. 2011), the mean\n"
    "and 99th-percentile relative luminance error (Rec. 709 luminance, |L(t) - L(r)| / L(r), L(r) floored at 1e-3\n"
    "of the reference's mean) and the RMSE; with --metric flip also HDR-FLIP (Andersson et al. 2020, 2021: the\n"
    "perceptual difference in [0, 1], the largest LDR-FLIP over exposures from the reference's brightest pixel to\n"
    "its median; mean, 99th percentile and the exposures) for a viewer at N pixels per degree (--ppd, default 67:\n"
    "a 0.7 m wide 4K monitor at 0.7 m). -o writes the chosen metric per pixel (--metric: rel, the default; mse, the\n"
    "relative squared error; flip) as a false-colour image: black (0) through blue, green and yellow to red at E\n"
    "and above (--scale; default 0.1 for rel and mse, 1 for flip).\n"
    "--mask counts only the pixels whose red channel in MASK (an image of the same size) is not 0.\n";

constexpr const char* kMergeUsage =
    "usage: facet merge -o OUT.exr PIECE.exr [PIECE.exr ...]\n"
    "Combines pieces of one 'facet render --reference' render (tiles from --tile I/N, sample batches from\n"
    "--samples-from K, or both) pixel by pixel, weighting each by its sample count and pooling variances. Each\n"
    "PIECE.exr is read with its PIECE.stderr.exr; OUT.exr and OUT.stderr.exr are written. Pixels only one piece\n"
    "sampled (tiles) are copied exactly, so a tiled render merges bit for bit into the single render.\n";

constexpr const char* kScenesUsage = "usage: facet scenes\nLists the scenes built into this binary.\n";

// $FACET_CACHE_DIR, else $XDG_CACHE_HOME/facet/ibl, else ~/.cache/facet/ibl; empty when none is known.
std::filesystem::path defaultCacheDirectory() {
    if (const char* dir = std::getenv("FACET_CACHE_DIR"); dir && *dir) return dir;
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return std::filesystem::path(xdg) / "facet" / "ibl";
    if (const char* home = std::getenv("HOME"); home && *home) return std::filesystem::path(home) / ".cache" / "facet" / "ibl";
    return {};
}

using cli::printError;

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
    if (!options) return cli::reportUsageError(options.error(), "render");
    if (options->help) {
        std::fputs(kRenderUsage, stdout);
        return 0;
    }
    if (options->reference) return cli::runReferenceRender(*options);
    // The same App a game runs on: headless frames advance a fixed 1/60 s, so renders are repeatable; a window
    // (--window) shows them as they come, in real time.
    runtime::AppSettings app;
    app.context.kind = options->context;
    app.context.width = options->width;
    app.context.height = options->height;
    app.context.debug = isDebugGl();
    app.context.title = "Facet - " + options->scene;
    app.scene = options->scene;
    app.frames = std::max(options->frames, 1);
    app.hotReload = false;
    app.ev100Override = options->ev100;
    app.configureEngine = [&](runtime::Engine& e) { e.assets().setAllowOutsideContentRoot(options->allowOutsideContentRoot); };
    render::RendererSettings& settings = app.renderer;
    settings.debugView = options->debugView;
    settings.tonemapper = options->tonemapper;
    settings.path = options->path;
    settings.depthPrepass = options->depthPrepass;
    settings.specularAntiAliasing = options->specularAntiAliasing;
    settings.depthOfField = options->depthOfField && !options->accumulateDepthOfField;  // accumulate: pinhole views
    if (options->fastDepthOfField) settings.dofMode = render::RendererSettings::DepthOfFieldMode::Pyramid;
    if (options->halfDepthOfField) settings.dofHalfResolution = true;
    settings.reflections.enabled = options->reflections;
    if (options->reflectionsThisFrame) settings.reflections.source = render::ReflectionSettings::Source::ThisFrame;
    settings.bloom.enabled = options->bloom;
    if (options->flatBloom) settings.bloom.spread = render::BloomSpread::Flat;
    settings.autoExposure.enabled = options->autoExposure;
    settings.antiAliasing = options->antiAliasing;
    if (options->cache) settings.ibl.cacheDirectory = defaultCacheDirectory();
    auto created = runtime::App::create(app);
    if (!created) {
        printError(created.error());
        return 1;
    }
    runtime::App& application = **created;
    runtime::Engine& engine = application.engine();
    render::Renderer& renderer = application.renderer();
    const auto info = render::gl::queryContextInfo();
    std::printf("GL renderer: %s | %s | %s (platform %s)\n", info.renderer.c_str(), info.version.c_str(),
                info.vendor.c_str(), application.context().platform().c_str());

    const bool hdr = options->hdrOutput;
    runtime::SceneRenderResult result;
    for (bool more = true; more;) {
        const std::uint64_t before = application.frameCount();
        auto next = application.frame();
        if (!next) {
            printError(next.error());
            return 1;
        }
        more = *next;
        const runtime::AppFrame& frame = application.lastFrame();
        if (application.frameCount() == before || !frame.rendered) continue;  // closed, or minimised
        result.frames.push_back(frame.stats);
        result.updateMs.push_back(frame.updateMs);
        result.extractMs.push_back(frame.extractMs);
    }
    if (!result.frames.empty()) {  // read back before the GL error check, which then covers the read-back too
        result.color = renderer.readColor();
        if (hdr || options->referenceBloom) result.hdr = renderer.readHdr();
    }
    if (int rc = checkGlErrors()) return rc;
    if (result.frames.empty()) {  // the window was closed before the first frame: nothing was rendered
        std::fprintf(stderr, "facet: the window was closed before the first frame; %s not written\n", options->output.c_str());
        return 1;
    }

    // The last frame's world, for the CPU-side references below (tonemapped on the CPU as the reference's images are).
    const auto lastWorld = [&] {
        render::ExtractSettings extract;
        extract.aspect = float(options->width) / float(options->height);
        extract.ev100Override = options->ev100;
        return render::extractRenderWorld(engine.registry(), extract);
    };
    if (options->accumulateDepthOfField) {
        // The last frame's world, seen from every point of the lens grid.
        const render::RenderWorld world = lastWorld();
        auto mean = render::accumulateThinLens(renderer, world, engine.assets(), options->lensGrid);
        if (!mean) {
            printError(mean.error());
            return 1;
        }
        result.hdr = std::move(*mean);
        result.color = cli::displayImage(result.hdr, world.camera.exposure, options->tonemapper);
    }
    if (options->referenceBloom) {
        // The last frame without bloom, glared on the CPU with the camera's strength over the reach of the
        // chain the renderer would have used.
        const render::RenderWorld world = lastWorld();
        result.hdr = render::glareReference(result.hdr, render::radiansPerPixel(world.camera.verticalFov, options->height),
                                             world.camera.bloom, render::bloomLevelInnerRadius(settings.bloom.levels));
        result.color = cli::displayImage(result.hdr, world.camera.exposure, options->tonemapper);
    }
    auto written = hdr ? content::writeImage(options->output, result.hdr, options->hdrBits == 32)
                       : content::writeImage(options->output, result.color);
    if (!written) {
        printError(written.error());
        return 1;
    }
    const auto& frames = result.frames;
    const auto& last = frames.back();
    std::printf("frames: %zu at %dx%d | draws %zu | lights %zu | shader variants %zu\n", frames.size(),
                options->width, options->height, last.drawCount, last.lightCount, last.shaderVariants);
    // The first frame compiles shaders and uploads meshes, so it is reported on its own; GPU timer results of a
    // context's first frame are unreliable on some drivers (llvmpipe), so GPU times come from later frames.
    std::printf("frame 1 (compiles shaders, uploads meshes): cpu %.3f ms\n", frames.front().cpuMs);
    // Steady state: frames 2..N. A pass's GPU mean covers the frames where it was measured.
    const std::size_t first = frames.size() > 1 ? 1 : 0;
    const double n = double(frames.size() - first);
    struct PassMean {
        std::string name;
        double gpu = 0.0, cpu = 0.0;
        int gpuSamples = 0;
    };
    std::vector<PassMean> passes;
    double cpu = 0.0, update = 0.0, extract = 0.0, bake = 0.0;
    for (std::size_t f = 0; f < frames.size(); ++f) {
        bake += frames[f].environmentBakeMs;
        if (f < first) continue;
        cpu += frames[f].cpuMs;
        update += result.updateMs[f];
        extract += result.extractMs[f];
        for (const render::PassTiming& p : frames[f].passes) {
            auto it = std::find_if(passes.begin(), passes.end(), [&](const PassMean& m) { return m.name == p.name; });
            if (it == passes.end()) it = passes.insert(passes.end(), PassMean{p.name});
            it->cpu += p.cpuMs;
            if (p.gpuMs >= 0.0) {
                it->gpu += p.gpuMs;
                ++it->gpuSamples;
            }
        }
    }
    if (frames.size() > 1) {
        std::printf("frames 2..%zu (mean): cpu %.3f ms", frames.size(), cpu / n);
        double total = 0.0;
        for (const PassMean& p : passes) {
            if (!p.gpuSamples) continue;
            std::printf(" | gpu %s %.3f ms", p.name.c_str(), p.gpu / p.gpuSamples);
            total += p.gpu / p.gpuSamples;
        }
        std::printf(" | gpu total %.3f ms\n", total);
    } else {
        std::printf("(render with --frames 2 or more for steady-state CPU and GPU frame times)\n");
    }
    if (options->stats) {
        std::printf("passes run (%s):\n", frames.size() > 1 ? "mean of frames 2..N" : "frame 1");
        std::printf("  %-14s %10s %10s\n", "pass", "gpu ms", "cpu ms");
        for (const PassMean& p : passes) {
            if (p.gpuSamples) std::printf("  %-14s %10.3f %10.3f\n", p.name.c_str(), p.gpu / p.gpuSamples, p.cpu / n);
            else std::printf("  %-14s %10s %10.3f\n", p.name.c_str(), "-", p.cpu / n);
        }
        std::string culled;
        for (const std::string& c : last.culledPasses) culled += (culled.empty() ? "" : ", ") + c;
        std::printf("passes culled: %s\n", culled.empty() ? "none" : culled.c_str());
        const bool fromCache = std::any_of(frames.begin(), frames.end(), [](const render::FrameStats& f) { return f.environmentFromCache; });
        std::printf("cpu stages (mean): update %.3f ms | extract %.3f ms | render submit %.3f ms | environment %s %.1f ms "
                    "(once)\n", update / n, extract / n, cpu / n, fromCache ? "loaded from cache" : "bake", bake);
        if (last.environmentShError > 0.0f || last.environmentIrradianceCube)
            std::printf("environment diffuse: %s (SH mean relative error %.2f%% against the quadrature cube)\n",
                        last.environmentIrradianceCube ? "irradiance cube" : "9 SH coefficients", double(last.environmentShError) * 100.0);
        auto mb = [](std::size_t b) { return double(b) / (1024.0 * 1024.0); };
        std::printf("gpu memory: targets %.2f MiB | transient %.2f MiB | assets %.2f MiB | environment %.2f MiB | "
                    "light lists %.2f MiB | shadows %.2f MiB | sdf %.2f MiB | draws %.2f MiB | total %.2f MiB\n", mb(last.memory.targets),
                    mb(last.memory.transient), mb(last.memory.assets), mb(last.memory.environment), mb(last.memory.lightLists),
                    mb(last.memory.shadows), mb(last.memory.sdf), mb(last.memory.draws), mb(last.memory.total()));
        const render::ShadowStats& sh = last.shadows;
        if (sh.shadowedLights || sh.skippedLights)
            std::printf("shadows: %u lights shadowed (%u needed no pass) | %u volumes, %u z-fail, %u culled | %zu triangles "
                        "(%zu caps) | extraction %.3f ms | scissor %.0f%% of the target per light\n", sh.shadowedLights,
                        sh.skippedLights, sh.volumes, sh.zFailVolumes, sh.culledVolumes, sh.volumeTriangles, sh.capTriangles,
                        sh.extractionMs, 100.0 * sh.scissorFraction);
        if (last.clusters)
            std::printf("clusters: %u | light entries %u | overflowing clusters %u | entries dropped %u\n", last.clusters,
                        last.clusterEntries, last.clustersOverflowing, last.clusterDroppedEntries);
        if (last.surfaceTiles)
            std::printf("surface light lists: %u tiles | light entries %u | tiles shaded from froxel lists instead %u\n",
                        last.surfaceTiles, last.surfaceEntries, last.surfaceFallbackTiles);
        std::printf("shader variants compiled: %zu\n", last.shaderVariants);
    }
    std::printf("wrote %s\n", options->output.c_str());
    return 0;
}

int runInfo(const std::vector<std::string>& args) {
    auto options = cli::parseInfoOptions(args);
    if (!options) return cli::reportUsageError(options.error(), "info");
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
    content::GltfExportOptions gltfOptions;
    bool referenceOutside = false, allowOutside = false;
    const cli::OptionTable table = cli::OptionTable("convert", kConvertUsage)
                                       .value({"-o", "--output"}, cli::intoString(output))
                                       .flag({"--separate-bin"}, [&] { gltfOptions.separateBinary = true; })
                                       .flag({"--reference-textures"}, [&] { gltfOptions.referenceTextures = true; })
                                       .flag({"--reference-outside"}, [&] { referenceOutside = true; })
                                       .flag({"--allow-outside-content-root"}, [&] { allowOutside = true; })
                                       .positional("SCENE", 1, cli::intoString(scene));
    if (const auto exit = table.run(args)) return *exit;
    const content::FileFormat format = content::fileFormatOf(output);
    if (scene.empty() || output.empty() || !(content::isModel(format) || format == content::FileFormat::SceneJson))
        return table.report({"", "--output", "expected facet convert SCENE -o OUT.glb|.gltf|.json"});
    const bool modelIn = content::isModel(content::fileFormatOf(scene));
    const bool jsonOut = format == content::FileFormat::SceneJson;
    if (modelIn && jsonOut) {
        // A model becomes a one-entity scene that references it (SceneInstance), so no mesh data is copied. The
        // reference is relative to the scene's directory, its content root; one that leaves it takes
        // --reference-outside, and loading it then takes the loader's explicit permission.
        std::error_code ec;
        const auto outDir = std::filesystem::weakly_canonical(std::filesystem::absolute(output).parent_path(), ec);
        const auto model = std::filesystem::weakly_canonical(std::filesystem::absolute(scene), ec);
        const auto rel = model.lexically_relative(outDir);
        const bool outside = rel.empty() || rel.begin()->string() == "..";
        if (outside && !referenceOutside) {
            printError({scene, "--output", "the model is outside " + outDir.string() + ", the directory of the scene, and a scene may only "
                                           "reference files below it: write the scene next to the model, or pass --reference-outside to "
                                           "reference it as '" + rel.generic_string() + "' (loading it then needs --allow-outside-content-root)"});
            return 1;
        }
        ecs::Registry registry;
        content::AssetCache assets;
        registry.create(ecs::Name{model.stem().string()}, ecs::Transform{}, ecs::SceneInstance{rel.generic_string()});
        ecs::Registry check;  // prove the reference loads before writing it
        content::AssetCache checkAssets;
        checkAssets.setAllowOutsideContentRoot(outside);
        if (auto text = content::sceneToText(registry, assets, outDir); !text) {
            printError(text.error());
            return 1;
        } else if (auto loaded = content::loadSceneFromText(*text, output, outDir, check, checkAssets); !loaded) {
            printError(loaded.error());
            return 1;
        }
        if (auto saved = content::saveScene(output, registry, assets); !saved) {
            printError(saved.error());
            return 1;
        }
        std::printf("wrote %s (references %s%s)\n", output.c_str(), rel.generic_string().c_str(),
                    outside ? "; load it with --allow-outside-content-root" : "");
        return 0;
    }
    runtime::Engine engine;
    engine.assets().setAllowOutsideContentRoot(allowOutside);
    if (auto loaded = engine.loadScene(scene); !loaded) {
        printError(loaded.error());
        return 1;
    }
    auto written = jsonOut ? content::saveScene(output, engine.registry(), engine.assets())
                                  : content::exportGltf(output, engine.registry(), engine.assets(), gltfOptions);
    if (!written) {
        printError(written.error());
        return 1;
    }
    std::printf("wrote %s (%zu entities)\n", output.c_str(), engine.registry().aliveCount());
    return 0;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

int runBench(const std::vector<std::string>& args) {
    if (args.empty() || args[0] == "-h" || args[0] == "--help") {
        std::fputs(kBenchUsage, args.empty() ? stderr : stdout);
        return args.empty() ? 2 : 0;
    }
    if (args[0] == "lights") return cli::runBenchLights(args);
    if (args[0] == "ibl") return cli::runBenchIbl(args);
    if (args[0] == "shadows") return cli::runBenchShadows(args);
    if (args[0] == "sdf") return cli::runBenchSdf(args);
    if (args[0] == "dof") return cli::runBenchDof(args);
    if (args[0] == "aa") return cli::runBenchAa(args);
    if (args[0] == "ssr") return cli::runBenchSsr(args);
    if (args[0] == "bloom") return cli::runBenchBloom(args);
    if (args[0] == "draws") return cli::runBenchDraws(args);
    if (args[0] != "import")
        return cli::reportUsageError({"", args[0], "unknown bench; expected import, lights, ibl, shadows, sdf, draws, dof, ssr, bloom or aa"}, "bench");
    std::string file;
    int runs = 7;
    const cli::OptionTable table = cli::OptionTable("bench import", kBenchUsage)
                                       .value({"--runs"}, cli::intoInt(runs, 1, 1000))
                                       .positional("FILE", 1, cli::intoString(file));
    if (const auto exit = table.run(std::span(args).subspan(1))) return *exit;
    if (file.empty()) return table.report({"", "FILE", "missing: facet bench import FILE"});
    std::vector<double> parse, decode, mesh, scene, topology, total, bare;
    for (int run = 0; run < runs; ++run) {
        ecs::Registry registry;
        content::AssetCache assets;
        const auto start = std::chrono::steady_clock::now();
        auto imported = content::importGltf(file, registry, assets);
        if (!imported) {
            printError(imported.error());
            return 1;
        }
        const double importMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        const auto topoStart = std::chrono::steady_clock::now();
        registry.each<ecs::MeshRenderer>([&](ecs::Entity, const ecs::MeshRenderer& mr) { (void)assets.topology(mr.mesh); });
        topology.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - topoStart).count());
        const auto& t = imported->timings;
        parse.push_back(t.parseMs);
        decode.push_back(t.decodeMs);
        mesh.push_back(t.meshMs);
        scene.push_back(t.sceneMs);
        total.push_back(importMs + topology.back());
        bare.push_back(content::tinygltfBareLoadMs(file));
    }
    // GPU: the first frame uploads meshes and textures and compiles the variants; the second is steady state.
    double firstFrame = 0.0, secondFrame = 0.0;
    runtime::Engine engine;
    runtime::ContextOptions ctx;
    ctx.kind = runtime::ContextKind::Headless;
    if (auto loaded = engine.loadScene(file); !loaded) {
        printError(loaded.error());
        return 1;
    }
    if (auto context = runtime::createGlContext(ctx)) {
        render::RendererSettings settings;
        settings.width = 320;
        settings.height = 180;
        settings.gpuTimings = render::RendererSettings::GpuTimings::Off;
        if (auto renderer = render::Renderer::create(settings)) {
            runtime::SceneRenderOptions ro;
            ro.frames = 2;
            if (auto r = runtime::renderFrames(engine, **renderer, ro); r && r->frames.size() == 2) {
                firstFrame = r->frames[0].cpuMs;
                secondFrame = r->frames[1].cpuMs;
            }
        }
    }
    std::printf("%s: median of %d runs\n", file.c_str(), runs);
    std::printf("  parse           %9.3f ms\n", median(parse));
    std::printf("  image decode    %9.3f ms\n", median(decode));
    std::printf("  meshes          %9.3f ms\n", median(mesh));
    std::printf("  scene           %9.3f ms\n", median(scene));
    std::printf("  topology        %9.3f ms\n", median(topology));
    std::printf("  full import     %9.3f ms (all of the above)\n", median(total));
    std::printf("  tinygltf alone  %9.3f ms (parse + buffers + decode)\n", median(bare));
    std::printf("  ratio           %9.2f x tinygltf's bare load\n", median(total) / std::max(median(bare), 1e-9));
    std::printf("  GPU first frame %9.3f ms (upload + shader variants; steady frame %.3f ms)\n", firstFrame, secondFrame);
    return 0;
}

int runCompare(const std::vector<std::string>& args) {
    std::vector<std::string> images;
    std::string diff, maskFile;
    std::optional<double> scale;
    double ppd = content::kFlipPixelsPerDegree;
    enum class Metric { Relative, Mse, Flip } metric = Metric::Relative;
    const cli::OptionTable table =
        cli::OptionTable("compare", kCompareUsage)
            .value({"-o", "--output"}, cli::intoString(diff))
            .value({"--scale"}, cli::into(scale, [](const std::string& v) { return cli::finiteNumber(v, 1e-6f, 1e6f); }))
            .value({"--mask"}, cli::intoString(maskFile))
            .value({"--metric"}, cli::into(metric, [](const std::string& v) {
                       return cli::oneOf<Metric>(v, {{"rel", Metric::Relative}, {"mse", Metric::Mse}, {"flip", Metric::Flip}});
                   }))
            .value({"--ppd"}, cli::into(ppd, [](const std::string& v) { return cli::finiteNumber(v, 1.0f, 1e4f); }))
            .positional("IMAGE", 2, [&](const std::string& v) -> core::Expected<void> {
                images.push_back(v);
                return {};
            });
    if (const auto exit = table.run(args)) return *exit;
    if (images.size() != 2) return table.report({"", "IMAGE", "expected TEST and REFERENCE images"});
    if (!diff.empty() && content::fileFormatOf(diff) != content::FileFormat::Png)
        return table.report({"", "--output", "the difference image is written as .png"});
    content::ImageRgbaF loaded[2];
    for (int i = 0; i < 2; ++i) {
        if (!content::isHdrImage(content::fileFormatOf(images[std::size_t(i)]))) {
            printError({images[std::size_t(i)], "", "expected a linear .exr or .hdr image"});
            return 1;
        }
        auto image = content::readImageRgbaF(images[std::size_t(i)]);
        if (!image) {
            printError(image.error());
            return 1;
        }
        loaded[i] = std::move(*image);
    }
    std::vector<std::uint8_t> mask;
    if (!maskFile.empty()) {
        auto m = content::readImageRgba8(maskFile);
        if (!m) {
            printError(m.error());
            return 1;
        }
        if (m->width != loaded[1].width || m->height != loaded[1].height) {
            printError({maskFile, "size", "the mask must be " + std::to_string(loaded[1].width) + "x" + std::to_string(loaded[1].height)});
            return 1;
        }
        for (std::size_t i = 0; i < m->pixels.size(); i += 4) mask.push_back(m->pixels[i] ? 1 : 0);
    }
    auto error = content::compareImages(loaded[0], loaded[1], images[0], images[1], maskFile.empty() ? nullptr : &mask);
    if (!error) {
        printError(error.error());
        return 1;
    }
    std::printf("facet compare: %s against %s (%dx%d)\n", images[0].c_str(), images[1].c_str(), loaded[1].width, loaded[1].height);
    std::printf("relative MSE              %.6g\n", error->relativeMse);
    std::printf("mean relative luminance   %.6g\n", error->meanRelativeLuminance);
    std::printf("p99 relative luminance    %.6g\n", error->p99RelativeLuminance);
    std::printf("RMSE                      %.6g\n", error->rmse);
    const std::vector<std::uint8_t>* counted = maskFile.empty() ? nullptr : &mask;
    std::vector<float> perPixel;
    if (metric == Metric::Flip) {
        content::FlipExposures exposures;
        content::FlipMap flip = content::hdrFlip(loaded[0], loaded[1], ppd, &exposures);
        std::printf("HDR-FLIP mean             %.6g\n", flip.mean(counted));
        std::printf("HDR-FLIP p99              %.6g\n", flip.percentile(0.99, counted));
        std::printf("HDR-FLIP exposures        %d from %.3g to %.3g stops (%.1f pixels per degree)\n", exposures.count, exposures.start,
                    exposures.stop, ppd);
        perPixel = std::move(flip.error);
    } else if (!diff.empty()) {
        perPixel = content::perPixelError(metric == Metric::Mse ? content::ErrorMetric::RelativeSquared : content::ErrorMetric::RelativeLuminance,
                                          loaded[0], loaded[1]);
    }
    if (!diff.empty()) {
        const double fullScale = scale.value_or(metric == Metric::Flip ? 1.0 : 0.1);
        if (auto written = content::writeImage(diff, content::falseColour(perPixel, loaded[1].width, loaded[1].height, fullScale)); !written) {
            printError(written.error());
            return 1;
        }
        std::printf("wrote %s\n", diff.c_str());
    }
    return 0;
}

int runMerge(const std::vector<std::string>& args) {
    std::vector<std::string> pieces;
    std::string output;
    const cli::OptionTable table = cli::OptionTable("merge", kMergeUsage)
                                       .value({"-o", "--output"}, cli::intoString(output))
                                       .positional("PIECE", 1 << 16, [&](const std::string& v) -> core::Expected<void> {
                                           pieces.push_back(v);
                                           return {};
                                       });
    if (const auto exit = table.run(args)) return *exit;
    if (content::fileFormatOf(output) != content::FileFormat::Exr) return table.report({"", "--output", "expected OUT.exr"});
    if (pieces.empty()) return table.report({"", "PIECE", "expected at least one piece"});
    std::vector<reference::ReferenceImage> images;
    for (const std::string& piece : pieces) {
        reference::ReferenceImage image;
        auto radiance = content::readImageRgbaF(piece);
        if (!radiance) {
            printError(radiance.error());
            return 1;
        }
        auto error = content::readImageRgbaF(cli::standardErrorPath(piece));
        if (!error) {
            printError(error.error());
            return 1;
        }
        image.radiance = std::move(*radiance);
        image.standardError = std::move(*error);
        images.push_back(std::move(image));
    }
    auto merged = reference::mergeReferenceImages(images);
    if (!merged) {
        printError(merged.error());
        return 1;
    }
    if (auto written = cli::writeReferenceImage(output, *merged); !written) {
        printError(written.error());
        return 1;
    }
    std::printf("merged %zu pieces into %s (up to %d samples per pixel)\n", pieces.size(), output.c_str(), merged->samplesPerPixel);
    return 0;
}

int runScenes(const std::vector<std::string>& args) {
    if (const auto exit = cli::OptionTable("scenes", kScenesUsage).run(args)) return *exit;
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
    if (args[0] == "--version" || args[0] == "version") {
        std::printf("facet %s\n", facet::kVersionString);
        return 0;
    }
    const std::string command = args[0];
    args.erase(args.begin());
    if (command == "render") return runRender(args);
    if (command == "info") return runInfo(args);
    if (command == "scenes") return runScenes(args);
    if (command == "convert") return runConvert(args);
    if (command == "compare") return runCompare(args);
    if (command == "merge") return runMerge(args);
    if (command == "bench") return runBench(args);
    std::fprintf(stderr, "facet: error: unknown command '%s'\n%s", command.c_str(), kUsage);
    return 2;
}
