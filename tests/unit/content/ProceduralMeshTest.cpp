#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>

#include <facet/content/ProceduralMesh.hpp>

using namespace facet;
using content::MeshData;

namespace {

struct NamedMesh {
    std::string name;
    MeshData mesh;
    double volume;  // analytic enclosed volume (closed meshes); 0 for open ones
    double tolerance;
};

std::vector<NamedMesh> allMeshes() {
    return {
        {"sphere", content::makeUvSphere(1.0f, 64, 32), 4.0 / 3.0 * M_PI, 0.01},
        {"cube", content::makeCube(0.5f), 1.0, 1e-6},
        {"torus", content::makeTorus(0.7f, 0.3f, 64, 32), 2.0 * M_PI * M_PI * 0.7 * 0.3 * 0.3, 0.01},
        {"cylinder", content::makeCylinder(0.5f, 0.5f, 48), M_PI * 0.25 * 1.0, 0.01},
        {"plane", content::makePlane(0.5f, 4), 0.0, 0.0},
    };
}

// Signed volume by the divergence theorem: positive when triangles wind counter-clockwise seen from outside.
double signedVolume(const MeshData& m) {
    double v = 0.0;
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        const glm::dvec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
        v += glm::dot(a, glm::cross(b, c)) / 6.0;
    }
    return v;
}

}  // namespace

TEST(ProceduralMeshTest, EveryMeshIsValidWithUnitOrthogonalFrames) {
    for (const auto& [name, m, volume, tol] : allMeshes()) {
        SCOPED_TRACE(name);
        ASSERT_TRUE(content::validateMesh(m, name));
        ASSERT_EQ(m.tangents.size(), m.vertexCount());
        ASSERT_EQ(m.uvs.size(), m.vertexCount());
        for (std::size_t i = 0; i < m.vertexCount(); ++i) {
            ASSERT_NEAR(glm::length(m.normals[i]), 1.0f, 1e-4f);
            ASSERT_NEAR(glm::length(vec3(m.tangents[i])), 1.0f, 1e-4f);
            ASSERT_NEAR(glm::dot(m.normals[i], vec3(m.tangents[i])), 0.0f, 1e-4f);
            ASSERT_TRUE(m.tangents[i].w == 1.0f || m.tangents[i].w == -1.0f);
        }
    }
}

TEST(ProceduralMeshTest, NoDegenerateTrianglesAndFacesWindOutwards) {
    for (const auto& [name, m, volume, tol] : allMeshes()) {
        SCOPED_TRACE(name);
        for (std::size_t t = 0; t < m.indices.size(); t += 3) {
            const vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
            const vec3 g = glm::cross(b - a, c - a);
            ASSERT_GT(glm::length(g), 1e-9f) << "degenerate triangle " << t / 3;
            const vec3 avg = m.normals[m.indices[t]] + m.normals[m.indices[t + 1]] + m.normals[m.indices[t + 2]];
            ASSERT_GT(glm::dot(g, avg), 0.0f) << "triangle " << t / 3 << " winds against its normals";
        }
    }
}

TEST(ProceduralMeshTest, ClosedMeshesEncloseTheirAnalyticVolume) {
    for (const auto& [name, m, volume, tol] : allMeshes()) {
        if (volume == 0.0) continue;
        SCOPED_TRACE(name);
        EXPECT_NEAR(signedVolume(m), volume, volume * tol);
    }
}

TEST(ProceduralMeshTest, ClosedMeshesAreWatertightOncePositionsAreWelded) {
    for (const auto& [name, m, volume, tol] : allMeshes()) {
        SCOPED_TRACE(name);
        // Weld by quantised position, then every undirected edge must be shared by exactly two triangles
        // (the plane, being open, has boundary edges used once).
        std::map<std::tuple<long, long, long>, std::uint32_t> weld;
        std::vector<std::uint32_t> id(m.vertexCount());
        for (std::size_t i = 0; i < m.vertexCount(); ++i) {
            const vec3 p = m.positions[i] * 1e5f;
            id[i] = weld.try_emplace({std::lround(p.x), std::lround(p.y), std::lround(p.z)}, std::uint32_t(weld.size()))
                        .first->second;
        }
        std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
        for (std::size_t t = 0; t < m.indices.size(); t += 3)
            for (int k = 0; k < 3; ++k) {
                std::uint32_t a = id[m.indices[t + k]], b = id[m.indices[t + (k + 1) % 3]];
                ++edges[{std::min(a, b), std::max(a, b)}];
            }
        int boundary = 0, nonManifold = 0;
        for (const auto& [e, count] : edges) {
            if (count == 1) ++boundary;
            if (count > 2) ++nonManifold;
        }
        EXPECT_EQ(nonManifold, 0);
        if (volume > 0.0) {
            EXPECT_EQ(boundary, 0);
        } else {
            EXPECT_EQ(boundary, 16);  // 4x4 plane: 4 edges per side
        }
    }
}

TEST(ProceduralMeshTest, TangentsFollowIncreasingU) {
    // Per triangle, dP/du (from the UV parameterisation) must point along the interpolated tangent.
    for (const auto& [name, m, volume, tol] : allMeshes()) {
        SCOPED_TRACE(name);
        int against = 0, total = 0;
        for (std::size_t t = 0; t < m.indices.size(); t += 3) {
            const std::uint32_t i0 = m.indices[t], i1 = m.indices[t + 1], i2 = m.indices[t + 2];
            const vec3 e1 = m.positions[i1] - m.positions[i0], e2 = m.positions[i2] - m.positions[i0];
            const vec2 d1 = m.uvs[i1] - m.uvs[i0], d2 = m.uvs[i2] - m.uvs[i0];
            const float det = d1.x * d2.y - d2.x * d1.y;
            if (std::abs(det) < 1e-12f) continue;
            const vec3 dPdu = (e1 * d2.y - e2 * d1.y) / det;
            const vec3 t3 = vec3(m.tangents[i0] + m.tangents[i1] + m.tangents[i2]);
            ++total;
            if (glm::dot(dPdu, t3) <= 0.0f) ++against;
        }
        EXPECT_GT(total, 0);
        EXPECT_EQ(against, 0);
    }
}

TEST(ProceduralMeshTest, SegmentCountsAreClampedToNonDegenerateMinimums) {
    const MeshData s = content::makeUvSphere(1.0f, 0, -5);
    ASSERT_TRUE(content::validateMesh(s, "tiny sphere"));
    EXPECT_GT(signedVolume(s), 0.0);
    const MeshData c = content::makeCylinder(1.0f, 1.0f, 1);
    ASSERT_TRUE(content::validateMesh(c, "tiny cylinder"));
}

TEST(MeshDataTest, ValidateNamesTheBrokenArray) {
    MeshData m = content::makeCube();
    m.indices[7] = 9999;
    auto r = content::validateMesh(m, "cube.obj");
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().file, "cube.obj");
    EXPECT_EQ(r.error().field, "indices/7");
    m = content::makeCube();
    m.normals.pop_back();
    EXPECT_EQ(content::validateMesh(m, "x").error().field, "normals");
    m = content::makeCube();
    m.positions[3].y = NAN;
    EXPECT_EQ(content::validateMesh(m, "x").error().field, "positions/3");
    m = content::makeCube();
    m.indices.pop_back();
    EXPECT_EQ(content::validateMesh(m, "x").error().field, "indices");
}

TEST(MeshDataTest, GeneratedNormalsWeighFacesByAreaAndAngle) {
    // A cube corner at the origin with its three unit faces: the x = 0 face as one triangle at the corner, the
    // y = 0 and z = 0 faces as two triangles each meeting there. Area weighting alone would favour the split
    // faces 2:1; weighting by the corner angle as well (90 degrees, or 45 + 45) makes the normal the diagonal.
    MeshData m;
    m.positions = {vec3(0), vec3(0, 1, 0), vec3(0, 0, 1),                  // x = 0 face: one triangle
                   vec3(1, 0, 0), vec3(1, 0, 1),                             // y = 0 face: fan of two
                   vec3(1, 1, 0)};                                           // z = 0 face: fan of two
    m.indices = {0, 2, 1,  0, 3, 4, 0, 4, 2,  0, 1, 5, 0, 5, 3};
    content::computeNormals(m);
    const vec3 expected = -glm::normalize(vec3(1.0f));  // outward from the cube, which lies in +x +y +z
    EXPECT_GT(glm::dot(m.normals[0], expected), 0.99999f) << m.normals[0].x << " " << m.normals[0].y << " " << m.normals[0].z;
}
