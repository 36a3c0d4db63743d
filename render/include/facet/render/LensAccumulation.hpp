#pragma once
// The thin lens of the rasterised scene by accumulation: the mean of pinhole frames seen from points of the
// camera's aperture, each frustum sheared so that the focus plane keeps its pixels, converges to the thin-lens
// image of exactly what the renderer rasterises. It is depth of field's reference inside the GL renderer (issue
// 18: it separates the depth-of-field pass's error from shading's), `facet render --dof accumulate` and the
// depth-of-field tests; the cost is one frame per view.
#include <facet/content/Image.hpp>
#include <facet/core/Error.hpp>
#include <facet/render/RenderWorld.hpp>

namespace facet::content {
class AssetCache;
}

namespace facet::render {

class Renderer;

// Cell (i, j) of a grid x grid stratification of the unit square mapped onto the unit disk by Shirley and
// Chiu's concentric map (its cell centre).
vec2 concentricLensPoint(int i, int j, int grid);

// `world` as the pinhole camera at `lensPoint` (metres on the lens plane, camera axes) sees it: draws and lights
// moved by the opposite offset (render space is camera-relative; the origin follows, so world-space procedural
// textures stay put) and the projection sheared by lensPoint / focus.
RenderWorld lensView(const RenderWorld& world, vec2 lensPoint);

// The mean of grid x grid lens views' linear HDR frames (Renderer::readHdr). A pinhole camera (lensRadius 0)
// gives its one frame. Meshes and lights only: a world with SDF shapes is refused (their compiled transforms
// are not moved yet).
core::Expected<content::ImageRgbaF> accumulateThinLens(Renderer& renderer, const RenderWorld& world, const content::AssetCache& assets,
                                                       int grid);

}  // namespace facet::render
