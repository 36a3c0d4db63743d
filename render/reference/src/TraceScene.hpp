#pragma once
// The render world's meshes as Embree scenes for the reference tracer: every draw's triangles in render space
// (one geometry per draw, so a hit names its draw), a second scene of the shadow casters only (opaque materials
// of draws with castsShadows, as the stencil shadows treat them), and what shading needs at a hit: the
// interpolated normal and UVs, the material and its textures. The SDF trees are traced beside them (SdfField)
// and the nearer surface wins.
#include <cstdint>
#include <vector>

#include <embree3/rtcore.h>
#include <glm/glm.hpp>

#include <facet/content/AssetCache.hpp>
#include <facet/render/RenderWorld.hpp>

#include "SdfField.hpp"

namespace facet::reference {

using glm::dvec2;
using glm::dvec3;

struct SurfaceHit {
    double distance = 0.0;
    dvec3 position{0.0};
    dvec3 geometricNormal{0.0, 0.0, 1.0};  // unit, on the side the ray came from
    dvec3 shadingNormal{0.0, 0.0, 1.0};    // unit, interpolated, on the same side as geometricNormal
    // Where shadow rays start: on a smooth mesh the hit lifted towards the surface its vertex normals describe
    // (Hanika 2021, "Hacking the shadow terminator": the hit projected onto each vertex's tangent plane, mixed
    // by the barycentrics, kept when it lies above the facet), so that a shading normal facing a light is not
    // shadowed by the neighbouring facets of the same smooth surface; elsewhere the hit itself.
    dvec3 shadingPoint{0.0};
    bool frontFace = true;
    double extent = 0.0;  // size of the hit triangle, for offsetting rays that leave it
    const render::RenderMaterial* material = nullptr;  // a mesh's; null on an SDF surface (sdfMaterial holds it)
    render::RenderMaterial sdfMaterial;
    const render::RenderMaterial& surfaceMaterial() const { return material ? *material : sdfMaterial; }
    dvec2 uv{0.0}, uv1{0.0};
    // Interpolated render-space tangent (xyz, not normalised) and bitangent sign (w, with the transform's
    // determinant folded in); w = 0 when the mesh has no tangents.
    glm::dvec4 tangent{0.0};
    std::uint64_t entity = 0;  // the drawn entity or SDF root's (ecs::Entity::packed; 0: none recorded)
};

class TraceScene {
public:
    TraceScene(const render::RenderWorld& world, const content::AssetCache& assets);
    ~TraceScene();
    TraceScene(const TraceScene&) = delete;
    TraceScene& operator=(const TraceScene&) = delete;

    // Nearest surface along the ray within (0, maxDistance], or false.
    bool intersect(const dvec3& origin, const dvec3& direction, double maxDistance, SurfaceHit& hit) const;
    // Whether a shadow caster lies between origin and origin + direction * maxDistance.
    bool occluded(const dvec3& origin, const dvec3& direction, double maxDistance) const;
    std::size_t triangleCount() const { return triangles_; }
    std::size_t sdfRootCount() const { return sdf_.rootCount(); }

private:
    struct Geometry {
        std::vector<float> positions;  // xyz per vertex, render space, one float of padding at the end (Embree)
        std::vector<std::uint32_t> indices;
        std::vector<glm::vec3> normals;  // render space, unit; empty: use the geometric normal
        std::vector<glm::vec4> tangents;  // render space (model's 3x3), w: handedness times the determinant's sign
        std::vector<glm::vec2> uvs, uvs1;
        const render::RenderMaterial* material = nullptr;
        bool mirrored = false;
        std::uint64_t entity = 0;
    };
    void attach(RTCScene scene, const Geometry& g, unsigned id) const;
    RTCDevice device_ = nullptr;
    RTCScene scene_ = nullptr, casters_ = nullptr;
    std::vector<Geometry> geometries_;
    std::size_t triangles_ = 0;
    SdfField sdf_;
    std::vector<std::uint64_t> sdfRootEntities_;
};

}  // namespace facet::reference
