#pragma once
// Fixed-step pose interpolation for entities with ecs::InterpolateTransform (Fiedler, "Fix Your Timestep!",
// the final section: render the state blended between the previous and the current step by the accumulator's
// remainder alpha). The engine calls these around its fixed steps:
//
//   restoreSteppedPoses   before the steps: Transform gets back the last stepped pose (undoing last frame's blend)
//   recordPoseBeforeStep  before each step: previous = Transform
//   showBlendedPoses      after the steps: current = Transform, Transform = blend(previous, current, alpha)
//
// Positions and scales are blended linearly, rotations by slerp on the shorter arc. Each write goes through
// markChanged<Transform>, so world transforms follow, children included.
#include <facet/ecs/Registry.hpp>

namespace facet::runtime {

void restoreSteppedPoses(ecs::Registry& registry);
void recordPoseBeforeStep(ecs::Registry& registry);
void showBlendedPoses(ecs::Registry& registry, float alpha);

}  // namespace facet::runtime
