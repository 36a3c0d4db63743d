// Hierarchy bookkeeping and world-transform propagation.
// Propagation memoises each entity's world matrix in a per-call array indexed by entity slot, with a
// "visiting" mark that detects cycles left by bad data (setParent itself never creates one).
#include <limits>
#include <string>

#include <facet/core/Log.hpp>
#include <facet/ecs/Hierarchy.hpp>

namespace facet::ecs {

Entity parentOf(const Registry& registry, Entity e) {
    const Parent* p = registry.tryGet<Parent>(e);
    return p && registry.valid(p->entity) ? p->entity : kNullEntity;
}

bool setParent(Registry& registry, Entity child, Entity parent) {
    if (!registry.valid(child)) return false;
    if (parent.isNull()) {
        registry.remove<Parent>(child);
        return true;
    }
    if (!registry.valid(parent)) return false;
    for (Entity a = parent; !a.isNull(); a = parentOf(registry, a))
        if (a == child) return false;
    registry.emplace<Parent>(child, Parent{parent});
    return true;
}

std::vector<Entity> childrenOf(const Registry& registry, Entity e) {
    std::vector<Entity> out;
    registry.each<Parent>([&](Entity child, const Parent& p) {
        if (p.entity == e) out.push_back(child);
    });
    return out;
}

void destroyRecursive(Registry& registry, Entity e) {
    if (!registry.valid(e)) return;
    for (Entity child : childrenOf(registry, e)) destroyRecursive(registry, child);
    registry.destroy(e);
}

mat4 localMatrix(const Transform& t) {
    mat4 m = glm::mat4_cast(glm::normalize(t.rotation));
    m[0] *= t.scale.x;
    m[1] *= t.scale.y;
    m[2] *= t.scale.z;
    m[3] = vec4(t.translation, 1.0f);
    return m;
}

namespace {
enum class Mark : std::uint8_t { Unvisited, Visiting, Done };

struct Propagation {
    Registry& registry;
    std::vector<Mark> marks;
    std::vector<mat4> world;
    std::size_t problems = 0;

    const mat4& resolve(Entity e) {
        Mark& mark = marks[e.index];
        if (mark == Mark::Done) return world[e.index];
        if (mark == Mark::Visiting) {  // cycle: cut it here
            ++problems;
            world[e.index] = mat4(1.0f);
            return world[e.index];
        }
        mark = Mark::Visiting;
        mat4 local(1.0f);
        if (const Transform* t = registry.tryGet<Transform>(e)) {
            if (isFinite(t->translation) && isFinite(t->rotation) && isFinite(t->scale)) {
                local = localMatrix(*t);
            } else {
                // Poison the subtree on purpose: extraction skips non-finite world matrices (with a warning),
                // so a broken transform hides its subtree instead of drawing it somewhere arbitrary.
                local = mat4(std::numeric_limits<float>::quiet_NaN());
                ++problems;
            }
        }
        const Entity parent = parentOf(registry, e);
        const mat4 result = parent.isNull() ? local : resolve(parent) * local;
        world[e.index] = result;
        marks[e.index] = Mark::Done;
        return world[e.index];
    }
};
}  // namespace

std::size_t updateWorldTransforms(Registry& registry) {
    std::uint32_t slots = 0;
    registry.eachEntity([&](Entity e) { slots = std::max(slots, e.index + 1); });
    Propagation prop{registry, std::vector<Mark>(slots, Mark::Unvisited), std::vector<mat4>(slots), 0};
    std::vector<Entity> targets;
    registry.each<Transform>([&](Entity e, Transform&) { targets.push_back(e); });
    for (Entity e : targets) registry.emplace<WorldTransform>(e, WorldTransform{prop.resolve(e)});
    if (prop.problems)
        core::logWarning(std::to_string(prop.problems) +
                         " entities have a cyclic parent chain (cut: treated as a root) or a non-finite transform (not rendered)");
    return targets.size();
}

}  // namespace facet::ecs
