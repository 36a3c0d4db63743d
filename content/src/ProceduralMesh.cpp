// Procedural meshes. Each generator lays out a (u, v) grid of vertices with analytic positions and normals, then
// derives tangents from the UVs with the shared generator so that every mesh follows one tangent convention.
// Triangles are oriented counter-clockwise around their vertex normals; triangles that collapse at a pole are
// not emitted, so the meshes have no degenerate faces.
#include <algorithm>
#include <cmath>
#include <functional>

#include <facet/content/ProceduralMesh.hpp>

namespace facet::content {
namespace {

struct Surface {
    std::function<vec3(float u, float v)> position;
    std::function<vec3(float u, float v)> normal;
};

// Appends a (cols+1) x (rows+1) vertex grid over u, v in [0, 1] and its triangles to `mesh`.
void appendGrid(MeshData& mesh, const Surface& s, int cols, int rows) {
    const auto base = static_cast<std::uint32_t>(mesh.positions.size());
    for (int r = 0; r <= rows; ++r) {
        for (int c = 0; c <= cols; ++c) {
            const float u = float(c) / float(cols), v = float(r) / float(rows);
            mesh.positions.push_back(s.position(u, v));
            mesh.normals.push_back(glm::normalize(s.normal(u, v)));
            mesh.uvs.emplace_back(u, v);
        }
    }
    const auto stride = static_cast<std::uint32_t>(cols + 1);
    auto emit = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        const vec3 geometric = glm::cross(mesh.positions[b] - mesh.positions[a], mesh.positions[c] - mesh.positions[a]);
        if (glm::dot(geometric, geometric) <= 1e-24f) return;  // collapsed (pole): skip
        const vec3 average = mesh.normals[a] + mesh.normals[b] + mesh.normals[c];
        if (glm::dot(geometric, average) < 0.0f) std::swap(b, c);
        mesh.indices.insert(mesh.indices.end(), {a, b, c});
    };
    for (int r = 0; r < rows; ++r) {
        for (int c = 0; c < cols; ++c) {
            const std::uint32_t a = base + std::uint32_t(r) * stride + std::uint32_t(c);
            const std::uint32_t b = a + stride, d = a + 1, e = b + 1;
            emit(a, b, e);
            emit(a, e, d);
        }
    }
}

void finish(MeshData& mesh) { computeTangents(mesh); }

// (cos, sin) of `turns` full turns, exact at quarter turns, so that seams and poles land on exactly the same
// positions (sin(float(pi)) is 8.7e-8, not 0, which would leave slivers at the poles).
vec2 circle(float turns) {
    turns -= std::floor(turns);
    if (turns == 0.0f) return {1.0f, 0.0f};
    if (turns == 0.25f) return {0.0f, 1.0f};
    if (turns == 0.5f) return {-1.0f, 0.0f};
    if (turns == 0.75f) return {0.0f, -1.0f};
    const double a = double(turns) * 2.0 * 3.14159265358979323846;
    return {float(std::cos(a)), float(std::sin(a))};
}

}  // namespace

MeshData makeUvSphere(float radius, int segments, int rings) {
    segments = std::max(segments, 3);
    rings = std::max(rings, 2);
    MeshData mesh;
    auto dir = [](float u, float v) {
        const vec2 phi = circle(u), theta = circle(v * 0.5f);
        return vec3(theta.y * phi.y, theta.x, theta.y * phi.x);
    };
    appendGrid(mesh, {[&](float u, float v) { return radius * dir(u, v); }, dir}, segments, rings);
    finish(mesh);
    return mesh;
}

MeshData makeTorus(float majorRadius, float minorRadius, int segments, int sides) {
    segments = std::max(segments, 3);
    sides = std::max(sides, 3);
    MeshData mesh;
    auto normal = [](float u, float v) {
        const vec2 phi = circle(u), theta = circle(v);
        return vec3(theta.x * phi.y, theta.y, theta.x * phi.x);
    };
    auto position = [&](float u, float v) {
        const vec2 phi = circle(u);
        return majorRadius * vec3(phi.y, 0.0f, phi.x) + minorRadius * normal(u, v);
    };
    appendGrid(mesh, {position, normal}, segments, sides);
    finish(mesh);
    return mesh;
}

MeshData makePlane(float halfExtent, int subdivisions) {
    subdivisions = std::max(subdivisions, 1);
    MeshData mesh;
    appendGrid(mesh,
               {[&](float u, float v) { return vec3((u * 2.0f - 1.0f) * halfExtent, 0.0f, (v * 2.0f - 1.0f) * halfExtent); },
                [](float, float) { return vec3(0.0f, 1.0f, 0.0f); }},
               subdivisions, subdivisions);
    finish(mesh);
    return mesh;
}

MeshData makeCube(float h) {
    MeshData mesh;
    // Each face: normal n, and axes a (u direction) and b (v direction) spanning it.
    const vec3 faces[6][3] = {
        {{1, 0, 0}, {0, 0, -1}, {0, -1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, -1, 0}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, 1}},   {{0, -1, 0}, {1, 0, 0}, {0, 0, -1}},
        {{0, 0, 1}, {1, 0, 0}, {0, -1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, -1, 0}},
    };
    for (const auto& f : faces) {
        const vec3 n = f[0], a = f[1], b = f[2];
        appendGrid(mesh,
                   {[=](float u, float v) { return h * (n + (u * 2.0f - 1.0f) * a + (v * 2.0f - 1.0f) * b); },
                    [=](float, float) { return n; }},
                   1, 1);
    }
    finish(mesh);
    return mesh;
}

MeshData makeCylinder(float radius, float halfHeight, int segments) {
    segments = std::max(segments, 3);
    MeshData mesh;
    auto around = [](float u) {
        const vec2 phi = circle(u);
        return vec3(phi.y, 0.0f, phi.x);
    };
    appendGrid(mesh,
               {[&](float u, float v) { return radius * around(u) + vec3(0.0f, halfHeight * (1.0f - 2.0f * v), 0.0f); },
                [&](float u, float) { return around(u); }},
               segments, 1);
    for (float side : {1.0f, -1.0f}) {
        // A cap is a disc: a grid whose v runs from the rim (v = 0) to the centre (v = 1), the centre row skipped
        // as a collapsed strip. Its UVs are the grid's; tangents follow from them like everywhere else.
        appendGrid(mesh,
                   {[&, side](float u, float v) {
                        // Same expression as the side's rim, so rim vertices coincide bit for bit (welding by exact
                        // position then closes the mesh); appendGrid orients each cap's triangles by its normal.
                        return radius * (1.0f - v) * around(u) + vec3(0.0f, side * halfHeight, 0.0f);
                    },
                    [side](float, float) { return vec3(0.0f, side, 0.0f); }},
                   segments, 1);
    }
    finish(mesh);
    return mesh;
}

}  // namespace facet::content
