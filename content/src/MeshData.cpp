// Mesh validation and the generic normal/tangent generators.
#include <cmath>

#include <facet/content/MeshData.hpp>

namespace facet::content {

Bounds MeshData::bounds() const {
    if (positions.empty()) return {};
    Bounds b{positions[0], positions[0]};
    for (const vec3& p : positions) {
        b.min = glm::min(b.min, p);
        b.max = glm::max(b.max, p);
    }
    return b;
}

core::Expected<void> validateMesh(const MeshData& mesh, const std::string& name) {
    const std::size_t n = mesh.positions.size();
    if (n == 0) return core::fail(name, "positions", "mesh has no vertices");
    if (mesh.normals.size() != n) return core::fail(name, "normals", "count differs from positions");
    if (!mesh.tangents.empty() && mesh.tangents.size() != n)
        return core::fail(name, "tangents", "count differs from positions");
    if (!mesh.uvs.empty() && mesh.uvs.size() != n) return core::fail(name, "uvs", "count differs from positions");
    if (mesh.indices.empty() || mesh.indices.size() % 3 != 0)
        return core::fail(name, "indices", "index count " + std::to_string(mesh.indices.size()) +
                                               " is not a positive multiple of 3");
    for (std::size_t i = 0; i < mesh.indices.size(); ++i)
        if (mesh.indices[i] >= n)
            return core::fail(name, "indices/" + std::to_string(i),
                              "index " + std::to_string(mesh.indices[i]) + " out of range (vertex count " +
                                  std::to_string(n) + ")");
    for (std::size_t i = 0; i < n; ++i)
        if (!isFinite(mesh.positions[i]) || !isFinite(mesh.normals[i]))
            return core::fail(name, "positions/" + std::to_string(i), "non-finite vertex attribute");
    return {};
}

void computeNormals(MeshData& mesh) {
    mesh.normals.assign(mesh.positions.size(), vec3(0.0f));
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
        // The cross product's length is twice the triangle area: summing it weights by area.
        const vec3 n = glm::cross(mesh.positions[b] - mesh.positions[a], mesh.positions[c] - mesh.positions[a]);
        mesh.normals[a] += n;
        mesh.normals[b] += n;
        mesh.normals[c] += n;
    }
    for (vec3& n : mesh.normals) {
        const float len = glm::length(n);
        n = len > 0.0f ? n / len : vec3(0.0f, 1.0f, 0.0f);
    }
}

namespace {
vec3 anyOrthogonal(const vec3& n) {
    const vec3 axis = std::abs(n.x) < 0.9f ? vec3(1.0f, 0.0f, 0.0f) : vec3(0.0f, 1.0f, 0.0f);
    return glm::normalize(glm::cross(axis, n));
}
}  // namespace

void computeTangents(MeshData& mesh) {
    const std::size_t n = mesh.positions.size();
    std::vector<vec3> tan(n, vec3(0.0f)), bitan(n, vec3(0.0f));
    if (mesh.uvs.size() == n) {
        for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
            const std::uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
            const vec3 e1 = mesh.positions[i1] - mesh.positions[i0];
            const vec3 e2 = mesh.positions[i2] - mesh.positions[i0];
            const vec2 d1 = mesh.uvs[i1] - mesh.uvs[i0];
            const vec2 d2 = mesh.uvs[i2] - mesh.uvs[i0];
            const float det = d1.x * d2.y - d2.x * d1.y;
            if (std::abs(det) < 1e-20f) continue;
            const float r = 1.0f / det;
            const vec3 sdir = (e1 * d2.y - e2 * d1.y) * r;
            const vec3 tdir = (e2 * d1.x - e1 * d2.x) * r;
            for (std::uint32_t i : {i0, i1, i2}) {
                tan[i] += sdir;
                bitan[i] += tdir;
            }
        }
    }
    mesh.tangents.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const vec3& nrm = mesh.normals[i];
        vec3 t = tan[i] - nrm * glm::dot(nrm, tan[i]);
        const float len = glm::length(t);
        t = len > 1e-12f ? t / len : anyOrthogonal(nrm);
        const float w = glm::dot(glm::cross(nrm, t), bitan[i]) < 0.0f ? -1.0f : 1.0f;
        mesh.tangents[i] = vec4(t, w);
    }
}

}  // namespace facet::content
