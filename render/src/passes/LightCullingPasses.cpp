#include "LightCullingPasses.hpp"

namespace facet::render {

void declareLightCulling(graph::FrameGraph& graph, Frame& frame, clusters::ClusterCulling& clusters) {
    graph.addPass("light culling",
                  [&](graph::PassBuilder& b) {
                      LightLists lists;
                      lists.froxels = b.write(graph.importBuffer("froxel light lists", clusters.froxelLists()));
                      graph.blackboard().put(lists);
                  },
                  [&frame, &clusters](const graph::PassResources&) -> core::Expected<void> {
                      if (auto r = clusters.cull(frame.ctx.shaders); !r) return r;
                      clusters.bind();
                      return {};
                  });
}

void declareSurfaceCulling(graph::FrameGraph& graph, Frame& frame, clusters::ClusterCulling& clusters) {
    graph.addPass("surface light culling",
                  [&](graph::PassBuilder& b) {
                      b.read(graph.blackboard().get<SceneTargets>().depth);
                      LightLists lists = graph.blackboard().get<LightLists>();
                      b.read(lists.froxels);
                      lists.surfaces = b.write(graph.importBuffer("surface light lists", clusters.surfaceListBuffer()));
                      graph.blackboard().put(lists);
                  },
                  [&frame, &clusters](const graph::PassResources&) -> core::Expected<void> {
                      if (auto r = clusters.cullSurfaces(frame.ctx.shaders, frame.ctx.targets.depth); !r) return r;
                      clusters.bind();
                      return {};
                  });
}

}  // namespace facet::render
