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
    int tileSize = 64;                      // pixels per cluster tile side
    int slices = 24;                        // exponentially spaced depth slices
    std::uint32_t maxLightsPerCluster = 256;  // list capacity; overflowing lights are counted in FrameStats
};

}  // namespace facet::render
