#pragma once
// Registry: entities and their components.
//
// Storage is hybrid, chosen per component type (see ComponentType.hpp): Table components live in archetype
// tables (contiguous columns, linear iteration), Sparse components in sparse sets (O(1) add/remove without
// moving the entity). Automatic types (no kStorage) start in the tables; this registry counts, per type, the
// single-entity removes and the rows its queries iterate (the same measure in either storage: Query.hpp's
// countCandidateRows), and holds a type in a sparse set while removes dominate (decided every
// kRemovesPerDecision table removes) and back in the tables when iteration does (decided at advanceTick).
// Moving a type changes no value, tick, observer call or change list; it changes the order in which queries
// visit entities. Entity ids are index + version; every checked access (valid, tryGet, has) detects stale ids.
// get() is the unchecked fast path, asserted in debug builds.
//
// Structural changes (create, destroy, emplace, remove) are not allowed while a query iterates (asserted): record
// them in a CommandBuffer and apply it at a sync point. Observers run synchronously on add (after the value
// exists), on change (patch / markChanged / emplace over an existing value) and on remove (before the value is
// destroyed), in registration order; they must not make structural changes either.
//
// Change detection: the registry has a change tick, advanced by advanceTick(). Every value records the tick it
// was last added or changed at; queries can filter on it, and trackChanges<T>() additionally keeps a list of
// the entities whose T changed (drained by takeChanged<T>()), so a system can visit only what changed.
#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <tuple>
#include <unordered_map>
#include <vector>

#include <facet/core/Assert.hpp>
#include <facet/ecs/Archetype.hpp>
#include <facet/ecs/ComponentType.hpp>
#include <facet/ecs/Entity.hpp>

namespace facet::ecs {

// Query argument: the component may be absent; the callback receives a pointer (null when absent).
template <class T>
struct Optional {};

template <class... Ts>
class Query;

class Registry {
public:
    using Observer = std::function<void(Registry&, Entity)>;

    Registry();
    ~Registry();
    Registry(const Registry&) = delete;
    Registry& operator=(const Registry&) = delete;

    // ------------------------------------------------------------------ entities
    Entity create();
    // Creates an entity that starts with the given (Table or Sparse) components: one row write, no moves.
    template <class... Ts>
    Entity create(Ts&&... components);
    // Destroys e and its components. Returns false (and does nothing) for a stale or null id.
    bool destroy(Entity e);
    bool valid(Entity e) const {
        return e.index < records_.size() && records_[e.index].alive && records_[e.index].version == e.version;
    }
    std::size_t aliveCount() const { return alive_; }
    // One past the largest entity index ever used (size for per-entity side tables).
    std::size_t slotCount() const { return records_.size(); }
    void clear();
    void reserve(std::size_t entities);
    // Calls f(Entity) for every live entity in index order.
    template <class F>
    void eachEntity(F&& f) const {
        for (std::uint32_t i = 0; i < records_.size(); ++i)
            if (records_[i].alive) f(Entity{i, records_[i].version});
    }

    // ------------------------------------------------------------------ components
    template <class T, class... Args>
    T& emplace(Entity e, Args&&... args);
    template <class T>
    bool remove(Entity e);
    // Bulk toggles (states, tags, requests): adds T, a copy of `value` each, to every listed entity that is valid
    // and lacks it / removes T from every listed entity that has it; returns how many changed. Equivalent to
    // calling emplace / remove per entity (observers and change lists see each changed entity once; entities of
    // whole tables come first, the rest in list order), but for Table components a table the list covers
    // entirely (64 rows or more) moves as block copies of its columns; the rest moves row by row (docs/ecs.md
    // measures both).
    template <class T>
    std::size_t emplaceAll(std::span<const Entity> entities, const T& value = T{}) {
        return emplaceAllRaw(entities, componentId<T>(), &value);
    }
    template <class T>
    std::size_t removeAll(std::span<const Entity> entities) {
        return removeAllRaw(entities, componentId<T>());
    }
    std::size_t emplaceAllRaw(std::span<const Entity> entities, ComponentId id, const void* value);
    std::size_t removeAllRaw(std::span<const Entity> entities, ComponentId id);

    template <class T>
    bool has(Entity e) const { return valid(e) && hasUnchecked(e, componentId<T>()); }
    template <class T>
    T* tryGet(Entity e) {
        return valid(e) ? static_cast<T*>(getUnchecked(e, componentId<T>())) : nullptr;
    }
    template <class T>
    const T* tryGet(Entity e) const {
        return const_cast<Registry*>(this)->tryGet<T>(e);
    }
    template <class T>
    T& get(Entity e) {
        FACET_ASSERT(valid(e));
        void* p = getUnchecked(e, componentId<T>());
        FACET_ASSERT(p != nullptr);
        return *static_cast<T*>(p);
    }
    template <class T>
    const T& get(Entity e) const {
        return const_cast<Registry*>(this)->get<T>(e);
    }
    // Modifies a component through f(T&), then marks it changed (ticks, change list, observers).
    template <class T, class F>
    bool patch(Entity e, F&& f) {
        T* c = tryGet<T>(e);
        if (!c) return false;
        f(*c);
        markChanged(e, componentId<T>());
        return true;
    }
    template <class T>
    void markChanged(Entity e) { markChanged(e, componentId<T>()); }

    // ------------------------------------------------------------------ type-erased access (reflection, prefabs)
    void* getRaw(Entity e, ComponentId id) { return valid(e) ? getUnchecked(e, id) : nullptr; }
    const void* getRaw(Entity e, ComponentId id) const { return const_cast<Registry*>(this)->getRaw(e, id); }
    // Adds a value-initialised component (or returns the existing one); null for a stale id.
    void* emplaceRaw(Entity e, ComponentId id);
    bool removeRaw(Entity e, ComponentId id);
    void markChanged(Entity e, ComponentId id);
    std::vector<ComponentId> componentsOf(Entity e) const;

    // ------------------------------------------------------------------ iteration
    // Calls f(Entity, T&...) for every entity with all Ts (Optional<T> passes T*, null when absent).
    template <class... Ts, class F>
    void each(F&& f);
    // Read-only iteration of a const registry: f gets const references.
    template <class... Ts, class F>
    void each(F&& f) const {
        const_cast<Registry*>(this)->each<const Ts...>(std::forward<F>(f));
    }
    template <class... Ts>
    Query<Ts...> query();

    // ------------------------------------------------------------------ change detection and observers
    std::uint32_t tick() const { return tick_; }
    std::uint32_t advanceTick() {
        if (!heldSparse_.empty()) rebalanceStorage();
        return ++tick_;
    }
    template <class T>
    void trackChanges() { trackChanges(componentId<T>()); }
    template <class T>
    bool tracksChanges() const { return tracked_.test(componentId<T>()); }
    void trackChanges(ComponentId id);
    // Entities whose T was added or changed since the last call (may contain duplicates and stale ids).
    template <class T>
    std::vector<Entity> takeChanged() { return takeChanged(componentId<T>()); }
    std::vector<Entity> takeChanged(ComponentId id);
    template <class T>
    void onAdd(Observer o) { observers(componentId<T>()).added.push_back(std::move(o)); }
    template <class T>
    void onChange(Observer o) { observers(componentId<T>()).changed.push_back(std::move(o)); }
    template <class T>
    void onRemove(Observer o) { observers(componentId<T>()).removed.push_back(std::move(o)); }

    // True while a query iterates: structural changes are refused (asserted) then.
    bool iterating() const { return iterating_.load(std::memory_order_relaxed) > 0; }

    // A registry-owned singleton of type T (system state, settings), created on first use.
    template <class T>
    T& context() {
        const ComponentId id = componentId<T>();
        if (contexts_.size() <= id) contexts_.resize(std::size_t(id) + 1);
        if (!contexts_[id]) contexts_[id] = std::shared_ptr<void>(new T(), [](void* p) { delete static_cast<T*>(p); });
        return *static_cast<T*>(contexts_[id].get());
    }

    // Storage statistics (benchmarks, docs, tests).
    std::size_t archetypeCount() const { return archetypes_.size(); }
    // Where this registry keeps the type now (automatic types move; see the top of this file).
    Storage storage(ComponentId id) const { return sparseNow(id) ? Storage::Sparse : Storage::Table; }
    template <class T>
    Storage storage() const { return storage(componentId<T>()); }

    // The automatic storage rule. A remove from the tables costs about 25 ns more than from a sparse set (an
    // add+remove pair measured 53-58 ns against 27-29, docs/ecs.md) and a row iterated through a sparse set about
    // 4 ns more than a table row (5 against ~1): break-even near 6 rows per remove. A type goes sparse below
    // half that and back to the tables above twice that, so it does not flap near the break-even.
    static constexpr std::uint32_t kRemovesPerDecision = 1024;
    static constexpr std::uint64_t kRowsPerDecision = 4096;  // the least iteration a move back is decided on
    static constexpr double kSparseBelowRowsPerRemove = 3.0;
    static constexpr double kTablesAboveRowsPerRemove = 12.0;

private:
    template <class... Ts>
    friend class Query;

    struct Record {
        std::uint32_t archetype = 0;
        std::uint32_t row = 0;
        std::uint32_t version = 0;
        bool alive = false;
    };
    struct ObserverLists {
        std::vector<Observer> added, changed, removed;
    };
    struct IterationGuard {
        Registry& r;
        explicit IterationGuard(Registry& reg) : r(reg) { r.iterating_.fetch_add(1, std::memory_order_relaxed); }
        ~IterationGuard() { r.iterating_.fetch_sub(1, std::memory_order_relaxed); }
    };

    // create<Ts...>'s destination and columns, per distinct component list, made on first use: a create reads
    // one cached pointer instead of walking the add edges and looking up each column.
    struct CreatePlan {
        detail::Archetype* archetype = nullptr;
        std::vector<detail::ComponentColumn*> columns;  // per listed component, in order; null for Sparse ones
    };
    const CreatePlan& makeCreatePlan(std::uint32_t listId, std::span<const ComponentId> ids);

    // Automatic storage: true while the registry holds id in a sparse set (declared Sparse, or moved there).
    bool sparseNow(ComponentId id) const { return componentType(id).storage == Storage::Sparse || heldSparse_.test(id); }
    // Counts a single-entity remove of an automatic type held in the tables; decides (and may move id into a
    // sparse set) every kRemovesPerDecision. Returns true if id is now held sparse.
    bool countTableRemove(ComponentId id) { return ++removes_[id] >= kRemovesPerDecision && decideTableStorage(id); }
    bool decideTableStorage(ComponentId id);
    void holdSparse(ComponentId id);    // every value of id out of the tables into its sparse set
    void holdInTables(ComponentId id);  // and back
    void rebalanceStorage();            // advanceTick's check of the types held sparse
    void forgetStorageUse(ComponentId id) {
        iteratedRows_[id].store(0, std::memory_order_relaxed);
        removes_[id] = 0;
    }

    Entity allocateEntity();
    detail::Archetype& archetypeFor(const ComponentMask& mask);
    std::uint32_t addEdge(detail::Archetype& from, ComponentId id);
    std::uint32_t removeEdge(detail::Archetype& from, ComponentId id);
    // The cached row move from `from` along the add (remove) edge of `id`, made on first use (makePlan); plans
    // live as long as the registry.
    const detail::TransferPlan& makePlan(detail::Archetype& from, ComponentId id, bool add);
    const detail::TransferPlan& addPlan(detail::Archetype& from, ComponentId id) {
        const detail::TransferPlan* p = from.addPlan[id];
        return p ? *p : makePlan(from, id, true);
    }
    const detail::TransferPlan& removePlan(detail::Archetype& from, ComponentId id) {
        const detail::TransferPlan* p = from.removePlan[id];
        return p ? *p : makePlan(from, id, false);
    }
    // Moves e's row along `plan` (whose source is e's archetype): shared columns relocate, dropped ones are
    // destroyed, new ones are left uninitialised. Returns the new row. Inline: it is most of emplace and remove.
    std::uint32_t moveRow(Entity e, const detail::TransferPlan& plan);
    // The bulk toggles' first pass: per archetype, the distinct listed valid entities that have (having) or lack
    // `id`.
    std::vector<std::uint32_t> countDistinctByArchetype(std::span<const Entity> entities, ComponentId id, bool having);
    // Moves every row of `from` along `plan` as block copies (the bulk toggles, storage moves); returns the first
    // new row. destroyDrops false: the dropped columns' values were relocated elsewhere already.
    std::uint32_t moveAllRows(detail::Archetype& from, const detail::TransferPlan& plan, bool destroyDrops = true);
    void fillHole(detail::Archetype& a, std::uint32_t row);
    detail::SparseSet& sparse(ComponentId id);
    bool hasUnchecked(Entity e, ComponentId id) const;
    void* getUnchecked(Entity e, ComponentId id);
    // Construct-in-place helpers: return uninitialised storage for a new value of `id` on e.
    void* insertUninitialised(Entity e, ComponentId id);
    void afterAdd(Entity e, ComponentId id);
    ObserverLists& observers(ComponentId id);
    void notify(const std::vector<Observer>& list, Entity e);
    void assertNotIterating() const { FACET_ASSERT(!iterating() && "structural change during iteration: use a CommandBuffer"); }

    detail::PodVector<Record> records_;
    std::vector<std::uint32_t> freeList_;
    std::size_t alive_ = 0;
    std::vector<std::unique_ptr<detail::Archetype>> archetypes_;
    std::unordered_map<std::size_t, std::vector<std::uint32_t>> archetypeByHash_;
    std::vector<std::unique_ptr<detail::SparseSet>> sparse_;  // by component id
    std::vector<ObserverLists> observers_;                    // by component id
    ComponentMask observed_;                                  // ids with any observer
    ComponentMask tracked_;                                   // ids with a change list
    std::vector<std::vector<Entity>> changedLists_;           // by component id
    std::vector<std::shared_ptr<void>> contexts_;           // by type id
    std::uint32_t tick_ = 1;
    std::atomic<int> iterating_{0};
    std::vector<std::unique_ptr<CreatePlan>> createPlans_;  // by component-list id (dropped when storage moves)
    ComponentMask heldSparse_;                              // automatic types this registry holds sparse now
    std::uint32_t storageEpoch_ = 0;                        // counts storage moves: queries rebuild their masks
    // Use since the last decision, per automatic type: rows visited by queries (atomic: queries of one stage run
    // on several threads) and single-entity removes.
    std::array<std::atomic<std::uint64_t>, kMaxComponentTypes> iteratedRows_{};
    std::array<std::uint32_t, kMaxComponentTypes> removes_{};
    std::vector<std::uint32_t> batchMarks_;  // by entity slot: the bulk toggle call that last listed it
    std::uint32_t batchStamp_ = 0;
};

// ---------------------------------------------------------------------------------------------- templates

inline void Registry::fillHole(detail::Archetype& a, std::uint32_t row) {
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

inline std::uint32_t Registry::moveRow(Entity e, const detail::TransferPlan& plan) {
    Record& rec = records_[e.index];
    const std::uint32_t row = rec.row;
    const std::uint32_t newRow = plan.dst->pushRow(e);
    for (const auto& [s, d] : plan.moves) s->relocateTo(row, *d, newRow);
    for (detail::ComponentColumn* s : plan.drops) s->destroyAt(row);
    fillHole(*plan.src, row);
    rec.archetype = plan.dst->index;
    rec.row = newRow;
    return newRow;
}

template <class T, class... Args>
T& Registry::emplace(Entity e, Args&&... args) {
    FACET_ASSERT(valid(e));
    const ComponentId id = componentId<T>();
    if constexpr (detail::storageOf<T>() == Storage::Table) {
        if (!heldSparse_.test(id)) {
            // The common case inline: one cached plan, one row move, the new value constructed in its column.
            const Record& rec = records_[e.index];
            detail::Archetype& a = *archetypes_[rec.archetype];
            // An add plan from this archetype exists only if it lacks T: the usual case reads no column index.
            const detail::TransferPlan* cached = a.addPlan[id];
            if (!cached) {
                if (const int column = a.columnOf[id]; column >= 0) {
                    T& c = *static_cast<T*>(a.columns[std::size_t(column)].at(rec.row));
                    c = T{std::forward<Args>(args)...};
                    markChanged(e, id);
                    return c;
                }
            }
            assertNotIterating();
            const detail::TransferPlan& plan = cached ? *cached : makePlan(a, id, true);
            const std::uint32_t row = moveRow(e, plan);
            plan.added->changed[row] = tick_;
            T* c = ::new (plan.added->at(row)) T{std::forward<Args>(args)...};
            if (tracked_.test(id) || observed_.test(id)) afterAdd(e, id);
            return *c;
        }
    }
    // Sparse storage: declared, or an automatic type held sparse now.
    if (void* existing = getUnchecked(e, id)) {
        T& c = *static_cast<T*>(existing);
        c = T{std::forward<Args>(args)...};
        markChanged(e, id);
        return c;
    }
    assertNotIterating();
    T* c = ::new (insertUninitialised(e, id)) T{std::forward<Args>(args)...};
    afterAdd(e, id);
    return *c;
}

template <class T>
bool Registry::remove(Entity e) {
    if constexpr (detail::storageOf<T>() == Storage::Table) {
        if (!valid(e)) return false;
        const ComponentId id = componentId<T>();
        if (!heldSparse_.test(id)) {
            detail::Archetype& a = *archetypes_[records_[e.index].archetype];
            // A remove plan from this archetype exists only if it has T: the usual case reads no column index.
            const detail::TransferPlan* cached = a.removePlan[id];
            if (!cached && a.columnOf[id] < 0) return false;
            assertNotIterating();
            if (!(componentType(id).automatic && countTableRemove(id))) {
                if (observed_.test(id)) notify(observers_[id].removed, e);
                moveRow(e, cached ? *cached : makePlan(a, id, false));
                return true;
            }
        }
        return removeRaw(e, id);  // held sparse (perhaps since just now)
    } else {
        return valid(e) && removeRaw(e, componentId<T>());
    }
}

template <class... Ts>
Entity Registry::create(Ts&&... components) {
    assertNotIterating();
    if constexpr (sizeof...(Ts) == 0) {
        return create();
    } else {
        const std::uint32_t listId = detail::componentListId<std::remove_cvref_t<Ts>...>();
        const CreatePlan* cp = listId < createPlans_.size() ? createPlans_[listId].get() : nullptr;
        if (!cp) {
            const ComponentId ids[] = {componentId<Ts>()...};
            cp = &makeCreatePlan(listId, ids);
        }
        const Entity e = allocateEntity();
        detail::Archetype& a = *cp->archetype;
        Record& rec = records_[e.index];
        rec.archetype = a.index;
        rec.row = a.pushRow(e);
        detail::ComponentColumn* const* column = cp->columns.data();
        auto place = [&](auto&& value) {
            using T = std::remove_cvref_t<decltype(value)>;
            void* slot;
            if (detail::ComponentColumn* col = *column) {  // null: Sparse, declared or held
                slot = col->at(rec.row);
                col->changed[rec.row] = tick_;
            } else {
                slot = sparse(componentId<T>()).insert(e, tick_);
            }
            ++column;
            ::new (slot) T(std::forward<decltype(value)>(value));
        };
        (place(std::forward<Ts>(components)), ...);
        (afterAdd(e, componentId<Ts>()), ...);
        return e;
    }
}

}  // namespace facet::ecs

#include <facet/ecs/Query.hpp>

namespace facet::ecs {

template <class... Ts, class F>
void Registry::each(F&& f) {
    Query<Ts...>(*this).each(std::forward<F>(f));
}

template <class... Ts>
Query<Ts...> Registry::query() {
    return Query<Ts...>(*this);
}

}  // namespace facet::ecs
