#pragma once
// Froxel clusters for light culling: screen tiles of `tileSize` pixels times depth slices spaced exponentially
// between the near plane and `far` (the farthest view distance any ranged light reaches), as in Olsson et al.
// 2012, "Clustered Deferred and Forward Shading". Cluster bounds are view-space AABBs of the tile's frustum
// slice. A light is listed in a cluster when its range sphere meets the AABB and, for spot lights, when its
// cone meets the AABB's bounding sphere (Wronski 2017, "Cull that cone!"): both tests are conservative.
// Lights without a range (and directional lights) reach everything and are shaded from a global list.
// The compute shader render/shaders/cluster_cull.comp implements the same tests; this is the CPU reference.
#include <cstdint>
#include <vector>

#include <facet/core/Math.hpp>
#include <facet/render/ClusterSettings.hpp>
#include <facet/render/RenderWorld.hpp>

namespace facet::render::clusters {

struct Grid {
    std::uint32_t tilesX = 1, tilesY = 1, slices = 1;
    std::uint32_t maxPerCluster = 256;
    int tileSize = 64;
    int surfaceTile = 0;  // surface light list tile size (ClusterSettings::surfaceTileSize when valid, else 0)
    std::uint32_t surfaceTilesX = 0, surfaceTilesY = 0;
    std::uint32_t surfaceTileCount() const { return surfaceTilesX * surfaceTilesY; }
    int width = 1, height = 1;
    float nearPlane = 0.1f, farPlane = 100.0f;
    std::uint32_t count() const { return tilesX * tilesY * slices; }
    std::uint32_t index(std::uint32_t x, std::uint32_t y, std::uint32_t z) const { return (z * tilesY + y) * tilesX + x; }
};

struct Aabb {
    vec3 min{0.0f}, max{0.0f};
};

// Light indices split by how they are culled.
struct LightSets {
    std::vector<std::uint32_t> ranged;  // point and spot lights with a range: culled per cluster
    std::vector<std::uint32_t> global;  // directional and unlimited lights: shaded everywhere
};
LightSets splitLights(const std::vector<RenderLight>& lights);

// The grid for a frame; `far` is the largest view distance that a ranged light reaches (at least 2 x near).
Grid makeGrid(int width, int height, const ClusterSettings& settings, const RenderCamera& camera,
              const std::vector<RenderLight>& lights, const LightSets& sets);

// The cluster of window position (x, y) (pixels, origin bottom-left) at view distance `d`: the CPU mirror of
// clusterOf() in include/clusters.glsl.
std::uint32_t clusterAt(const Grid& grid, float x, float y, float d);

// View-space bounds of cluster (x, y, z).
Aabb clusterBounds(const Grid& grid, const mat4& projection, std::uint32_t x, std::uint32_t y, std::uint32_t z);

// Whether light `l` (world space) may reach cluster bounds `box` (view space).
bool lightMayTouch(const RenderLight& l, const mat4& view, const Aabb& box);

// Whether the light reaches view-space point p at all (its range and cone), the exact per-point test.
bool lightReaches(const RenderLight& l, const mat4& view, const vec3& p);

// CPU culling: per cluster, the ranged light indices in ascending order (uncapped).
std::vector<std::vector<std::uint32_t>> cullOnCpu(const Grid& grid, const RenderCamera& camera,
                                                  const std::vector<RenderLight>& lights, const LightSets& sets);

// View-space surface point of pixel (x, y) (origin bottom-left) from reversed-Z infinite depth `depth` (> 0), as
// include/clusters.glsl's surfacePoint().
vec3 surfacePoint(const mat4& projection, int width, int height, int x, int y, float depth);

// Surface light lists: per `tileSize` x `tileSize` screen tile, the ranged lights that reach at least one of the
// tile's surface points in `depth` (bottom row first, reversed-Z; 0: no surface), drawn from the froxel `lists`
// of the clusters those points fall in (so at most what the froxels hold). Ascending indices; the CPU mirror
// of surface_cull.comp. Tiles in rows of ceil(width / tileSize), bottom row first. A tile with more than
// kSurfaceCandidates candidates (froxel lights whose sphere meets the points' bounds) is {kSurfaceFallback}:
// its pixels shade from their froxel lists.
inline constexpr std::uint32_t kSurfaceFallback = 0xffffffffu;  // SURFACE_FALLBACK in include/clusters.glsl
inline constexpr std::size_t kSurfaceCandidates = 256;          // SURFACE_CAPACITY in surface_cull.comp
std::vector<std::vector<std::uint32_t>> cullSurfacesOnCpu(const Grid& grid, int tileSize, const RenderCamera& camera,
                                                          const std::vector<RenderLight>& lights,
                                                          const std::vector<std::vector<std::uint32_t>>& lists,
                                                          const std::vector<float>& depth);

}  // namespace facet::render::clusters
