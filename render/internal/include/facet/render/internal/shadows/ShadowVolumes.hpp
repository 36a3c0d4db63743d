#pragma once
// Stencil shadow volumes, the CPU half: per caster mesh the data that silhouette extraction needs, and the
// extraction itself, which turns (caster, light) into the triangles of a closed volume whose inside is the
// region the caster shadows.
//
// The volume is the sum of one closed volume per triangle t with an orientation o_t: o_t = +1 when t faces
// the light, o_t = -1 (t flipped to face the light) when it faces away. Closed meshes with the light outside
// them count only the triangles facing away (o_t = 0 for those facing the light): the volume starts at the
// solid's far side, which lets it leave out the solid's terminator triangles (those facing away by less than
// their vertex normals lean, so that smooth shading still lights them): the silhouette moves past them and they
// are not shadowed black by the solid they belong to (the stencil terminator artefact). Meshes that are not closed count both sides, so a single-sided
// plane or a box missing a face still blocks light from both sides. Each triangle's volume is
// its light cap (t), its dark cap (t projected to infinity from the light, w = 0) and three side quads. Side
// quads of two triangles sharing an edge cancel exactly when o_u = o_t, so per edge only |o_t - o_u| quads are
// emitted: silhouette edges for closed meshes, silhouettes and boundary edges (and both-sided folds twice) for
// open ones. The stencil count at a point is then the number of triangles between it and the light (for closed
// meshes: the number of times the segment enters the solid), which is exact for open and non-manifold meshes
// too, the case in which silhouette-only volumes leak.
//
// Triangles are emitted wound counter-clockwise seen from outside the volume, as homogeneous render-space
// vertices, so that the GPU only multiplies by the view-projection matrix. Caps are needed for z-fail only.
#include <array>
#include <cstdint>
#include <vector>

#include <facet/content/MeshData.hpp>
#include <facet/content/MeshTopology.hpp>
#include <facet/core/Math.hpp>
#include <facet/render/RenderWorld.hpp>

namespace facet::render::shadows {

struct CasterMesh {
    std::vector<vec3> positions;                          // welded vertices, object space
    std::vector<std::array<std::uint32_t, 3>> triangles;  // welded indices, counter-clockwise front faces
    // Per triangle its plane (n, d), n the unit normal of (b - a) x (c - a), d = -n.a, 0 if degenerate, as
    // structure of arrays for the vectorised facing loop.
    std::vector<float> planeX, planeY, planeZ, planeD;
    // Per triangle, the squared sine of the largest angle between its face normal and its vertex normals (the
    // sine at most 0.5), and its centroid: how far behind its plane a light may be while smooth shading still
    // lights it. Empty without normals.
    std::vector<float> terminatorSine2, centroidX, centroidY, centroidZ;
    // Each edge once, in the winding of `front`; `back` is the triangle across it, or triangles.size() (a slot
    // whose orientation is always 0) for boundary edges. Extraction walks this list, not the triangles.
    struct Edge {
        std::uint32_t a, b, front, back;
    };
    std::vector<Edge> edges;
    bool closed = false;       // watertight: only the triangles facing away from the light bound the volume
    vec3 center{0.0f};         // object-space bounding sphere
    float radius = 0.0f;
    std::size_t boundaryEdges = 0;
    std::size_t nonManifoldEdges = 0;
};

CasterMesh buildCasterMesh(const content::MeshData& mesh, const content::MeshTopology& topology);

// A light as a homogeneous point: (position, 1) for point and spot lights, (-direction of travel, 0) for
// directional ones (the point at infinity the light comes from). Render space.
vec4 homogeneousLight(const RenderLight& light);

// Per caster and frame: its vertices in render space, shared by every light that it shadows.
struct PlacedCaster {
    const CasterMesh* mesh = nullptr;
    mat4 inverseModel{1.0f};
    bool mirrored = false;           // det < 0: emitted triangles are re-wound
    std::vector<vec3> renderPositions;
    vec3 center{0.0f};               // render-space bounding sphere
    float radius = 0.0f;
};
void placeCaster(const CasterMesh& mesh, const mat4& model, bool mirrored, PlacedCaster& out);

struct VolumeCounts {
    std::size_t sideTriangles = 0;
    std::size_t capTriangles = 0;
};

// Appends the caster's shadow volume for `light` (homogeneous, render space): side quads to `sides`, and when
// `caps` is not null (z-fail) the light and dark caps to it (3 vertices per triangle). Caps go apart because
// only they are depth-offset when drawn (a light cap lies exactly on its triangle). Without `caps` (z-pass) a
// truncated volume's finite dark cap still goes to `sides`, closing it. `extrusion` > 0 extrudes point-light
// vertices to that distance from the light instead of to infinity (see extrusionDistance); `orientation` is
// scratch space.
VolumeCounts appendShadowVolume(const PlacedCaster& caster, const vec4& light, std::vector<vec4>& sides,
                                std::vector<vec4>* caps, std::vector<std::int8_t>& orientation, float extrusion = 0.0f);

// How far a point light of range `range` must extrude a caster with bounding sphere (center, radius) so that its
// truncated volume still holds every shadowed point the light reaches: the far cap's triangles are chords of a
// sphere of that radius about the light, each within the caster's angular radius asin(r / d) seen from the
// light, so their nearest points are at least D cos(asin(r / d)) away; D = range d / sqrt(d^2 - r^2) puts them
// beyond the range (1% margin), and D >= d + r keeps every vertex extruding away from the light. 0 (extrude to
// infinity) for unlimited and directional lights and lights inside the bounds. Truncating saves the stencil
// fill of volumes running off to the horizon, where the light contributes nothing.
float extrusionDistance(const RenderLight& light, const vec3& center, float radius);

}  // namespace facet::render::shadows
