#include <unordered_map>

#include <facet/ecs/Components.hpp>
#include <facet/ecs/Hierarchy.hpp>
#include <facet/ecs/Prefab.hpp>

namespace facet::ecs {

Entity instantiate(Registry& r, Entity root, Entity parent) {
    if (!r.valid(root)) return kNullEntity;
    std::vector<Entity> sources;
    forEachInSubtree(r, root, [&](Entity e) { sources.push_back(e); });  // parents before children
    const ComponentId hierarchy = componentId<Hierarchy>(), world = componentId<WorldTransform>();
    std::unordered_map<std::uint64_t, Entity> copyOf;
    for (Entity src : sources) {
        const Entity copy = r.create();
        copyOf[src.packed()] = copy;
        for (ComponentId id : r.componentsOf(src)) {
            const ComponentType& type = componentType(id);
            if (id == hierarchy || id == world || !type.copy || !type.construct) continue;
            void* dst = r.emplaceRaw(copy, id);  // may move rows: fetch the source only afterwards
            const void* value = r.getRaw(src, id);
            type.destroy(dst);
            type.copy(dst, value);
            r.markChanged(copy, id);
        }
    }
    for (Entity src : sources) {
        const Entity p = src == root ? parent : copyOf.at(parentOf(r, src).packed());
        if (!p.isNull()) setParent(r, copyOf.at(src.packed()), p);
    }
    return copyOf.at(root.packed());
}

}  // namespace facet::ecs
