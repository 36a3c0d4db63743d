// Topology through OpenMesh: welded vertices become OpenMesh vertices, triangles become faces. OpenMesh refuses
// faces that would make an edge non-manifold (a "complex edge"); those triangles are counted and their edges
// marked non-manifold. Adjacency is read from the half-edge structure: the face across each half-edge.
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <cstring>
#include <unordered_map>

#include <facet/content/MeshTopology.hpp>

namespace facet::content {
namespace {

struct PositionKey {
    std::uint32_t x, y, z;
    bool operator==(const PositionKey&) const = default;
};
struct PositionHash {
    std::size_t operator()(const PositionKey& k) const {
        return (std::size_t(k.x) * 73856093u) ^ (std::size_t(k.y) * 19349663u) ^ (std::size_t(k.z) * 83492791u);
    }
};
PositionKey keyOf(const vec3& p) {
    // Exact position equality (+0 and -0 unified), as seams in imported meshes duplicate positions bit for bit.
    auto bits = [](float f) {
        if (f == 0.0f) f = 0.0f;
        std::uint32_t b;
        std::memcpy(&b, &f, 4);
        return b;
    };
    return {bits(p.x), bits(p.y), bits(p.z)};
}

}  // namespace

MeshTopology computeTopology(const MeshData& mesh) {
    using Om = OpenMesh::TriMesh_ArrayKernelT<>;
    omerr().disable();  // refused faces are counted and reported by us, not printed by OpenMesh
    MeshTopology t;
    t.weldedVertex.resize(mesh.positions.size());
    std::unordered_map<PositionKey, std::uint32_t, PositionHash> weld;
    Om om;
    std::vector<Om::VertexHandle> vh;
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        auto [it, fresh] = weld.try_emplace(keyOf(mesh.positions[i]), std::uint32_t(vh.size()));
        if (fresh) vh.push_back(om.add_vertex(Om::Point(mesh.positions[i].x, mesh.positions[i].y, mesh.positions[i].z)));
        t.weldedVertex[i] = it->second;
    }
    t.weldedVertexCount = vh.size();
    const std::size_t triangles = mesh.indices.size() / 3;
    t.neighbours.assign(triangles, {MeshTopology::kNone, MeshTopology::kNone, MeshTopology::kNone});
    std::vector<Om::FaceHandle> faceOf(triangles);
    std::vector<std::uint32_t> triangleOf;  // OpenMesh face index -> triangle
    // Triangles per welded undirected edge, counted directly: more than two makes the edge non-manifold.
    std::unordered_map<std::uint64_t, std::uint32_t> edgeUses;
    for (std::size_t f = 0; f < triangles; ++f) {
        const std::uint32_t a = t.weldedVertex[mesh.indices[3 * f]], b = t.weldedVertex[mesh.indices[3 * f + 1]],
                            c = t.weldedVertex[mesh.indices[3 * f + 2]];
        const vec3 e1 = mesh.positions[mesh.indices[3 * f + 1]] - mesh.positions[mesh.indices[3 * f]];
        const vec3 e2 = mesh.positions[mesh.indices[3 * f + 2]] - mesh.positions[mesh.indices[3 * f]];
        if (a == b || b == c || a == c || glm::length(glm::cross(e1, e2)) == 0.0f) {
            ++t.degenerateTriangles;
            continue;
        }
        for (auto [u, v] : {std::pair{a, b}, {b, c}, {c, a}})
            ++edgeUses[(std::uint64_t(std::min(u, v)) << 32) | std::max(u, v)];
        // OpenMesh refuses a face that would make an edge or vertex non-manifold (or flip an edge's orientation);
        // such a face gets no neighbours.
        faceOf[f] = om.add_face(vh[a], vh[b], vh[c]);
        if (!faceOf[f].is_valid()) {
            ++t.refusedTriangles;
            continue;
        }
        if (triangleOf.size() <= std::size_t(faceOf[f].idx())) triangleOf.resize(std::size_t(faceOf[f].idx()) + 1);
        triangleOf[std::size_t(faceOf[f].idx())] = std::uint32_t(f);
    }
    for (const auto& [edge, uses] : edgeUses)
        if (uses > 2) ++t.nonManifoldEdges;
    for (std::size_t f = 0; f < triangles; ++f) {
        if (!faceOf[f].is_valid()) continue;
        for (int k = 0; k < 3; ++k) {
            const auto from = vh[t.weldedVertex[mesh.indices[3 * f + std::size_t(k)]]];
            const auto to = vh[t.weldedVertex[mesh.indices[3 * f + std::size_t((k + 1) % 3)]]];
            const auto face = om.face_handle(om.opposite_halfedge_handle(om.find_halfedge(from, to)));
            if (face.is_valid()) t.neighbours[f][std::size_t(k)] = triangleOf[std::size_t(face.idx())];
        }
    }
    for (auto e : om.edges())
        if (om.is_boundary(e)) ++t.boundaryEdges;
    t.watertight = t.boundaryEdges == 0 && t.nonManifoldEdges == 0 && t.refusedTriangles == 0 &&
                   triangles > t.degenerateTriangles;
    return t;
}

}  // namespace facet::content
