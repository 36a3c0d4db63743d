#pragma once
// Render paths and the clustered light-culling grid (render/src/clusters/ClusterGrid.hpp).
#include <cstdint>

namespace facet::render {

enum class RenderPath {
    Forward,      // every light for every fragment: the reference the other paths must match
    ForwardPlus,  // lights culled per froxel cluster by a compute pass, then shaded forward
    Deferred,     // G-buffer, then one clustered lighting pass; transparent surfaces drawn forward+ on top
};

struct ClusterSettings {
    // Chosen with `facet bench lights` (1280x720, llvmpipe; table in docs/architecture.md): 32 px x 128 slices
    // keeps evaluations within 2x of exact at 1,024 lights with a quarter of the clusters of 16 px tiles.
    int tileSize = 32;                      // pixels per cluster tile side
    int slices = 128;                       // exponentially spaced depth slices
    std::uint32_t maxLightsPerCluster = 256;  // list capacity; overflowing lights are counted in FrameStats
    // Surface light lists for opaque shading: per tile of this many pixels (8 or 16; 0: off; also off while it
    // does not divide tileSize, since a surface tile must lie in one froxel column),
    // the froxel lights that reach one of the tile's surface points in depth (the forward+ path then lays depth
    // down first). 8 px: 16,384 lights 11.1 -> 1.85 evaluations per exact one at 1280x720 (facet bench lights).
    int surfaceTileSize = 8;
};

}  // namespace facet::render
