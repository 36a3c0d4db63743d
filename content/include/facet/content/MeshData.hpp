#pragma once
// CPU-side triangle mesh: indexed triangles with per-vertex attributes in separate arrays (struct of arrays).
// Tangents are vec4: xyz is the unit tangent along +U, w = +-1 gives the bitangent as cross(normal, tangent) * w
// (the glTF convention).
#include <cstdint>
#include <string>
#include <vector>

#include <facet/core/Error.hpp>
#include <facet/core/Math.hpp>

namespace facet::content {

struct Bounds {
    vec3 min{0.0f};
    vec3 max{0.0f};
};

struct MeshData {
    std::vector<vec3> positions;  // metres
    std::vector<vec3> normals;    // unit length
    std::vector<vec4> tangents;   // unit xyz, w = handedness
    std::vector<vec2> uvs;        // TEXCOORD_0, glTF convention (origin top-left, V down the image)
    std::vector<vec2> uvs1;       // TEXCOORD_1 (e.g. lightmaps, detail maps); empty when the mesh has none
    std::vector<std::uint32_t> indices;  // counter-clockwise front faces, 3 per triangle

    std::size_t vertexCount() const { return positions.size(); }
    std::size_t triangleCount() const { return indices.size() / 3; }
    Bounds bounds() const;
};

// Checks attribute array sizes, index range and finiteness. The error's field names the offending array.
core::Expected<void> validateMesh(const MeshData& mesh, const std::string& name);

// Smooth normals from the triangles, each face weighted by its area and by its angle at the vertex (replaces
// mesh.normals).
void computeNormals(MeshData& mesh);

// Per-vertex tangents from the TEXCOORD_0 parameterisation with the defining properties of MikkTSpace
// (Mikkelsen 2008, "Simulation of Wrinkled Surfaces Revisited", sec. 4): each triangle's dP/du is projected onto
// the plane of each corner's vertex normal, normalised and weighted by the corner's angle; triangles are grouped
// per vertex by UV handedness, and a vertex used by both mirrored and unmirrored triangles is split in two (so
// this may append vertices and rewrite indices). w follows glTF: bitangent = cross(normal, tangent) * w points up
// the image (-dP/dv). Triangles with degenerate UVs take their vertices' tangents; vertices with no usable UVs
// get an arbitrary tangent orthogonal to the normal.
void computeTangents(MeshData& mesh);

}  // namespace facet::content
