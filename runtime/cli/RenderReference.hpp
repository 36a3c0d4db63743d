#pragma once
// `facet render --reference`: the scene through the reference path tracer (render/reference/), written as the GL
// render would be (.exr/.hdr: linear radiance in nits; .png/.jpg/.tga: exposed, tonemapped, sRGB-encoded), plus
// the per-pixel standard error next to HDR output (OUT with ".stderr" before the extension; its alpha is the
// pixel's sample count, so pieces rendered with --tile or --samples-from can be merged: `facet merge`).
#include <filesystem>

#include <facet/content/Image.hpp>
#include <facet/core/Error.hpp>
#include <facet/render/Renderer.hpp>
#include <facet/reference/PathTracer.hpp>

#include "Options.hpp"

namespace facet::cli {

int runReferenceRender(const RenderOptions& options);
// What the GL tonemap pass does to the pre-exposed HDR target, on the CPU curves (render/TonemapReference.hpp):
// `radiance` in nits times `exposure`, tonemapped and sRGB-encoded.
content::ImageRgba8 displayImage(const content::ImageRgbaF& radiance, double exposure, render::Tonemapper curve);
// OUT.exr -> OUT.stderr.exr.
std::filesystem::path standardErrorPath(const std::filesystem::path& radiance);
// Radiance and standard error (alpha: sample counts), both full float, atomically.
core::Expected<void> writeReferenceImage(const std::filesystem::path& path, const reference::ReferenceImage& image);

}  // namespace facet::cli
