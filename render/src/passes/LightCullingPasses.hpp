#pragma once
// The light-culling feature of the clustered paths: froxel lists first (every frame of forward+ and deferred),
// then, when the frame has them, the per-tile surface lists built from the opaque depth. Both put LightLists
// on the blackboard; the lit passes read it.
#include <facet/render/internal/clusters/ClusterCulling.hpp>

#include "Frame.hpp"

namespace facet::render {

void declareLightCulling(graph::FrameGraph& graph, Frame& frame, clusters::ClusterCulling& clusters);
// After the passes whose depth the lists are built from.
void declareSurfaceCulling(graph::FrameGraph& graph, Frame& frame, clusters::ClusterCulling& clusters);

}  // namespace facet::render
