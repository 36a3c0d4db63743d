#pragma once
#include <functional>
// Generated scenes for benchmarks and tests (the facet_bench target: the `facet bench` commands and Facet's tests
// link it; the runtime library a game links does not contain it).
#include <cstdint>
#include <span>
#include <vector>

#include <facet/content/Image.hpp>
#include <facet/ecs/Components.hpp>
#include <facet/runtime/Engine.hpp>

namespace facet::bench {

// A 28 m field of 40 boxes on a ground plane under `lights` small point and spot lights (every third a spot),
// seen from above and ahead. Ranges shrink as sqrt(1024 / lights) so that any point is reached by about the
// same number of lights at every count (the "many small lights" case clustered shading is for).
void buildLightField(runtime::Engine& engine, int lights, std::uint32_t seed);

// Stencil shadow load: a `grid` x `grid` field of UV spheres (`segments` x segments/2 each, one shared mesh) on a
// ground that casts nothing, under `lights` shadow-casting lights (points with an 8 m range, every fourth a
// spot) above it, seen from above and ahead. Returns the caster triangle count.
std::size_t buildShadowField(runtime::Engine& engine, int lights, int grid, int segments);

// Draw submission load: `count` cubes (one shared mesh, each with its own material: base colour, roughness and
// metallic vary) in a square grid on the XZ plane, under one directional light and no environment, with the
// camera above and ahead seeing the whole grid. Seeded, so every run draws the same frame. With `tiles`, each
// entity is a 1 m quad (2 triangles) instead of a cube (12): on a software rasteriser, where vertex work runs
// on the CPU inside the draw call, this leaves the submission cost itself to measure.
void buildDrawField(runtime::Engine& engine, int count, std::uint32_t seed, bool tiles = false);

// Depth of field edges: an emissive half-plane (x >= 0) at `depth` in front of a camera at the origin with a thin
// lens (sensor 0.1 m, field of view 0.5 rad, f/1: lens radius 0.098 m) focused at `focus`, `depthOfField` as
// given; white (1 nit) alone, or red over a green emissive wall filling the view at `background` metres. No
// lights, no environment: the reference tracer's thin lens renders it exactly and fast. `scale` multiplies every
// length of the scene but the lens (depths, focus, the planes, the near plane).
void buildDepthOfFieldEdge(runtime::Engine& engine, float depth, bool depthOfField, float focus = 2.0f, float background = 0.0f,
                           float scale = 1.0f);

// A high-frequency normal map (facet bench aa, TaaTest): a 4 m polished metal floor (roughness 0.15) whose
// procedural noise normal map (1024 texels, 128 cells across: about 1.5 px a cell at 2 m and 160x90) tilts the
// normal by up to 0.3 about one axis, lit by a point light beyond it so that its highlight sparkles across the
// bumps, under a dim procedural sky; the camera 1.2 m above it looking 0.5 rad down, with `antiAliasing`.
void buildNormalMappedFloor(runtime::Engine& engine, ecs::AntiAliasing antiAliasing);

// Glare sources over black (bloom against the eye's glare): a pinhole camera at the origin (field of view
// kGlareFov) with `bloom`, and emissive squares 2 m ahead (warm white, facing the camera): by default
// kGlareSources, a 1e5-nit point (1.6 cm, about one pixel at 160x90), a 1000-nit 10-cm square and a 20-nit 40-cm
// panel, all well inside the frame, so the border plays no part.
inline constexpr float kGlareFov = 0.8f;
struct GlareSource {
    vec2 centre;  // metres on the plane 2 m ahead
    float size;   // metres
    float nits;
};
inline constexpr GlareSource kGlareSources[] = {{vec2(-0.5f, 0.2f), 0.016f, 1e5f}, {vec2(0.4f, -0.1f), 0.1f, 1000.0f}, {vec2(0.0f), 0.4f, 20.0f}};
void buildGlareSources(runtime::Engine& engine, float bloom, std::span<const GlareSource> sources = kGlareSources);
// The glare's error (facet bench bloom, BloomAgainstGlareTest): the summed absolute difference of `image` from
// `reference` over the glare the reference adds to `without` (its summed difference from it), red, green and
// blue; NaN when the reference adds none (nothing to measure, so no bound holds).
double glareError(const content::ImageRgbaF& image, const content::ImageRgbaF& reference, const content::ImageRgbaF& without);

// Screen-space reflection scenes: three spheres (radii 0.5, 0.35, 0.45 m) standing on a 40 m floor (a metal of
// base colour 0.95 and `roughness`), the camera 1.3 m up and 5 m back looking 0.22 rad down, with
// screenSpaceReflections. Lit: diffuse red, white and green spheres under a low sun (4000 lux) and the procedural
// sky (1500 nits); else emissive red, green and blue spheres (1000 nits) in the dark, so the floor shows only
// what it reflects. Mirrored: no floor, the spheres mirrored below it, which is exactly what a perfect mirror
// shows (the exact ray trace the reflections are measured against). `scale` multiplies every length. With
// `sdfFloor` the floor is an SDF plane (unbounded) instead of the mesh.
struct ReflectionScene {
    float roughness = 0.0f;
    bool lit = true;
    bool mirrored = false;
    float scale = 1.0f;
    bool sdfFloor = false;
    bool sdfSpheres = false;  // the spheres as SDF shapes (reflected SDF surfaces)
    bool pole = false;        // a thin emissive green pole (6 cm, about a pixel at 160x90; 1.2 m tall) instead of the spheres
    float yaw = 0.0f;         // the camera turned about +Y (radians): a sphere's reflection reaching the screen edge
};
void buildReflectionScene(runtime::Engine& engine, const ReflectionScene& scene);
// Whether pixel (x, y) (top row 0) of a width x height frame of that scene sees the floor (within its 40 m)
// before any sphere: the pixels its reflections are measured over, from the scene's geometry alone.
bool reflectionSceneFloorPixel(const ReflectionScene& scene, int x, int y, int width, int height);
// Whether that floor pixel's mirror ray (the view ray reflected at the floor) meets a sphere: where a perfect
// mirror shows one, from the geometry alone.
bool reflectionSceneMirrorHit(const ReflectionScene& scene, int x, int y, int width, int height);
// The relative mean absolute difference of `image` from `reference` over those pixels (rgb: sum |i - r| / sum r),
// or over those of them `include` accepts; -1 for images of different sizes or an empty or black reference.
double reflectionSceneFloorError(const ReflectionScene& scene, const content::ImageRgbaF& image, const content::ImageRgbaF& reference,
                                 const std::function<bool(int x, int y)>& include = {});

// Anti-aliasing (facet bench aa, TaaTest): a bright emissive square turned 0.3 rad about the view axis at 2 m
// (edges at every slope), `squareX` metres right of the view axis, before a wall of thin emissive bars at 4 m
// (1 cm wide: about a fifth of a pixel at 160x90, so they alias into broken lines) or, with `subpixelLights`, a
// grid of small bright lights over the whole view instead (2 cm squares of 2000 nits: half a pixel at 160x90, so a pixel
// centre finds some and misses others, and they flicker as anything moves), on black; the camera at the origin
// with `antiAliasing`, turned `cameraYaw` radians to the left; without `bars`, the square alone; with
// `sdfSquare`, the square is an SDF box 1 cm thick instead of a mesh. Returns the square's entity, for moving it.
struct AntiAliasingScene {
    float squareX = 0.0f;
    float cameraYaw = 0.0f;
    bool bars = true;
    bool subpixelLights = false;
    bool sdfSquare = false;
};
ecs::Entity buildAntiAliasingScene(runtime::Engine& engine, ecs::AntiAliasing antiAliasing, const AntiAliasingScene& scene = {});
// A display image rendered at `factor` x the size box-filtered down (the resolve of `factor`^2 samples a pixel
// after tonemapping): rgb in [0, 1], row-major.
std::vector<double> boxFilterDisplay(const content::ImageRgba8& big, int factor);
// Linear radiance rendered at `factor` x the size box-filtered down (the pixel filter a sensor applies), then
// exposed, tonemapped (ACES fitted, as the renderer's default) and sRGB-encoded: rgb display values in [0, 1].
std::vector<double> boxFilterRadianceToDisplay(const content::ImageRgbaF& big, int factor, float exposure);
// The mean absolute difference of a display image from such a reference (rgb, every pixel).
double meanDisplayError(const content::ImageRgba8& image, const std::vector<double>& reference);

}  // namespace facet::bench
