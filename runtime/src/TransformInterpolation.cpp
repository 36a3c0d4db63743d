#include <algorithm>

#include <facet/ecs/Components.hpp>

#include "TransformInterpolation.hpp"

namespace facet::runtime {
namespace {

ecs::Transform blend(const ecs::Transform& a, const ecs::Transform& b, float t) {
    ecs::Transform out;
    out.translation = glm::mix(a.translation, b.translation, t);
    out.scale = glm::mix(a.scale, b.scale, t);
    out.rotation = glm::slerp(a.rotation, glm::dot(a.rotation, b.rotation) < 0.0f ? -b.rotation : b.rotation, t);
    return out;
}

}  // namespace

void restoreSteppedPoses(ecs::Registry& r) {
    std::vector<ecs::Entity> touched;
    r.each<ecs::InterpolateTransform, ecs::Transform>([&](ecs::Entity e, ecs::InterpolateTransform& i, ecs::Transform& t) {
        if (!i.primed) {
            i.previous = i.current = t;
            i.primed = true;
            return;
        }
        if (!i.blended) return;
        i.blended = false;
        if (t == i.shown) {
            t = i.current;
            touched.push_back(e);
        } else {
            // Something else moved the entity since the blend was shown: it goes there, without a blend.
            i.previous = i.current = t;
        }
    });
    for (ecs::Entity e : touched) r.markChanged<ecs::Transform>(e);
}

void recordPoseBeforeStep(ecs::Registry& r) {
    r.each<ecs::InterpolateTransform, ecs::Transform>(
        [](ecs::Entity, ecs::InterpolateTransform& i, const ecs::Transform& t) { i.previous = t; });
}

void showBlendedPoses(ecs::Registry& r, float alpha) {
    alpha = std::clamp(alpha, 0.0f, 1.0f);
    std::vector<ecs::Entity> touched;
    r.each<ecs::InterpolateTransform, ecs::Transform>([&](ecs::Entity e, ecs::InterpolateTransform& i, ecs::Transform& t) {
        i.current = t;
        i.shown = blend(i.previous, i.current, alpha);
        i.blended = true;
        if (!(i.shown == t)) {
            t = i.shown;
            touched.push_back(e);
        }
    });
    for (ecs::Entity e : touched) r.markChanged<ecs::Transform>(e);
}

}  // namespace facet::runtime
