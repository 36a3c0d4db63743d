// Hierarchy links and incremental transform propagation (see Hierarchy.hpp).
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <facet/core/Log.hpp>
#include <facet/ecs/Hierarchy.hpp>

namespace facet::ecs {
namespace {

struct HierarchyState {
    bool observing = false;
};

void detach(Registry& r, Entity child) {
    Hierarchy& h = r.get<Hierarchy>(child);
    if (r.valid(h.parent)) {
        Hierarchy& p = r.get<Hierarchy>(h.parent);
        if (r.valid(h.prevSibling))
            r.get<Hierarchy>(h.prevSibling).nextSibling = h.nextSibling;
        else
            p.firstChild = h.nextSibling;
        if (r.valid(h.nextSibling)) r.get<Hierarchy>(h.nextSibling).prevSibling = h.prevSibling;
        --p.childCount;
    }
    h.parent = h.prevSibling = h.nextSibling = kNullEntity;
}

// Plain destroy (or removing Hierarchy) unlinks the node; its children become roots and are re-propagated.
void onHierarchyRemoved(Registry& r, Entity e) {
    detach(r, e);
    Hierarchy& h = r.get<Hierarchy>(e);
    for (Entity c = h.firstChild; r.valid(c);) {
        Hierarchy& ch = r.get<Hierarchy>(c);
        const Entity next = ch.nextSibling;
        ch.parent = ch.prevSibling = ch.nextSibling = kNullEntity;
        r.markChanged<Hierarchy>(c);
        c = next;
    }
    h.firstChild = kNullEntity;
    h.childCount = 0;
}

void ensureObserver(Registry& r) {
    HierarchyState& state = r.context<HierarchyState>();
    if (state.observing) return;
    state.observing = true;
    r.onRemove<Hierarchy>(onHierarchyRemoved);
}

}  // namespace

Entity parentOf(const Registry& registry, Entity e) {
    const Hierarchy* h = registry.tryGet<Hierarchy>(e);
    return h && registry.valid(h->parent) ? h->parent : kNullEntity;
}

bool setParent(Registry& r, Entity child, Entity parent) {
    if (!r.valid(child) || (!parent.isNull() && !r.valid(parent))) return false;
    // Refuse a cycle: `parent` may not be `child` or below it. A child without children can only be the parent
    // itself, so the ancestor walk is needed only for one that has some (a loader attaching a 100,000-deep chain
    // top-down made it quadratic).
    const Hierarchy* own = r.tryGet<Hierarchy>(child);
    if (parent == child) return false;
    if (own && r.valid(own->firstChild))
        for (Entity a = parent; !a.isNull(); a = parentOf(r, a))
            if (a == child) return false;
    ensureObserver(r);
    // Add the components first: emplace may move rows, so references are taken only afterwards.
    if (!r.has<Hierarchy>(child)) r.emplace<Hierarchy>(child);
    if (!parent.isNull() && !r.has<Hierarchy>(parent)) r.emplace<Hierarchy>(parent);
    detach(r, child);
    if (!parent.isNull()) {
        Hierarchy& p = r.get<Hierarchy>(parent);
        Hierarchy& h = r.get<Hierarchy>(child);
        h.parent = parent;
        h.nextSibling = p.firstChild;
        if (r.valid(p.firstChild)) r.get<Hierarchy>(p.firstChild).prevSibling = child;
        p.firstChild = child;
        ++p.childCount;
    }
    r.markChanged<Hierarchy>(child);
    return true;
}

std::vector<Entity> childrenOf(const Registry& r, Entity e) {
    std::vector<Entity> out;
    if (const Hierarchy* h = r.tryGet<Hierarchy>(e))
        for (Entity c = h->firstChild; r.valid(c); c = r.get<Hierarchy>(c).nextSibling) out.push_back(c);
    return out;
}

void forEachByDepth(const Registry& r, const std::function<void(Entity, std::uint32_t)>& f) {
    std::vector<Entity> level, next;
    r.each<Hierarchy>([&](Entity e, const Hierarchy& h) {
        if (!r.valid(h.parent)) level.push_back(e);
    });
    for (std::uint32_t depth = 0; !level.empty(); ++depth) {
        for (Entity e : level) {
            f(e, depth);
            for (Entity c : childrenOf(r, e)) next.push_back(c);
        }
        level.swap(next);
        next.clear();
    }
}

void destroyRecursive(Registry& r, Entity e) {
    std::vector<Entity> subtree;
    forEachInSubtree(r, e, [&](Entity x) { subtree.push_back(x); });
    for (auto it = subtree.rbegin(); it != subtree.rend(); ++it) r.destroy(*it);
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

// Scratch memory kept per registry so incremental updates allocate nothing: a work stack and a stamp per entity
// slot (an entity is marked in this update when its stamp equals the update's number).
struct PropagationScratch {
    std::vector<std::pair<Entity, mat4>> stack;
    std::vector<std::uint32_t> stamp;
    std::uint32_t update = 0;
};

struct Propagation {
    Registry& r;
    PropagationScratch& scratch;
    std::size_t updated = 0;
    std::size_t nonFinite = 0;

    mat4 local(Entity e, bool& hasTransform) {
        const Transform* t = r.tryGet<Transform>(e);
        hasTransform = t != nullptr;
        if (!t) return mat4(1.0f);
        if (isFinite(t->translation) && isFinite(t->rotation) && isFinite(t->scale)) return localMatrix(*t);
        // Poison the subtree on purpose: extraction skips non-finite world matrices (with a warning), so a broken
        // transform hides its subtree instead of drawing it somewhere arbitrary.
        ++nonFinite;
        return mat4(std::numeric_limits<float>::quiet_NaN());
    }

    // Recomputes `root` (whose parent's world matrix is `parentWorld`) and its whole subtree.
    void subtree(Entity root, const mat4& parentWorld) {
        auto& stack = scratch.stack;
        stack.clear();
        stack.emplace_back(root, parentWorld);
        while (!stack.empty()) {
            auto [e, pw] = stack.back();
            stack.pop_back();
            bool hasTransform = false;
            const mat4 world = pw * local(e, hasTransform);
            if (hasTransform) {
                if (WorldTransform* w = r.tryGet<WorldTransform>(e))
                    w->matrix = world;
                else
                    r.emplace<WorldTransform>(e, WorldTransform{world});
                ++updated;
            }
            if (const Hierarchy* h = r.tryGet<Hierarchy>(e))
                for (Entity c = h->firstChild; r.valid(c); c = r.get<Hierarchy>(c).nextSibling) stack.emplace_back(c, world);
        }
    }

    mat4 worldOfParent(Entity e) {
        const Entity p = parentOf(r, e);
        if (p.isNull()) return mat4(1.0f);
        if (const WorldTransform* w = r.tryGet<WorldTransform>(p)) return w->matrix;
        return worldOfParent(p);  // a parent without Transform passes its own parent's world through
    }

    void report() const {
        if (nonFinite)
            core::logWarning(std::to_string(nonFinite) + " entities have a non-finite transform; their subtrees are not rendered");
    }
};

}  // namespace

std::size_t updateAllWorldTransforms(Registry& r) {
    Propagation prop{r, r.context<PropagationScratch>()};
    std::vector<Entity> roots;
    r.each<Transform>([&](Entity e, const Transform&) {
        if (parentOf(r, e).isNull()) roots.push_back(e);
    });
    r.each<Hierarchy>([&](Entity e, const Hierarchy& h) {  // roots without a Transform still pass identity down
        if (!r.valid(h.parent) && !r.has<Transform>(e)) roots.push_back(e);
    });
    for (Entity e : roots) prop.subtree(e, mat4(1.0f));
    prop.report();
    return prop.updated;
}

std::size_t updateWorldTransforms(Registry& r) {
    if (!r.tracksChanges<Transform>() || !r.tracksChanges<Hierarchy>()) {
        r.trackChanges<Transform>();
        r.trackChanges<Hierarchy>();
        return updateAllWorldTransforms(r);
    }
    std::vector<Entity> changed = r.takeChanged<Transform>();
    std::vector<Entity> relinked = r.takeChanged<Hierarchy>();
    changed.insert(changed.end(), relinked.begin(), relinked.end());
    if (changed.empty()) return 0;
    // Mark the changed entities; a changed entity with a changed ancestor is covered by that ancestor's subtree.
    PropagationScratch& scratch = r.context<PropagationScratch>();
    if (scratch.stamp.size() < r.slotCount()) scratch.stamp.resize(r.slotCount(), 0);
    if (++scratch.update == 0) {  // wrapped: clear old stamps
        std::fill(scratch.stamp.begin(), scratch.stamp.end(), 0);
        scratch.update = 1;
    }
    const std::uint32_t marked = scratch.update;
    for (Entity e : changed)
        if (r.valid(e)) scratch.stamp[e.index] = marked;
    Propagation prop{r, scratch};
    std::vector<Entity> roots;
    for (Entity e : changed) {
        if (!r.valid(e) || scratch.stamp[e.index] != marked) continue;
        bool coveredByAncestor = false;
        for (Entity a = parentOf(r, e); !a.isNull(); a = parentOf(r, a))
            if (scratch.stamp[a.index] == marked) {
                coveredByAncestor = true;
                break;
            }
        if (!coveredByAncestor) roots.push_back(e);
    }
    // Duplicates in the change list: recompute each root once.
    std::sort(roots.begin(), roots.end());
    roots.erase(std::unique(roots.begin(), roots.end()), roots.end());
    for (Entity e : roots) prop.subtree(e, prop.worldOfParent(e));
    prop.report();
    return prop.updated;
}

}  // namespace facet::ecs
