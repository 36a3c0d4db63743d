// Mesh validation and the generic normal/tangent generators.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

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
    if (!mesh.uvs1.empty() && mesh.uvs1.size() != n) return core::fail(name, "uvs1", "count differs from positions");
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

namespace {
float cornerAngle(const vec3& toB, const vec3& toC) {
    const float lb = glm::length(toB), lc = glm::length(toC);
    if (!(lb > 0.0f && lc > 0.0f)) return 0.0f;
    return std::acos(std::clamp(glm::dot(toB, toC) / (lb * lc), -1.0f, 1.0f));
}

}  // namespace

void computeNormals(MeshData& mesh) {
    mesh.normals.assign(mesh.positions.size(), vec3(0.0f));
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
        // The cross product's length is twice the triangle area (area weighting); each corner also weighs it by
        // the triangle's angle there (Thurmer and Wuthrich 1998), so a face split into more triangles at a
        // vertex does not pull that vertex's normal towards itself.
        const vec3 n = glm::cross(mesh.positions[b] - mesh.positions[a], mesh.positions[c] - mesh.positions[a]);
        mesh.normals[a] += n * cornerAngle(mesh.positions[b] - mesh.positions[a], mesh.positions[c] - mesh.positions[a]);
        mesh.normals[b] += n * cornerAngle(mesh.positions[c] - mesh.positions[b], mesh.positions[a] - mesh.positions[b]);
        mesh.normals[c] += n * cornerAngle(mesh.positions[a] - mesh.positions[c], mesh.positions[b] - mesh.positions[c]);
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

// Appends a copy of vertex `i` (every attribute) and returns its index.
std::uint32_t duplicateVertex(MeshData& mesh, std::uint32_t i) {
    mesh.positions.push_back(mesh.positions[i]);
    mesh.normals.push_back(mesh.normals[i]);
    mesh.uvs.push_back(mesh.uvs[i]);
    if (!mesh.uvs1.empty()) mesh.uvs1.push_back(mesh.uvs1[i]);
    return std::uint32_t(mesh.positions.size() - 1);
}
}  // namespace

void computeTangents(MeshData& mesh) {
    const std::size_t n = mesh.positions.size();
    if (mesh.uvs.size() != n) {
        mesh.tangents.resize(n);
        for (std::size_t i = 0; i < n; ++i) mesh.tangents[i] = vec4(anyOrthogonal(mesh.normals[i]), 1.0f);
        return;
    }
    // Per vertex, one accumulator per handedness: [0] for w = +1, [1] for w = -1.
    struct Accumulator {
        vec3 sum{0.0f};
        bool used = false;
    };
    std::vector<std::array<Accumulator, 2>> acc(n);
    const std::size_t triangles = mesh.indices.size() / 3;
    std::vector<std::int8_t> handedness(triangles, 0);  // 0: degenerate UVs, the corners follow their vertex
    for (std::size_t t = 0; t < triangles; ++t) {
        const std::uint32_t v[3] = {mesh.indices[3 * t], mesh.indices[3 * t + 1], mesh.indices[3 * t + 2]};
        const vec3 e1 = mesh.positions[v[1]] - mesh.positions[v[0]];
        const vec3 e2 = mesh.positions[v[2]] - mesh.positions[v[0]];
        const vec2 d1 = mesh.uvs[v[1]] - mesh.uvs[v[0]];
        const vec2 d2 = mesh.uvs[v[2]] - mesh.uvs[v[0]];
        const float det = d1.x * d2.y - d2.x * d1.y;
        if (!(std::abs(det) > 1e-20f) || !std::isfinite(det)) continue;
        const vec3 dPdu = (e1 * d2.y - e2 * d1.y) / det;
        // glTF's V runs down the image, so for a counter-clockwise triangle an unmirrored mapping has det < 0 and
        // its bitangent cross(n, t) points up the image (-dP/dv): w = +1 (the glTF 2.0 spec's normalTexture: +Y up).
        const int side = det < 0.0f ? 0 : 1;
        handedness[t] = side == 0 ? 1 : -1;
        for (int c = 0; c < 3; ++c) {
            const std::uint32_t i = v[c];
            const vec3& nrm = mesh.normals[i];
            const vec3 projected = dPdu - nrm * glm::dot(nrm, dPdu);
            const float len = glm::length(projected);
            if (!(len > 0.0f) || !std::isfinite(len)) continue;
            // Corner angle weighting makes the result independent of how a polygon was triangulated (MikkTSpace).
            const float angle = cornerAngle(mesh.positions[v[(c + 1) % 3]] - mesh.positions[i],
                                            mesh.positions[v[(c + 2) % 3]] - mesh.positions[i]);
            acc[i][side].sum += projected / len * angle;
            acc[i][side].used = true;
        }
    }
    // A vertex shared by mirrored and unmirrored triangles (a UV mirror seam) becomes two vertices, one per
    // handedness; averaging across the seam would cancel the tangents there.
    std::vector<std::uint32_t> mirroredCopy(n, UINT32_MAX);
    for (std::size_t i = 0; i < n; ++i)
        if (acc[i][0].used && acc[i][1].used) mirroredCopy[i] = duplicateVertex(mesh, std::uint32_t(i));
    for (std::size_t t = 0; t < triangles; ++t) {
        if (handedness[t] != -1) continue;
        for (int c = 0; c < 3; ++c) {
            std::uint32_t& i = mesh.indices[3 * t + c];
            if (mirroredCopy[i] != UINT32_MAX) i = mirroredCopy[i];
        }
    }
    mesh.tangents.assign(mesh.positions.size(), vec4(0.0f));
    auto finish = [&](std::size_t i, const Accumulator& a, float w) {
        const float len = glm::length(a.sum);
        mesh.tangents[i] = vec4(len > 1e-12f ? a.sum / len : anyOrthogonal(mesh.normals[i]), w);
    };
    for (std::size_t i = 0; i < n; ++i) {
        if (mirroredCopy[i] != UINT32_MAX) {
            finish(i, acc[i][0], 1.0f);
            finish(mirroredCopy[i], acc[i][1], -1.0f);
        } else {
            finish(i, acc[i][1].used ? acc[i][1] : acc[i][0], acc[i][1].used ? -1.0f : 1.0f);
        }
    }
}

}  // namespace facet::content
