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
    std::vector<vec2> uvs;        // texture coordinates, glTF convention (origin top-left)
    std::vector<std::uint32_t> indices;  // counter-clockwise front faces, 3 per triangle

    std::size_t vertexCount() const { return positions.size(); }
    std::size_t triangleCount() const { return indices.size() / 3; }
    Bounds bounds() const;
};

// Checks attribute array sizes, index range and finiteness. The error's field names the offending array.
core::Expected<void> validateMesh(const MeshData& mesh, const std::string& name);

// Area-weighted smooth normals from the triangles (replaces mesh.normals).
void computeNormals(MeshData& mesh);

// Per-vertex tangents from the UV parameterisation, accumulated per triangle and Gram-Schmidt orthogonalised
// against the normal (Lengyel 2001). Vertices without usable UVs get an arbitrary tangent orthogonal to the normal.
void computeTangents(MeshData& mesh);

}  // namespace facet::content
