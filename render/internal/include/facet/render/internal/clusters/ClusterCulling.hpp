#pragma once
// GPU side of clustered light culling: uploads the frame's grid and light lists, dispatches
// cluster_cull.comp, and binds the per-cluster lists for forward+ shading (include/clusters.glsl).
#include <cstdint>
#include <vector>

#include <facet/core/Error.hpp>
#include <facet/render/ShaderLibrary.hpp>
#include <facet/render/gl/Gl.hpp>
#include <facet/render/internal/clusters/ClusterGrid.hpp>

namespace facet::render::clusters {

struct CullCounters {
    std::uint32_t droppedEntries = 0;      // light entries past a cluster's capacity or the pool's
    std::uint32_t overflowingClusters = 0;
    std::uint32_t listedEntries = 0;       // entries stored, all clusters
    // Surface light lists never drop a light: a tile with more candidates than they hold, or past the pool,
    // shades from its froxel lists instead (counted here).
    std::uint32_t surfaceTilesPastCapacity = 0;
    std::uint32_t surfaceTilesPastPool = 0;
    std::uint32_t listedSurfaceEntries = 0;
};

class ClusterCulling {
public:
    // Grid and lists for this frame (the light buffer itself is the renderer's, bound at its usual binding).
    void prepare(const RenderWorld& world, int width, int height, const ClusterSettings& settings);
    core::Expected<void> cull(ShaderLibrary& shaders);
    // Whether this frame has surface light lists (grid().surfaceTile > 0): then cullSurfaces runs once the frame's
    // opaque depth exists, and opaque shading reads them (SURFACE_LISTS).
    bool surfaceLists() const { return grid_.surfaceTile > 0; }
    // The buffers that hold the lists (what the frame graph tracks; bind() binds them with the rest).
    const gl::Buffer& froxelLists() const { return indices_; }
    const gl::Buffer& surfaceListBuffer() const { return surfaceIndices_; }
    // Builds them from `depth` (reversed-Z, the target's size) and the froxel lists `cull` wrote.
    core::Expected<void> cullSurfaces(ShaderLibrary& shaders, const gl::Texture2D& depth);
    // Binds the lists and the ClusterData block for shading.
    void bind() const;
    const Grid& grid() const { return grid_; }
    const LightSets& sets() const { return sets_; }
    // Waits for the GPU; grows the index pool if this frame overflowed it. Unread counters are read when the next
    // frame is prepared (by then the GPU is normally done), so the pool grows without a stall every frame.
    CullCounters readCounters();
    const CullCounters& lastCounters() const { return last_; }
    // Per cluster, the light indices the GPU listed (tests).
    std::vector<std::vector<std::uint32_t>> readLists() const;
    // Per surface tile (rows of grid().surfaceTilesX, bottom row first), the light indices listed, ascending, or
    // {kSurfaceFallback} for a tile that fell back to its froxel lists (tests).
    std::vector<std::vector<std::uint32_t>> readSurfaceLists() const;
    std::size_t bytes() const;

private:
    Grid grid_;
    LightSets sets_;
    int width_ = 1, height_ = 1;
    std::uint32_t poolCapacity_ = 0;  // entries in the shared index pool
    std::uint32_t surfacePoolCapacity_ = 0;
    bool countersPending_ = false, surfaceCountersPending_ = false;
    CullCounters last_;
    gl::Buffer uniforms_, counts_, indices_, global_, ranged_, stats_;
    gl::Buffer surfaceRanges_, surfaceIndices_, surfaceStats_;  // empty while no frame had surface lists
};

}  // namespace facet::render::clusters
