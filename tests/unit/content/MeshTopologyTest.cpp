#include <gtest/gtest.h>

#include <facet/content/AssetCache.hpp>
#include <facet/content/MeshTopology.hpp>
#include <facet/content/ProceduralMesh.hpp>

using namespace facet;
using content::MeshTopology;

TEST(MeshTopologyTest, ClosedProceduralMeshesAreWatertightAfterWelding) {
    for (const auto& [name, mesh] : {std::pair{"sphere", content::makeUvSphere()}, {"cube", content::makeCube()},
                                     {"torus", content::makeTorus()}, {"cylinder", content::makeCylinder()}}) {
        SCOPED_TRACE(name);
        const MeshTopology t = content::computeTopology(mesh);
        EXPECT_TRUE(t.watertight);
        EXPECT_EQ(t.boundaryEdges, 0u);
        EXPECT_EQ(t.nonManifoldEdges, 0u);
        EXPECT_LT(t.weldedVertexCount, mesh.vertexCount()) << "seams are welded";
        for (std::size_t f = 0; f < t.neighbours.size(); ++f)
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t n = t.neighbours[f][std::size_t(k)];
                ASSERT_NE(n, MeshTopology::kNone);
                // Adjacency is symmetric: the neighbour lists this triangle back.
                const auto& back = t.neighbours[n];
                EXPECT_TRUE(back[0] == f || back[1] == f || back[2] == f);
            }
    }
    const MeshTopology cube = content::computeTopology(content::makeCube());
    EXPECT_EQ(cube.weldedVertexCount, 8u);
}

TEST(MeshTopologyTest, OpenMeshesReportTheirBoundary) {
    const MeshTopology plane = content::computeTopology(content::makePlane(0.5f, 3));
    EXPECT_FALSE(plane.watertight);
    EXPECT_EQ(plane.boundaryEdges, 12u);
    content::MeshData cube = content::makeCube();
    cube.indices.resize(cube.indices.size() - 6);  // remove one face
    const MeshTopology open = content::computeTopology(cube);
    EXPECT_FALSE(open.watertight);
    EXPECT_EQ(open.boundaryEdges, 4u);
}

TEST(MeshTopologyTest, DegenerateAndNonManifoldInputAreCountedNotFatal) {
    content::MeshData m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {2, 0, 0}};
    m.normals.assign(m.positions.size(), vec3(0, 0, 1));
    // Three triangles share edge 0-1 (non-manifold); one triangle is degenerate (collinear).
    m.indices = {0, 1, 2, 1, 0, 3, 0, 1, 4, 0, 1, 5};
    const MeshTopology t = content::computeTopology(m);
    EXPECT_EQ(t.degenerateTriangles, 1u);
    EXPECT_EQ(t.nonManifoldEdges, 1u);
    EXPECT_FALSE(t.watertight);
}

TEST(MeshTopologyTest, CachedOncePerAsset) {
    content::AssetCache assets;
    const auto h = *assets.loadMesh("builtin:torus", {});
    const MeshTopology* a = assets.topology(h);
    ASSERT_NE(a, nullptr);
    EXPECT_EQ(a, assets.topology(h));
    EXPECT_TRUE(a->watertight);
    EXPECT_EQ(assets.topology(MeshHandle{}), nullptr);
}
