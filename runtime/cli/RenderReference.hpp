#pragma once
// `facet render --reference`: the scene through the reference path tracer (render/reference/), written as the GL
// render would be (.exr/.hdr: linear radiance in nits; .png/.jpg/.tga: exposed, tonemapped, sRGB-encoded), plus
// the per-pixel standard error next to HDR output (OUT with ".stderr" before the extension).
#include "Options.hpp"

namespace facet::cli {

int runReferenceRender(const RenderOptions& options);

}  // namespace facet::cli
