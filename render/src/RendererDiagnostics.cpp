// Read-backs of the Renderer's internal state for Facet's tests and benchmarks (RendererDiagnostics.hpp).
#include <algorithm>

#include <facet/render/RendererDiagnostics.hpp>

#include "RendererImpl.hpp"

namespace facet::render::diagnostics {

LightEvaluationStats measureLightEvaluations(const Renderer& renderer, const RenderWorld& world) {
    const auto& s = RendererDiagnosticsAccess::impl(renderer);
    const RenderTargets& t = s.targets;
    const clusters::LightSets sets = clusters::splitLights(world.lights);
    const clusters::Grid grid = clusters::makeGrid(t.width, t.height, s.settings.clusters, world.camera, world.lights, sets);
    // The CPU lists are a superset of every light reaching a cluster's points (the cluster test checks the GPU
    // lists match them), so the exact count only needs to look at them.
    const auto lists = clusters::cullOnCpu(grid, world.camera, world.lights, sets);
    const std::vector<float> depth = t.depth.readDepth();
    const bool clustered = s.settings.path != RenderPath::Forward;
    // Opaque pixels on clustered paths loop over their tile's surface list when the frame had them.
    const int surfaceTile = clustered ? grid.surfaceTile : 0;
    const auto surfaceLists = surfaceTile > 0 ? clusters::cullSurfacesOnCpu(grid, surfaceTile, world.camera, world.lights, lists, depth)
                                              : std::vector<std::vector<std::uint32_t>>{};
    const std::size_t surfaceTilesX = grid.surfaceTilesX;
    LightEvaluationStats out;
    double evaluated = 0.0, exact = 0.0;
    for (int y = 0; y < t.height; ++y)
        for (int x = 0; x < t.width; ++x) {
            const float d = depth[std::size_t(y) * std::size_t(t.width) + std::size_t(x)];
            if (d <= 0.0f) continue;  // sky
            const vec3 p = clusters::surfacePoint(world.camera.projection, t.width, t.height, x, y, d);
            const auto& list = lists[clusters::clusterAt(grid, float(x) + 0.5f, float(y) + 0.5f, -p.z)];
            std::size_t reaching = sets.global.size();
            for (std::uint32_t i : list) reaching += clusters::lightReaches(world.lights[i], world.camera.view, p);
            exact += double(reaching);
            const std::size_t froxel = std::min<std::size_t>(list.size(), grid.maxPerCluster);
            std::size_t listed = froxel;  // also for tiles that fell back to their froxel lists
            if (surfaceTile > 0) {
                const auto& tileList = surfaceLists[std::size_t(y / surfaceTile) * surfaceTilesX + std::size_t(x / surfaceTile)];
                if (tileList.size() != 1 || tileList.front() != clusters::kSurfaceFallback) listed = tileList.size();
            }
            evaluated += clustered ? double(listed + sets.global.size()) : double(world.lights.size());
            ++out.pixels;
        }
    if (out.pixels) {
        out.evaluatedPerPixel = evaluated / double(out.pixels);
        out.exactPerPixel = exact / double(out.pixels);
    }
    return out;
}

std::vector<std::uint32_t> readShadowMask(const Renderer& renderer, int layer) {
    const auto& s = RendererDiagnosticsAccess::impl(renderer);
    if (!s.settings.shadows || !s.shadows.active() || layer < 0 || layer >= s.shadows.mask().layers()) return {};
    return topRowFirst(s.shadows.mask().readUint(layer), s.shadows.mask().height());
}

std::vector<std::vector<std::uint32_t>> readSurfaceLightLists(const Renderer& renderer) {
    const auto& s = RendererDiagnosticsAccess::impl(renderer);
    if (s.settings.path == RenderPath::Forward || !s.clusters.surfaceLists()) return {};
    return s.clusters.readSurfaceLists();
}

std::vector<float> readSdfShadowVisibility(const Renderer& renderer, int slot) {
    const auto& s = RendererDiagnosticsAccess::impl(renderer);
    const gl::Texture2D& v = s.shadows.sdfVisibility();
    if (!v || slot < 0 || slot >= v.layers()) return {};
    return topRowFirst(v.readRed(slot), v.height());
}

const std::vector<std::uint32_t>& shadowSlots(const Renderer& renderer) { return RendererDiagnosticsAccess::impl(renderer).shadowSlots; }

ShaderLibrary& shaders(Renderer& renderer) { return RendererDiagnosticsAccess::impl(renderer).shaders; }

const LuminanceHistogram& lastLuminanceHistogram(const Renderer& renderer) {
    return RendererDiagnosticsAccess::impl(renderer).autoExposure.histogram();
}

float meteredEv100(const Renderer& renderer) { return RendererDiagnosticsAccess::impl(renderer).autoExposure.ev100(); }

}  // namespace facet::render::diagnostics
