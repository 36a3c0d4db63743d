#include <algorithm>
#include <new>

#include <facet/ecs/Components.hpp>
#include <facet/ecs/Hierarchy.hpp>
#include <facet/ecs/Prefab.hpp>

#include <facet/editor/History.hpp>

namespace facet::editor {
namespace {


std::shared_ptr<void> copyValue(ecs::ComponentId id, const void* source) {
    const ecs::ComponentType& type = ecs::componentType(id);
    void* storage = ::operator new(std::max<std::size_t>(type.size, 1), std::align_val_t(type.align));
    type.copy(storage, source);
    return std::shared_ptr<void>(storage, [id](void* p) {
        const ecs::ComponentType& t = ecs::componentType(id);
        t.destroy(p);
        ::operator delete(p, std::align_val_t(t.align));
    });
}

}  // namespace

std::vector<ecs::Entity> subtreeInOrder(const ecs::Registry& registry, ecs::Entity root) {
    std::vector<ecs::Entity> order;
    if (!registry.valid(root)) return order;
    std::vector<ecs::Entity> stack{root};
    while (!stack.empty()) {
        const ecs::Entity e = stack.back();
        stack.pop_back();
        order.push_back(e);
        const std::vector<ecs::Entity> children = ecs::childrenOf(registry, e);
        stack.insert(stack.end(), children.rbegin(), children.rend());  // the first child is popped first
    }
    return order;
}

glm::mat4 parentWorldOf(const ecs::Registry& registry, ecs::Entity e) {
    for (ecs::Entity p = ecs::parentOf(registry, e); !p.isNull(); p = ecs::parentOf(registry, p))
        if (const ecs::WorldTransform* w = registry.tryGet<ecs::WorldTransform>(p)) return w->matrix;
    return glm::mat4(1.0f);
}

ComponentValue captureComponent(const ecs::Registry& registry, ecs::Entity e, ecs::ComponentId id) {
    const void* value = registry.getRaw(e, id);
    if (!value || !ecs::copiedByInstancing(id)) return {};
    return ComponentValue{id, copyValue(id, value)};
}

EntityState captureEntity(const ecs::Registry& registry, ecs::Entity e) {
    EntityState state;
    for (ecs::ComponentId id : registry.componentsOf(e))
        if (ecs::copiedByInstancing(id)) state.components.push_back(ComponentValue{id, copyValue(id, registry.getRaw(e, id))});
    state.parent = ecs::parentOf(registry, e);
    return state;
}

ecs::Entity History::resolve(ecs::Entity recorded) const {
    auto it = alias_.find(recorded.packed());
    const ecs::Entity live = it == alias_.end() ? recorded : it->second;
    return registry_->valid(live) ? live : ecs::kNullEntity;
}

EntityState History::capture(ecs::Entity live) const {
    EntityState state = captureEntity(*registry_, live);
    if (!state.parent.isNull()) state.parent = recordedId(state.parent);
    return state;
}

ecs::Entity History::recordedId(ecs::Entity live) const {
    auto it = recorded_.find(live.packed());
    return it == recorded_.end() ? live : it->second;
}

void History::apply(const std::vector<EntityChange>& changes, bool after) {
    ecs::Registry& r = *registry_;
    // Entities first (so that parents exist), then components, then links, then the destroys (children first).
    for (const EntityChange& c : changes) {
        const auto& state = after ? c.after : c.before;
        if (!state || resolve(c.entity) != ecs::kNullEntity) continue;
        const ecs::Entity fresh = r.create();
        auto old = alias_.find(c.entity.packed());
        if (old != alias_.end()) recorded_.erase(old->second.packed());
        if (fresh != c.entity) {
            alias_[c.entity.packed()] = fresh;
            recorded_[fresh.packed()] = c.entity;
        } else {
            alias_.erase(c.entity.packed());
        }
    }
    for (const EntityChange& c : changes) {
        const auto& state = after ? c.after : c.before;
        if (!state) continue;
        const ecs::Entity e = resolve(c.entity);
        std::vector<ecs::ComponentId> stale;
        for (ecs::ComponentId id : r.componentsOf(e)) {
            const bool kept = std::any_of(state->components.begin(), state->components.end(),
                                          [&](const ComponentValue& v) { return v.id == id; });
            if (!kept && ecs::copiedByInstancing(id)) stale.push_back(id);
        }
        for (ecs::ComponentId id : stale) r.removeRaw(e, id);
        for (const ComponentValue& v : state->components) {
            const ecs::ComponentType& type = ecs::componentType(v.id);
            void* dst = r.getRaw(e, v.id);
            if (!dst) dst = r.emplaceRaw(e, v.id);
            type.destroy(dst);
            type.copy(dst, v.value.get());
            r.markChanged(e, v.id);
        }
    }
    // Entities whose parent changes are detached first, so that no link passes through a temporary cycle (the
    // old and new hierarchies may nest the other way round). setParent puts a child first among its siblings:
    // linking in reverse keeps the recorded order of siblings linked together (a re-created subtree's); an
    // entity moved back to its old parent goes first there.
    for (const EntityChange& c : changes) {
        const auto& state = after ? c.after : c.before;
        if (!state) continue;
        const ecs::Entity e = resolve(c.entity);
        const ecs::Entity parent = state->parent.isNull() ? ecs::kNullEntity : resolve(state->parent);
        if (ecs::parentOf(r, e) != parent) ecs::setParent(r, e, ecs::kNullEntity);
    }
    for (auto c = changes.rbegin(); c != changes.rend(); ++c) {
        const auto& state = after ? c->after : c->before;
        if (!state) continue;
        const ecs::Entity e = resolve(c->entity);
        const ecs::Entity parent = state->parent.isNull() ? ecs::kNullEntity : resolve(state->parent);
        if (ecs::parentOf(r, e) != parent) ecs::setParent(r, e, parent);
    }
    for (auto c = changes.rbegin(); c != changes.rend(); ++c) {
        const auto& state = after ? c->after : c->before;
        if (state) continue;
        const ecs::Entity e = resolve(c->entity);
        if (!e.isNull()) r.destroy(e);
    }
}

void History::push(Edit edit, const std::string& mergeKey) {
    edits_.resize(cursor_);  // a new edit ends the redo branch
    if (!mergeKey.empty() && mergeKey == mergeKey_ && !edits_.empty()) {
        Edit& last = edits_.back();
        // Entities the merged edit adds keep their first before state.
        for (EntityChange& c : edit.changes) {
            auto same = std::find_if(last.changes.begin(), last.changes.end(),
                                     [&](const EntityChange& o) { return o.entity == c.entity; });
            if (same != last.changes.end()) same->after = std::move(c.after);
            else last.changes.push_back(std::move(c));
        }
        last.serial = nextSerial_++;
        return;
    }
    edit.serial = nextSerial_++;
    edits_.push_back(std::move(edit));
    cursor_ = edits_.size();
    mergeKey_ = mergeKey;
}

void History::undo() {
    if (!canUndo()) return;
    closeMerge();
    --cursor_;
    apply(edits_[cursor_].changes, false);
}

void History::redo() {
    if (!canRedo()) return;
    closeMerge();
    apply(edits_[cursor_].changes, true);
    ++cursor_;
}

void History::jumpTo(std::size_t count) {
    count = std::min(count, edits_.size());
    while (cursor_ > count) undo();
    while (cursor_ < count) redo();
}

void History::clear() {
    edits_.clear();
    cursor_ = 0;
    savedSerial_ = 0;
    mergeKey_.clear();
    alias_.clear();
    recorded_.clear();
}

void EditRecorder::touch(ecs::Entity e) {
    if (!registry_.valid(e)) return;
    const ecs::Entity id = history_.recordedId(e);
    for (const EntityChange& c : changes_)
        if (c.entity == id) return;
    changes_.push_back(EntityChange{id, history_.capture(e), std::nullopt});
}

void EditRecorder::touchSubtree(ecs::Entity root) {
    for (ecs::Entity e : subtreeInOrder(registry_, root)) touch(e);
}

void EditRecorder::created(ecs::Entity e) {
    const ecs::Entity id = history_.recordedId(e);
    changes_.push_back(EntityChange{id, std::nullopt, std::nullopt});
}

void EditRecorder::commit() {
    if (changes_.empty()) return;
    for (EntityChange& c : changes_) {
        const ecs::Entity live = history_.resolve(c.entity);
        if (live.isNull()) continue;  // destroyed by the edit
        c.after = history_.capture(live);
    }
    history_.push(Edit{label_, std::move(changes_), 0}, mergeKey_);
    changes_.clear();
}

}  // namespace facet::editor
