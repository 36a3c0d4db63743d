#include <algorithm>
#include <cmath>
#include <cstdio>

#include <facet/content/Image.hpp>
#include <facet/reference/PathTracer.hpp>
#include <facet/render/TonemapReference.hpp>
#include <facet/render/extract/ExtractRenderWorld.hpp>
#include <facet/runtime/Engine.hpp>

#include "OptionTable.hpp"
#include "RenderReference.hpp"

namespace facet::cli {

content::ImageRgba8 displayImage(const content::ImageRgbaF& radiance, double exposure, render::Tonemapper curve) {
    content::ImageRgba8 out{radiance.width, radiance.height, std::vector<std::uint8_t>(radiance.pixels.size(), 255)};
    for (std::size_t i = 0; i < radiance.pixels.size(); i += 4) {
        const glm::dvec3 c = glm::dvec3(radiance.pixels[i], radiance.pixels[i + 1], radiance.pixels[i + 2]) * exposure;
        const glm::dvec3 t = curve == render::Tonemapper::PbrNeutral ? render::reference::tonemapPbrNeutral(c)
                             : curve == render::Tonemapper::AgX      ? render::reference::tonemapAgx(c)
                                                                     : render::reference::tonemapAcesFitted(c);
        for (std::size_t k = 0; k < 3; ++k) out.pixels[i + k] = std::uint8_t(std::lround(255.0 * content::linearToSrgb(std::clamp(t[int(k)], 0.0, 1.0))));
    }
    return out;
}

std::filesystem::path standardErrorPath(const std::filesystem::path& radiance) {
    std::filesystem::path p = radiance;
    p.replace_extension(".stderr" + radiance.extension().string());
    return p;
}

core::Expected<void> writeReferenceImage(const std::filesystem::path& path, const reference::ReferenceImage& image) {
    // Full float: the standard error's alpha holds sample counts, which half floats hold exactly only to 2048.
    if (auto written = content::writeImage(path, image.radiance, true); !written) return written;
    return content::writeImage(standardErrorPath(path), image.standardError, true);
}

int runReferenceRender(const RenderOptions& options) {
    runtime::Engine engine;
    engine.assets().setAllowOutsideContentRoot(options.allowOutsideContentRoot);
    if (auto loaded = engine.loadScene(options.scene); !loaded) {
        printError(loaded.error());
        return 1;
    }
    const double step = 1.0 / 60.0;  // the GL render's simulated frames, so both see the same scene state
    for (int f = 0; f < options.frames; ++f) engine.update(step);
    render::ExtractSettings extract;
    extract.aspect = float(options.width) / float(options.height);
    extract.ev100Override = options.ev100;
    extract.warnings = &engine.frameWarnings();
    render::RenderWorld world = render::extractRenderWorld(engine.registry(), extract);
    if (!options.depthOfField) world.camera.lensRadius = 0.0f;  // --dof off: a pinhole
    reference::ReferenceSettings settings;
    settings.width = options.width;
    settings.height = options.height;
    settings.samplesPerPixel = options.samplesPerPixel;
    settings.maxBounces = options.bounces;
    settings.seed = std::uint32_t(options.seed);
    settings.timeLimitSeconds = options.timeLimit;
    settings.tileIndex = options.tileIndex;
    settings.tileCount = options.tileCount;
    settings.firstSample = options.firstSample;
    settings.filter = options.blackmanHarris ? reference::PixelFilter::BlackmanHarris : reference::PixelFilter::Box;
    settings.progress = true;
    auto write = [&](const reference::ReferenceImage& image) -> core::Expected<void> {
        if (options.hdrOutput) return writeReferenceImage(options.output, image);
        return content::writeImage(options.output, displayImage(image.radiance, world.camera.exposure, options.tonemapper));
    };
    // A preview that fails to write is not fatal: the final image reports the error.
    if (options.preview) settings.onPass = [&](const reference::ReferenceImage& image) { (void)write(image); };
    auto image = reference::renderReference(world, engine.assets(), settings, &engine.jobs());
    if (!image) {
        printError(image.error());
        return 1;
    }
    for (const std::string& w : image->warnings) std::fprintf(stderr, "facet: warning: %s\n", w.c_str());
    if (auto written = write(*image); !written) {
        printError(written.error());
        return 1;
    }
    if (options.hdrOutput) std::printf("wrote %s and %s\n", options.output.c_str(), standardErrorPath(options.output).string().c_str());
    else std::printf("wrote %s\n", options.output.c_str());
    if (options.tileCount > 1) std::printf("tile %d of %d\n", options.tileIndex, options.tileCount);
    std::printf("reference: %dx%d, %d samples per pixel, %d bounces, %.2f s, %.2f M rays/s\n", settings.width, settings.height,
                image->samplesPerPixel, settings.maxBounces, image->seconds, double(image->rays) / std::max(image->seconds, 1e-9) * 1e-6);
    // Noise as facet compare would measure it against the converged image, and what 1% would take at this rate.
    const double noise = reference::expectedRelativeRmse(*image), factor = (noise / 0.01) * (noise / 0.01);
    std::printf("noise: relative RMSE %.3g%% (from the standard error); 1%% needs about %.0f samples per pixel, %.1f s\n", noise * 100.0,
                std::ceil(image->samplesPerPixel * factor), image->seconds * factor);
    return 0;
}

}  // namespace facet::cli
