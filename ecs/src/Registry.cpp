// Registry internals: entity slots, archetype lookup and row moves, sparse sets, observers, change lists.
#include <algorithm>

#include <facet/ecs/Registry.hpp>

namespace facet::ecs {

using detail::Archetype;
using detail::ComponentColumn;
using detail::kNone;

Registry::Registry() {
    // Archetype 0: entities with no Table components.
    archetypeFor(ComponentMask{});
}

Registry::~Registry() { clear(); }

Entity Registry::allocateEntity() {
    ++alive_;
    std::uint32_t index;
    if (!freeList_.empty()) {
        index = freeList_.back();
        freeList_.pop_back();
    } else {
        index = static_cast<std::uint32_t>(records_.size());
        records_.emplace_back();
    }
    Record& r = records_[index];
    r.alive = true;
    return Entity{index, r.version};
}

Entity Registry::create() {
    assertNotIterating();
    const Entity e = allocateEntity();
    Record& r = records_[e.index];
    r.archetype = 0;
    r.row = archetypes_[0]->pushRow(e);
    return e;
}

void Registry::reserve(std::size_t entities) { records_.reserve(entities); }

Archetype& Registry::archetypeFor(const ComponentMask& mask) {
    auto& bucket = archetypeByHash_[mask.hash()];
    for (std::uint32_t i : bucket)
        if (archetypes_[i]->mask == mask) return *archetypes_[i];
    auto a = std::make_unique<Archetype>();
    a->index = static_cast<std::uint32_t>(archetypes_.size());
    a->mask = mask;
    a->columnOf.assign(kMaxComponentTypes, -1);
    a->addEdge.assign(kMaxComponentTypes, kNone);
    a->removeEdge.assign(kMaxComponentTypes, kNone);
    mask.forEach([&](ComponentId id) {
        a->columnOf[id] = static_cast<std::int16_t>(a->ids.size());
        a->ids.push_back(id);
        a->columns.emplace_back(&componentType(id));
    });
    bucket.push_back(a->index);
    archetypes_.push_back(std::move(a));
    return *archetypes_.back();
}

std::uint32_t Registry::addEdge(Archetype& from, ComponentId id) {
    if (from.addEdge[id] == kNone) {
        ComponentMask m = from.mask;
        m.set(id);
        const std::uint32_t to = archetypeFor(m).index;  // may reallocate archetypes_, not the Archetype objects
        from.addEdge[id] = to;
        archetypes_[to]->removeEdge[id] = from.index;
    }
    return from.addEdge[id];
}

std::uint32_t Registry::removeEdge(Archetype& from, ComponentId id) {
    if (from.removeEdge[id] == kNone) {
        ComponentMask m = from.mask;
        m.reset(id);
        const std::uint32_t to = archetypeFor(m).index;
        from.removeEdge[id] = to;
        archetypes_[to]->addEdge[id] = from.index;
    }
    return from.removeEdge[id];
}

void Registry::fillHole(Archetype& a, std::uint32_t row) {
    // The row's values are gone (relocated or destroyed): move the last row into it and drop the last slot.
    const std::uint32_t last = static_cast<std::uint32_t>(a.entities.size() - 1);
    if (row != last) {
        for (auto& col : a.columns) col.relocateTo(last, col, row);
        const Entity moved = a.entities[last];
        a.entities[row] = moved;
        records_[moved.index].row = row;
    }
    a.entities.pop_back();
}

std::uint32_t Registry::moveRow(Entity e, std::uint32_t toIndex) {
    Record& rec = records_[e.index];
    Archetype& src = *archetypes_[rec.archetype];
    Archetype& dst = *archetypes_[toIndex];
    const std::uint32_t row = rec.row;
    const std::uint32_t newRow = dst.pushRow(e);
    // Relocate the components both tables share; destroy the ones the destination lacks.
    for (std::size_t c = 0; c < src.columns.size(); ++c) {
        ComponentColumn& from = src.columns[c];
        const int d = dst.columnOf[src.ids[c]];
        if (d >= 0)
            from.relocateTo(row, dst.columns[std::size_t(d)], newRow);
        else
            from.destroyAt(row);
    }
    fillHole(src, row);
    rec.archetype = toIndex;
    rec.row = newRow;
    return newRow;
}

detail::SparseSet& Registry::sparse(ComponentId id) {
    if (id >= sparse_.size()) sparse_.resize(std::size_t(id) + 1);
    if (!sparse_[id]) sparse_[id] = std::make_unique<detail::SparseSet>(&componentType(id));
    return *sparse_[id];
}

bool Registry::hasUnchecked(Entity e, ComponentId id) const {
    if (componentType(id).storage == Storage::Sparse) return id < sparse_.size() && sparse_[id] && sparse_[id]->contains(e);
    return archetypes_[records_[e.index].archetype]->columnOf[id] >= 0;
}

void* Registry::getUnchecked(Entity e, ComponentId id) {
    if (componentType(id).storage == Storage::Sparse) return id < sparse_.size() && sparse_[id] ? sparse_[id]->get(e) : nullptr;
    const Record& rec = records_[e.index];
    ComponentColumn* col = archetypes_[rec.archetype]->column(id);
    return col ? col->at(rec.row) : nullptr;
}

void* Registry::insertUninitialised(Entity e, ComponentId id) {
    if (componentType(id).storage == Storage::Sparse) return sparse(id).insert(e, tick_);
    Record& rec = records_[e.index];
    const std::uint32_t to = addEdge(*archetypes_[rec.archetype], id);
    const std::uint32_t row = moveRow(e, to);
    ComponentColumn& col = *archetypes_[to]->column(id);
    col.changed[row] = tick_;
    return col.at(row);
}

void Registry::afterAdd(Entity e, ComponentId id) {
    if (tracked_.test(id)) changedLists_[id].push_back(e);
    if (observed_.test(id)) notify(observers_[id].added, e);
}

void* Registry::emplaceRaw(Entity e, ComponentId id) {
    if (!valid(e)) return nullptr;
    if (void* existing = getUnchecked(e, id)) return existing;
    assertNotIterating();
    const ComponentType& type = componentType(id);
    FACET_ASSERT(type.construct != nullptr);
    void* slot = insertUninitialised(e, id);
    type.construct(slot);
    afterAdd(e, id);
    return slot;
}

bool Registry::removeRaw(Entity e, ComponentId id) {
    if (!valid(e)) return false;
    const bool sparseStorage = componentType(id).storage == Storage::Sparse;
    if (sparseStorage ? !(id < sparse_.size() && sparse_[id] && sparse_[id]->contains(e))
                      : archetypes_[records_[e.index].archetype]->columnOf[id] < 0)
        return false;
    assertNotIterating();
    if (observed_.test(id)) notify(observers_[id].removed, e);
    if (sparseStorage) return sparse_[id]->erase(e);
    moveRow(e, removeEdge(*archetypes_[records_[e.index].archetype], id));
    return true;
}

void Registry::markChanged(Entity e, ComponentId id) {
    if (!valid(e)) return;
    if (componentType(id).storage == Storage::Sparse) {
        detail::SparseSet* s = id < sparse_.size() ? sparse_[id].get() : nullptr;
        if (!s || !s->contains(e)) return;
        s->values().changed[s->position(e)] = tick_;
    } else {
        const Record& rec = records_[e.index];
        ComponentColumn* col = archetypes_[rec.archetype]->column(id);
        if (!col) return;
        col->changed[rec.row] = tick_;
    }
    if (tracked_.test(id)) changedLists_[id].push_back(e);
    if (observed_.test(id)) notify(observers_[id].changed, e);
}

std::vector<ComponentId> Registry::componentsOf(Entity e) const {
    std::vector<ComponentId> out;
    if (!valid(e)) return out;
    out = archetypes_[records_[e.index].archetype]->ids;
    for (std::size_t id = 0; id < sparse_.size(); ++id)
        if (sparse_[id] && sparse_[id]->contains(e)) out.push_back(ComponentId(id));
    return out;
}

bool Registry::destroy(Entity e) {
    if (!valid(e)) return false;
    assertNotIterating();
    Record& rec = records_[e.index];
    Archetype& a = *archetypes_[rec.archetype];
    if (observed_.intersects(a.mask))
        for (ComponentId id : a.ids)
            if (observed_.test(id)) notify(observers_[id].removed, e);
    for (std::size_t id = 0; id < sparse_.size(); ++id) {
        if (!sparse_[id] || !sparse_[id]->contains(e)) continue;
        if (observed_.test(ComponentId(id))) notify(observers_[id].removed, e);
        sparse_[id]->erase(e);
    }
    for (auto& col : a.columns) col.destroyAt(rec.row);
    fillHole(a, rec.row);
    rec.alive = false;
    ++rec.version;
    freeList_.push_back(e.index);
    --alive_;
    return true;
}

void Registry::clear() {
    for (auto& a : archetypes_) {
        for (auto& col : a->columns)
            for (std::size_t row = 0; row < a->size(); ++row) col.destroyAt(row);
        a->entities.clear();
    }
    for (auto& s : sparse_)
        if (s)
            while (s->size()) s->erase(s->entities().back());
    for (std::uint32_t i = 0; i < records_.size(); ++i) {
        if (records_[i].alive) {
            records_[i].alive = false;
            ++records_[i].version;
            freeList_.push_back(i);
        }
    }
    alive_ = 0;
    for (auto& l : changedLists_) l.clear();
}

void Registry::trackChanges(ComponentId id) {
    if (changedLists_.size() <= id) changedLists_.resize(std::size_t(id) + 1);
    tracked_.set(id);
}

std::vector<Entity> Registry::takeChanged(ComponentId id) {
    if (id >= changedLists_.size()) return {};
    return std::exchange(changedLists_[id], {});
}

Registry::ObserverLists& Registry::observers(ComponentId id) {
    if (observers_.size() <= id) observers_.resize(std::size_t(id) + 1);
    observed_.set(id);
    return observers_[id];
}

void Registry::notify(const std::vector<Observer>& list, Entity e) {
    IterationGuard guard(*this);  // observers may read and write components, not change structure
    for (const Observer& o : list) o(*this, e);
}

}  // namespace facet::ecs
