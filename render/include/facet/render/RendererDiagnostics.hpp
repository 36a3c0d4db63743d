#pragma once
// Internal diagnostics of the Renderer, for Facet's own tests and benchmarks: each reads GPU state back (a
// stall) or exposes internals whose form changes with the renderer. Not part of the engine's API; a game needs
// none of them, and they may change without notice.
#include <cstdint>
#include <vector>

#include <facet/render/Renderer.hpp>

namespace facet::render::diagnostics {

// Reads the last frame's depth back and counts, on the CPU, the light evaluations per pixel of the current
// path for `world` (the world that frame rendered). It stalls and costs a CPU culling pass. It counts every
// covered pixel as opaque mesh surface (surface lists where the frame had them); forward+ SDF pixels, which
// shade from froxel lists, are not told apart (the benchmark scenes have none).
LightEvaluationStats measureLightEvaluations(const Renderer& renderer, const RenderWorld& world);
// The last frame's shadow mask layer `layer` (lights 32 * layer ... 32 * layer + 31 by slot, bit per light),
// top row first; empty when the frame had no shadowed light. Slots follow the order of the world's lights
// among those shadowed (stats().shadows.shadowedLights).
std::vector<std::uint32_t> readShadowMask(const Renderer& renderer, int layer = 0);
// The last frame's surface light lists (ClusterSettings::surfaceTileSize), per tile in rows of
// ceil(width / tile size), bottom row first (tile rows start at the bottom edge, as GL's window coordinates:
// a partial row is the top one), ascending light indices; empty when the frame had none.
std::vector<std::vector<std::uint32_t>> readSurfaceLightLists(const Renderer& renderer);
// The last frame's visibility past SDF shadow casters for mask slot `slot` (1 lit, 0 shadowed, penumbrae
// between), top row first; empty when the frame had no SDF shadows.
std::vector<float> readSdfShadowVisibility(const Renderer& renderer, int slot);
// The mask slot of each world light in the last frame (0: unshadowed, else 1 + slot).
const std::vector<std::uint32_t>& shadowSlots(const Renderer& renderer);
// The renderer's shader library (which variants a frame compiled).
ShaderLibrary& shaders(Renderer& renderer);
// Automatic exposure: the luminance histogram last read back from the GPU (the previous frame's, with the default
// read-back latency), and the metered (adapted) EV100 before the camera's compensation.
const LuminanceHistogram& lastLuminanceHistogram(const Renderer& renderer);
float meteredEv100(const Renderer& renderer);

}  // namespace facet::render::diagnostics
