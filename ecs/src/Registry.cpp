// Registry internals: entity slots, archetype lookup and row moves, sparse sets, observers, change lists.
#include <algorithm>
#include <cstring>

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

const Registry::CreatePlan& Registry::makeCreatePlan(std::uint32_t listId, std::span<const ComponentId> ids) {
    std::uint32_t target = 0;
    for (ComponentId id : ids)
        if (!sparseNow(id)) target = addEdge(*archetypes_[target], id);
    auto plan = std::make_unique<CreatePlan>();
    plan->archetype = archetypes_[target].get();
    for (ComponentId id : ids)
        plan->columns.push_back(sparseNow(id) ? nullptr : plan->archetype->column(id));
    if (listId >= createPlans_.size()) createPlans_.resize(std::size_t(listId) + 1);
    createPlans_[listId] = std::move(plan);
    return *createPlans_[listId];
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
    a->addPlan.assign(kMaxComponentTypes, nullptr);
    a->removePlan.assign(kMaxComponentTypes, nullptr);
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

const detail::TransferPlan& Registry::makePlan(Archetype& from, ComponentId id, bool add) {
    detail::TransferPlan*& cached = (add ? from.addPlan : from.removePlan)[id];
    if (!cached) {
        const std::uint32_t to = add ? addEdge(from, id) : removeEdge(from, id);
        Archetype& dst = *archetypes_[to];
        auto p = std::make_unique<detail::TransferPlan>();
        p->src = &from;
        p->dst = &dst;
        for (std::size_t c = 0; c < from.columns.size(); ++c) {
            const int d = dst.columnOf[from.ids[c]];
            if (d >= 0)
                p->moves.emplace_back(&from.columns[c], &dst.columns[std::size_t(d)]);
            else
                p->drops.push_back(&from.columns[c]);
        }
        p->added = add ? dst.column(id) : nullptr;
        from.plans.push_back(std::move(p));
        cached = from.plans.back().get();
    }
    return *cached;
}

std::uint32_t Registry::moveAllRows(Archetype& src, const detail::TransferPlan& plan, bool destroyDrops) {
    Archetype& dst = *plan.dst;
    const std::size_t n = src.size();
    const auto base = static_cast<std::uint32_t>(dst.size());
    dst.reserveRows(n);
    for (const auto& [s, d] : plan.moves) s->relocateRange(0, n, *d, base);
    if (destroyDrops)
        for (ComponentColumn* s : plan.drops)
            for (std::size_t row = 0; row < n; ++row) s->destroyAt(row);
    dst.entities.append(src.entities.data(), n);
    for (std::size_t i = 0; i < n; ++i) {
        Record& rec = records_[src.entities[i].index];
        rec.archetype = plan.dst->index;
        rec.row = base + static_cast<std::uint32_t>(i);
    }
    src.entities.clear();
    return base;
}

detail::SparseSet& Registry::sparse(ComponentId id) {
    if (id >= sparse_.size()) sparse_.resize(std::size_t(id) + 1);
    if (!sparse_[id]) sparse_[id] = std::make_unique<detail::SparseSet>(&componentType(id));
    return *sparse_[id];
}

bool Registry::hasUnchecked(Entity e, ComponentId id) const {
    if (sparseNow(id)) return id < sparse_.size() && sparse_[id] && sparse_[id]->contains(e);
    return archetypes_[records_[e.index].archetype]->columnOf[id] >= 0;
}

void* Registry::getUnchecked(Entity e, ComponentId id) {
    if (sparseNow(id)) return id < sparse_.size() && sparse_[id] ? sparse_[id]->get(e) : nullptr;
    const Record& rec = records_[e.index];
    ComponentColumn* col = archetypes_[rec.archetype]->column(id);
    return col ? col->at(rec.row) : nullptr;
}

void* Registry::insertUninitialised(Entity e, ComponentId id) {
    if (sparseNow(id)) return sparse(id).insert(e, tick_);
    const detail::TransferPlan& plan = addPlan(*archetypes_[records_[e.index].archetype], id);
    const std::uint32_t row = moveRow(e, plan);
    plan.added->changed[row] = tick_;
    return plan.added->at(row);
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
    bool sparseStorage = sparseNow(id);
    if (sparseStorage ? !(id < sparse_.size() && sparse_[id] && sparse_[id]->contains(e))
                      : archetypes_[records_[e.index].archetype]->columnOf[id] < 0)
        return false;
    assertNotIterating();
    if (componentType(id).automatic) {
        if (sparseStorage)
            ++removes_[id];
        else
            sparseStorage = countTableRemove(id);
    }
    if (observed_.test(id)) notify(observers_[id].removed, e);
    if (sparseStorage) return sparse_[id]->erase(e);
    moveRow(e, removePlan(*archetypes_[records_[e.index].archetype], id));
    return true;
}

// Automatic storage (Registry.hpp has the rule and its numbers).
bool Registry::decideTableStorage(ComponentId id) {
    const std::uint64_t rows = iteratedRows_[id].load(std::memory_order_relaxed);
    const bool toSparse = double(rows) < kSparseBelowRowsPerRemove * double(removes_[id]);
    forgetStorageUse(id);
    if (toSparse) holdSparse(id);
    return toSparse;
}

void Registry::rebalanceStorage() {
    heldSparse_.forEach([&](ComponentId id) {
        const std::uint64_t rows = iteratedRows_[id].load(std::memory_order_relaxed);
        if (rows < kRowsPerDecision) return;
        const bool toTables = double(rows) > kTablesAboveRowsPerRemove * double(removes_[id]);
        forgetStorageUse(id);
        if (toTables) holdInTables(id);
    });
}

void Registry::holdSparse(ComponentId id) {
    assertNotIterating();
    detail::SparseSet& set = sparse(id);
    // Table by table: each value (and its tick) relocates into the set, then the rows move, as blocks, to the
    // table without the type. Archetypes made by the moves are appended after `count` and hold no such rows.
    const std::size_t count = archetypes_.size();
    for (std::size_t i = 0; i < count; ++i) {
        Archetype& a = *archetypes_[i];
        ComponentColumn* col = a.column(id);
        if (!col || a.size() == 0) continue;
        for (std::size_t row = 0; row < a.size(); ++row) {
            const Entity e = a.entities[row];
            const std::uint32_t tick = col->changed[row];
            set.insert(e, tick);
            col->relocateTo(row, set.values(), set.position(e));
        }
        moveAllRows(a, removePlan(a, id), false);
    }
    heldSparse_.set(id);
    ++storageEpoch_;
    createPlans_.clear();
}

void Registry::holdInTables(ComponentId id) {
    assertNotIterating();
    detail::SparseSet& set = sparse(id);
    heldSparse_.reset(id);
    ++storageEpoch_;
    createPlans_.clear();
    for (std::uint32_t pos = 0; pos < set.size(); ++pos) {
        const Entity e = set.entities()[pos];
        const detail::TransferPlan& plan = addPlan(*archetypes_[records_[e.index].archetype], id);
        const std::uint32_t row = moveRow(e, plan);
        set.values().relocateTo(pos, *plan.added, row);
    }
    set.forgetRelocated();
}

// The bulk toggles. Entities are counted by archetype (each once, so duplicates cannot fake a full table); an
// archetype the list covers entirely moves with block copies, the rest row by row. Observers and change lists
// see each changed entity once, as emplace/remove would (whole tables first, then the rest in list order).
std::vector<std::uint32_t> Registry::countDistinctByArchetype(std::span<const Entity> entities, ComponentId id,
                                                               bool having) {
    // A stamp per entity slot marks the first listing of each entity in this call, so duplicates count once.
    if (batchMarks_.size() < records_.size()) batchMarks_.resize(records_.size(), 0);
    if (++batchStamp_ == 0) {  // wrapped: old marks could collide
        std::fill(batchMarks_.begin(), batchMarks_.end(), 0u);
        batchStamp_ = 1;
    }
    std::vector<std::uint32_t> distinct(archetypes_.size(), 0);
    for (Entity e : entities) {
        if (!valid(e) || batchMarks_[e.index] == batchStamp_) continue;
        const Record& rec = records_[e.index];
        if ((archetypes_[rec.archetype]->columnOf[id] >= 0) != having) continue;
        batchMarks_[e.index] = batchStamp_;
        ++distinct[rec.archetype];
    }
    return distinct;
}

std::size_t Registry::emplaceAllRaw(std::span<const Entity> entities, ComponentId id, const void* value) {
    const ComponentType& type = componentType(id);
    FACET_ASSERT(type.copy != nullptr);
    assertNotIterating();
    std::size_t added = 0;
    if (sparseNow(id)) {
        for (Entity e : entities) {
            if (!valid(e) || hasUnchecked(e, id)) continue;
            type.copy(sparse(id).insert(e, tick_), value);
            afterAdd(e, id);
            ++added;
        }
        return added;
    }
    // Tables listed in full (at least 64 rows) move as blocks; the rest row by row.
    const std::vector<std::uint32_t> distinct = countDistinctByArchetype(entities, id, false);
    std::size_t pending = 0;
    for (std::uint32_t n : distinct) pending += n;
    std::vector<Entity> moved;
    for (std::uint32_t a = 0; a < distinct.size(); ++a) {
        Archetype& src = *archetypes_[a];
        if (distinct[a] < 64 || distinct[a] != src.size()) continue;
        const std::size_t n = src.size();
        moved.insert(moved.end(), src.entities.begin(), src.entities.end());
        const detail::TransferPlan& plan = addPlan(src, id);
        const std::uint32_t first = moveAllRows(src, plan);
        ComponentColumn& col = *plan.added;
        if (type.trivial && type.size > 0) {
            // One value, then doubling block copies of what is already written.
            std::memcpy(col.at(first), value, type.size);
            for (std::size_t done = 1; done < n;) {
                const std::size_t chunk = std::min(done, n - done);
                std::memcpy(col.at(first + done), col.at(first), chunk * type.size);
                done += chunk;
            }
        } else {
            for (std::size_t i = 0; i < n; ++i) type.copy(col.at(first + i), value);
        }
        std::fill_n(col.changed + first, n, tick_);
        added += n;
        pending -= n;
    }
    for (Entity e : entities) {
        if (pending == 0) break;  // everything listed moved with its whole table
        if (!valid(e) || archetypes_[records_[e.index].archetype]->columnOf[id] >= 0) continue;
        type.copy(insertUninitialised(e, id), value);
        moved.push_back(e);
        ++added;
        --pending;
    }
    if (tracked_.test(id) || observed_.test(id))
        for (Entity e : moved) afterAdd(e, id);
    return added;
}

std::size_t Registry::removeAllRaw(std::span<const Entity> entities, ComponentId id) {
    assertNotIterating();
    std::size_t removed = 0;
    if (sparseNow(id)) {
        for (Entity e : entities) removed += removeRaw(e, id) ? 1 : 0;
        return removed;
    }
    const std::vector<std::uint32_t> distinct = countDistinctByArchetype(entities, id, true);
    std::size_t pending = 0;
    for (std::uint32_t n : distinct) pending += n;
    for (std::uint32_t a = 0; a < distinct.size(); ++a) {
        Archetype& src = *archetypes_[a];
        if (distinct[a] < 64 || distinct[a] != src.size()) continue;
        const std::size_t n = src.size();
        if (observed_.test(id))
            for (std::size_t row = 0; row < n; ++row) notify(observers_[id].removed, src.entities[row]);
        moveAllRows(src, removePlan(src, id));
        removed += n;
        pending -= n;
    }
    for (Entity e : entities) {
        if (pending == 0) break;  // everything listed moved with its whole table
        if (removeRaw(e, id)) {
            ++removed;
            --pending;
        }
    }
    return removed;
}

void Registry::markChanged(Entity e, ComponentId id) {
    if (!valid(e)) return;
    if (sparseNow(id)) {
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
    // Every remove observer runs while all of e's components still exist, wherever each is stored (so an
    // automatic type moving between tables and sparse sets changes nothing an observer sees); then they go.
    if (observed_.intersects(a.mask))
        for (ComponentId id : a.ids)
            if (observed_.test(id)) notify(observers_[id].removed, e);
    for (std::size_t id = 0; id < sparse_.size(); ++id)
        if (sparse_[id] && observed_.test(ComponentId(id)) && sparse_[id]->contains(e)) notify(observers_[id].removed, e);
    for (auto& set : sparse_)
        if (set) set->erase(e);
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
