#pragma once
// The reference path tracer (render/reference/): renders a RenderWorld to linear radiance with its per-pixel
// standard error, in the units and orientation of Renderer::readHdr (nits, top row first), so the two can be
// compared pixel for pixel (`facet render --reference`, `facet compare`).
//
// Light transport: the glTF 2.0 metallic-roughness BRDF (BrdfModel.hpp, written independently of the GLSL) with
// multiple scattering between microfacets and visible-normal sampling; point, spot and directional lights with the engine's units, falloff and range window,
// sampled directly; the environment (procedural sky evaluated exactly, or an equirectangular HDR image)
// importance-sampled and combined with BRDF sampling by multiple importance sampling (power heuristic);
// emissive surfaces where paths hit them; Russian roulette after three bounces. Shadows follow castsShadows
// (lights and meshes), alpha-masked and blended materials cast none, as in the real-time renderer; back faces of
// single-sided materials are invisible, as under back-face culling.
//
// Not yet: SDF shapes (skipped with a warning), a thin-lens camera.
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include <facet/content/AssetCache.hpp>
#include <facet/content/Image.hpp>
#include <facet/core/Error.hpp>
#include <facet/core/JobSystem.hpp>
#include <facet/render/RenderWorld.hpp>

namespace facet::reference {

// Box: uniform over the pixel. Blackman-Harris: the 4-term window 4 pixels wide (the usual reference for
// anti-aliasing comparisons: little aliasing, little blur).
enum class PixelFilter { Box, BlackmanHarris };

struct ReferenceImage;

struct ReferenceSettings {
    int width = 320;
    int height = 180;
    int samplesPerPixel = 64;
    // Scattering events a path may have. 1: light reaching the first surface hit straight from the lights, the
    // environment or an emitter (what the real-time frame models, though it leaves the environment unoccluded);
    // more: global illumination.
    int maxBounces = 1;
    // The Kulla-Conty multiple-scattering lobe (BrdfModel.hpp); off: the single-scattering BRDF alone, what the
    // real-time renderer draws with RendererSettings::multiscatterCompensation off.
    bool multipleScattering = true;
    PixelFilter filter = PixelFilter::Box;
    std::uint32_t seed = 1;
    double timeLimitSeconds = 0.0;  // > 0: stop after the pass that crosses it (fewer samples, said in the result)
    bool progress = false;          // a progress line with an ETA on stderr after each pass
    // Called after each pass of samples with the image so far (a progressive preview), on the calling thread.
    std::function<void(const ReferenceImage&)> onPass;
    // Pieces of one render, for spreading it over machines (mergeReferenceImages puts them together): the rows of
    // tile `tileIndex` of `tileCount` horizontal bands (the others get no samples), and sample indices from
    // `firstSample` on (batches [0, n) and [n, 2n) merge into the render of 2n samples).
    int tileIndex = 0, tileCount = 1;
    int firstSample = 0;
};

struct ReferenceImage {
    content::ImageRgbaF radiance;       // mean radiance per pixel (rgb, nits); alpha 1 (0 where a tile left no samples)
    content::ImageRgbaF standardError;  // standard error of that mean per channel; alpha: the pixel's sample count
    int samplesPerPixel = 0;            // taken (fewer than asked when the time limit ended the render)
    double seconds = 0.0;
    std::uint64_t rays = 0;             // camera, bounce and shadow rays
    std::vector<std::string> warnings;  // what the tracer left out of this world (SDF shapes, ...)
};

// Renders `world` (camera-relative, as extraction makes it) with the meshes and textures of `assets`. Runs on
// `jobs` when given (rows in parallel); the image does not depend on the thread count.
core::Expected<ReferenceImage> renderReference(const render::RenderWorld& world, const content::AssetCache& assets,
                                               const ReferenceSettings& settings, core::JobSystem* jobs = nullptr);

// The relative RMSE the image is expected to have against the converged one, from its standard error: the
// square root of the mean over sampled pixels and RGB of se^2 / (r^2 + 0.01), the relative MSE `facet compare`
// reports (content/ImageMetrics.hpp). Noise falls as 1 / sqrt(samples), so reaching a target e takes
// (expected / e)^2 times the samples.
double expectedRelativeRmse(const ReferenceImage& image);

// Combines pieces of one render (tiles, sample batches, or both) pixel by pixel, weighting each by its sample
// count (the standard error's alpha) and pooling their variances. Tiles merge bit for bit into the render they
// split. Fails naming the piece whose size differs.
core::Expected<ReferenceImage> mergeReferenceImages(std::span<const ReferenceImage> pieces);

}  // namespace facet::reference
