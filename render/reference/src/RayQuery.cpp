#include <limits>

#include <facet/reference/RayQuery.hpp>

#include "TraceScene.hpp"

namespace facet::reference {

RayQuery::RayQuery(const render::RenderWorld& world, const content::AssetCache& assets)
    : scene_(std::make_unique<TraceScene>(world, assets)) {}

RayQuery::~RayQuery() = default;

std::optional<RayHit> RayQuery::cast(const glm::dvec3& origin, const glm::dvec3& direction) const {
    SurfaceHit hit;
    if (!scene_->intersect(origin, direction, std::numeric_limits<double>::max(), hit)) return std::nullopt;
    return RayHit{hit.entity, hit.distance};
}

}  // namespace facet::reference
