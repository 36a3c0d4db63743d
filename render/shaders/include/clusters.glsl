// Clustered light lists (render/src/clusters/ClusterGrid.hpp; filled by cluster_cull.comp). Needs frame.glsl.
// ClusterData (uClusterGrid, uClusterParams, uClusterLights, uSurfaceTiles; ClusterUniforms in
// facet/render/GpuLayouts.hpp) comes from layouts.glsl.

// Each cluster's lights are a range (offset, count) of one shared index pool, so memory follows the lights
// actually listed rather than clusters x capacity.
#ifdef CLUSTER_CULL
layout(std430, binding = SSBO_CLUSTER_RANGES) writeonly buffer ClusterRanges { uvec2 clusterRanges[]; };
layout(std430, binding = SSBO_CLUSTER_INDICES) writeonly buffer ClusterIndices { uint clusterIndices[]; };
#else
layout(std430, binding = SSBO_CLUSTER_RANGES) readonly buffer ClusterRanges { uvec2 clusterRanges[]; };
layout(std430, binding = SSBO_CLUSTER_INDICES) readonly buffer ClusterIndices { uint clusterIndices[]; };
#endif
layout(std430, binding = SSBO_GLOBAL_LIGHTS) readonly buffer GlobalLights { uint globalLights[]; };
layout(std430, binding = SSBO_RANGED_LIGHTS) readonly buffer RangedLights { uint rangedLights[]; };

// Cluster of a fragment from its window position and view distance (positive, metres).
uint clusterOf(vec2 fragCoord, float viewDistance) {
    uvec2 tile = min(uvec2(fragCoord / uClusterParams.w), uClusterGrid.xy - 1u);
    float s = log(max(viewDistance, uClusterParams.x) / uClusterParams.x) * uClusterParams.z;
    uint slice = min(uint(max(s, 0.0)), uClusterGrid.z - 1u);
    return (slice * uClusterGrid.y + tile.y) * uClusterGrid.x + tile.x;
}

// Surface light lists (surface_cull.comp): per screen tile, the lights reaching one of its opaque surface points.
// A tile whose range count is SURFACE_FALLBACK had more candidates than the culling holds (or the pool was
// full): its pixels use their froxel lists.
const uint SURFACE_FALLBACK = 0xffffffffu;
#ifdef SURFACE_LISTS
layout(std430, binding = SSBO_SURFACE_RANGES) readonly buffer SurfaceRanges { uvec2 surfaceRanges[]; };
layout(std430, binding = SSBO_SURFACE_INDICES) readonly buffer SurfaceIndices { uint surfaceIndices[]; };

uint surfaceTileOf(vec2 fragCoord) {
    uvec2 tile = uvec2(fragCoord) / uSurfaceTiles.y;
    return tile.y * uSurfaceTiles.x + tile.x;
}
#endif
