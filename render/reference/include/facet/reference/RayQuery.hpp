#pragma once
// The first entity a ray meets in a render world, found by the reference tracer's intersection (Embree over the
// draws' triangles, the sphere tracer over the compiled SDF trees): exactly the surfaces the frame shows, meshes
// and SDF shapes alike. The editor picks with it; building it costs one BVH build over the world's triangles.
#include <cstdint>
#include <memory>
#include <optional>

#include <glm/glm.hpp>

#include <facet/content/AssetCache.hpp>
#include <facet/render/RenderWorld.hpp>

namespace facet::reference {

class TraceScene;

struct RayHit {
    std::uint64_t entity = 0;  // ecs::Entity::packed of the drawn entity or the SDF root; 0: none recorded
    double distance = 0.0;     // metres along the (unit) direction
};

class RayQuery {
public:
    RayQuery(const render::RenderWorld& world, const content::AssetCache& assets);
    ~RayQuery();
    RayQuery(const RayQuery&) = delete;
    RayQuery& operator=(const RayQuery&) = delete;
    // Origin in render space (world minus RenderWorld::origin); direction unit.
    std::optional<RayHit> cast(const glm::dvec3& origin, const glm::dvec3& direction) const;

private:
    std::unique_ptr<TraceScene> scene_;
};

}  // namespace facet::reference
