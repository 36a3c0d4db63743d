#include <unordered_map>

#include <facet/ecs/Components.hpp>
#include <facet/ecs/Hierarchy.hpp>
#include <facet/ecs/Prefab.hpp>

namespace facet::ecs {

bool copiedByInstancing(ComponentId id) {
    if (id == componentId<Hierarchy>() || id == componentId<WorldTransform>()) return false;
    const ComponentType& type = componentType(id);
    return type.copy && type.construct;
}

void copyComponents(const Registry& from, Entity src, Registry& to, Entity dst) {
    for (ComponentId id : from.componentsOf(src)) {
        if (!copiedByInstancing(id)) continue;
        const ComponentType& type = componentType(id);
        void* value = to.emplaceRaw(dst, id);  // may move rows (of `from` too, when it is `to`): fetch the source after
        type.destroy(value);
        type.copy(value, from.getRaw(src, id));
        to.markChanged(dst, id);
    }
}

Entity instantiate(Registry& r, Entity root, Entity parent) {
    if (!r.valid(root)) return kNullEntity;
    std::vector<Entity> sources;
    forEachInSubtree(r, root, [&](Entity e) { sources.push_back(e); });  // parents before children
    std::unordered_map<std::uint64_t, Entity> copyOf;
    for (Entity src : sources) {
        const Entity copy = r.create();
        copyOf[src.packed()] = copy;
        copyComponents(r, src, r, copy);
    }
    for (Entity src : sources) {
        const Entity p = src == root ? parent : copyOf.at(parentOf(r, src).packed());
        if (!p.isNull()) setParent(r, copyOf.at(src.packed()), p);
    }
    return copyOf.at(root.packed());
}

}  // namespace facet::ecs
