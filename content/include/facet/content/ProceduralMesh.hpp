#pragma once
// Built-in procedural meshes with analytic normals, tangents and UVs. All are centred on the origin, +Y up.
// Segment counts are clamped to sane minimums (3 around, 2 along) so no call produces a degenerate mesh.
#include <facet/content/MeshData.hpp>

namespace facet::content {

MeshData makeUvSphere(float radius = 1.0f, int segments = 64, int rings = 32);
MeshData makeCube(float halfExtent = 0.5f);
MeshData makePlane(float halfExtent = 0.5f, int subdivisions = 1);  // in XZ, facing +Y
MeshData makeTorus(float majorRadius = 0.7f, float minorRadius = 0.3f, int segments = 64, int sides = 32);
MeshData makeCylinder(float radius = 0.5f, float halfHeight = 0.5f, int segments = 48);  // capped, axis +Y

}  // namespace facet::content
