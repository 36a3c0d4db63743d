#pragma once
// Mesh topology for algorithms that need connectivity (stencil shadow volume silhouettes, mesh repair):
// vertices welded by exact position (split UV/normal seams join), triangle edge adjacency, and the defects that
// make a mesh unsafe for shadow volumes: boundary (open) edges, non-manifold edges (more than two triangles)
// and degenerate triangles. Built with OpenMesh's half-edge structure; computed once per mesh asset and cached
// (AssetCache::topology).
#include <array>
#include <cstdint>
#include <vector>

#include <facet/content/MeshData.hpp>

namespace facet::content {

struct MeshTopology {
    static constexpr std::uint32_t kNone = 0xffffffffu;
    std::vector<std::uint32_t> weldedVertex;  // per original vertex: its welded vertex id
    std::size_t weldedVertexCount = 0;
    // Per triangle, per edge k (from corner k to corner k+1): the triangle across it, or kNone (boundary, or
    // a non-manifold edge, whose neighbour is ambiguous).
    std::vector<std::array<std::uint32_t, 3>> neighbours;
    std::size_t boundaryEdges = 0;
    std::size_t nonManifoldEdges = 0;
    std::size_t degenerateTriangles = 0;  // zero area or repeated welded vertex; they get no neighbours
    std::size_t refusedTriangles = 0;     // would make the surface non-manifold or inconsistently wound
    bool watertight = false;              // closed 2-manifold: every edge shared by exactly two triangles
};

MeshTopology computeTopology(const MeshData& mesh);

}  // namespace facet::content
