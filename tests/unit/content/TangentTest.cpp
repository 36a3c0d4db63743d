// Tangent frames: glTF handedness, mirrored-UV seams split, degenerate and missing UVs.
#include <gtest/gtest.h>

#include <facet/content/MeshData.hpp>
#include <facet/content/ProceduralMesh.hpp>

using namespace facet;
using content::MeshData;

namespace {

// A strip of two unit quads in the z = 0 plane facing +z. The left quad maps U left to right; the right quad is
// its mirror image in UV (U runs back from 1 to 0), the way artists mirror half a character onto one texture.
MeshData mirroredStrip() {
    MeshData m;
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 3; ++x) {
            m.positions.emplace_back(float(x), float(y), 0.0f);
            m.normals.emplace_back(0.0f, 0.0f, 1.0f);
            m.uvs.emplace_back(x <= 1 ? float(x) : 2.0f - float(x), 1.0f - float(y));  // V down the image
        }
    for (std::uint32_t x = 0; x < 2; ++x) {
        const std::uint32_t a = x, b = x + 1, c = x + 4, d = x + 3;  // counter-clockwise seen from +z
        m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
    }
    return m;
}

struct Frame {
    vec3 dPdu, dPdv;
};
Frame triangleFrame(const MeshData& m, std::size_t t) {
    const std::uint32_t i0 = m.indices[t], i1 = m.indices[t + 1], i2 = m.indices[t + 2];
    const vec3 e1 = m.positions[i1] - m.positions[i0], e2 = m.positions[i2] - m.positions[i0];
    const vec2 d1 = m.uvs[i1] - m.uvs[i0], d2 = m.uvs[i2] - m.uvs[i0];
    const float det = d1.x * d2.y - d2.x * d1.y;
    return {(e1 * d2.y - e2 * d1.y) / det, (e2 * d1.x - e1 * d2.x) / det};
}

// Every corner's frame must agree with its triangle's UV derivatives: T along dP/du and the bitangent
// cross(N, T) * w along -dP/dv (up the image), or a normal map shades the wrong way round.
void expectFramesFollowUvs(const MeshData& m) {
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        const Frame f = triangleFrame(m, t);
        for (int c = 0; c < 3; ++c) {
            const std::uint32_t i = m.indices[t + c];
            const vec3 T(m.tangents[i]);
            const vec3 B = glm::cross(m.normals[i], T) * m.tangents[i].w;
            EXPECT_GT(glm::dot(T, glm::normalize(f.dPdu)), 0.999f) << "triangle " << t / 3 << " corner " << c;
            EXPECT_GT(glm::dot(B, -glm::normalize(f.dPdv)), 0.999f) << "triangle " << t / 3 << " corner " << c;
        }
    }
}

}  // namespace

TEST(TangentTest, UnmirroredGltfQuadIsRightHanded) {
    MeshData m = mirroredStrip();
    m.indices.resize(6);  // left quad only
    content::computeTangents(m);
    for (std::uint32_t i : m.indices) {
        EXPECT_EQ(m.tangents[i], vec4(1.0f, 0.0f, 0.0f, 1.0f));  // T = +x, B = cross(+z, +x) = +y = up the image
    }
    expectFramesFollowUvs(m);
}

TEST(TangentTest, MirrorSeamVerticesAreSplitAndBothHalvesShadeCorrectly) {
    MeshData m = mirroredStrip();
    content::computeTangents(m);
    ASSERT_TRUE(content::validateMesh(m, "strip"));
    EXPECT_EQ(m.vertexCount(), 8u);  // the two seam vertices (x = 1) are duplicated, one per handedness
    expectFramesFollowUvs(m);
    // A texel that tilts the normal up the image must tilt it towards +y on both halves: the mirror flips U, not V.
    const vec3 texel = glm::normalize(vec3(0.0f, 0.5f, 1.0f));
    for (std::uint32_t i : m.indices) {
        const vec3 T(m.tangents[i]), N = m.normals[i], B = glm::cross(N, T) * m.tangents[i].w;
        EXPECT_GT((T * texel.x + B * texel.y + N * texel.z).y, 0.4f);
    }
    // The right half's tangents point along -x (U decreases to the right) with w = -1.
    for (std::size_t t = 6; t < 12; ++t) EXPECT_EQ(m.tangents[m.indices[t]], vec4(-1.0f, 0.0f, 0.0f, -1.0f));
}

TEST(TangentTest, SplittingCopiesEveryAttributeIncludingSecondUvSet) {
    MeshData m = mirroredStrip();
    for (std::size_t i = 0; i < m.vertexCount(); ++i) m.uvs1.emplace_back(float(i), 0.5f);
    content::computeTangents(m);
    ASSERT_TRUE(content::validateMesh(m, "strip"));
    for (std::size_t i = 6; i < m.vertexCount(); ++i) {
        const std::size_t original = std::size_t(m.uvs1[i].x);
        EXPECT_EQ(m.positions[i], m.positions[original]);
        EXPECT_EQ(m.normals[i], m.normals[original]);
        EXPECT_EQ(m.uvs[i], m.uvs[original]);
    }
}

TEST(TangentTest, DegenerateUvTrianglesTakeTheirNeighboursTangents) {
    MeshData m = mirroredStrip();
    m.indices.resize(6);
    // A third triangle whose corners all map to one texel: no parameterisation of its own.
    m.positions.emplace_back(0.5f, 2.0f, 0.0f);
    m.normals.emplace_back(0.0f, 0.0f, 1.0f);
    m.uvs.emplace_back(0.25f, 0.25f);
    m.uvs[3] = m.uvs[4] = vec2(0.25f, 0.25f);
    m.indices.insert(m.indices.end(), {3, 4, 6});
    content::computeTangents(m);
    for (const vec4& t : m.tangents) {
        EXPECT_TRUE(isFinite(vec3(t)));
        EXPECT_NEAR(glm::length(vec3(t)), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(vec3(t), vec3(0, 0, 1)), 0.0f, 1e-5f);
    }
    EXPECT_EQ(m.tangents[0], vec4(1.0f, 0.0f, 0.0f, 1.0f));
}

TEST(TangentTest, MeshesWithoutUvsGetOrthonormalFrames) {
    MeshData m = content::makeUvSphere(1.0f, 16, 8);
    m.uvs.clear();
    content::computeTangents(m);
    ASSERT_EQ(m.tangents.size(), m.vertexCount());
    for (std::size_t i = 0; i < m.vertexCount(); ++i) {
        EXPECT_NEAR(glm::length(vec3(m.tangents[i])), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(vec3(m.tangents[i]), m.normals[i]), 0.0f, 1e-5f);
    }
}

TEST(TangentTest, ProceduralMeshesFollowTheirUvs) {
    for (const MeshData& m : {content::makePlane(2.0f, 3), content::makeCube(1.0f)}) {
        SCOPED_TRACE(m.vertexCount());
        expectFramesFollowUvs(m);
    }
}
