#pragma once
// Query<Ts...>: iterates entities that have every Ts (Optional<T> for components that may be absent), with
// further filters: with<Us...>() (must have, not passed), without<Us...>() (must not have), and the change
// filter changedSince<U>(tick). Callbacks get references into storage, never copies:
//   f(Entity, T&...)         (const T& for const T, T* for Optional<T>)
// A query caches the archetypes it matches and only examines archetypes created since its last run. Keep a Query
// object across frames to keep that cache.
#include <tuple>
#include <utility>
#include <vector>

#include <facet/ecs/Registry.hpp>

namespace facet::ecs {
namespace detail {

template <class T>
struct QueryArg {
    using Component = std::remove_const_t<T>;
    static constexpr bool optional = false;
};
template <class T>
struct QueryArg<Optional<T>> {
    using Component = std::remove_const_t<T>;
    static constexpr bool optional = true;
};

// Per-argument access to one archetype's storage. fast(): the row loop may call fastGet (no presence test, no
// filter); tableBound(): a Table-declared argument is in this table's columns, so presentBound / getBound read
// it without a test (Sparse arguments test as usual); otherwise present() and get(). A Table-declared type can be held in a sparse set by the registry
// (automatic storage), so its accessor binds to the table's column when there is one and to the set otherwise.
template <class Arg, Storage S = storageOf<typename QueryArg<Arg>::Component>(), bool Opt = QueryArg<Arg>::optional>
struct Accessor;

template <class Arg>
struct Accessor<Arg, Storage::Table, false> {
    using T = typename QueryArg<Arg>::Component;
    T* base = nullptr;
    SparseSet* set = nullptr;
    void bind(Archetype& a, SparseSet* s) {
        ComponentColumn* c = a.column(componentId<T>());
        base = c ? static_cast<T*>(static_cast<void*>(c->data())) : nullptr;
        set = c ? nullptr : s;
    }
    bool fast() const { return base != nullptr; }
    Arg& fastGet(std::size_t row, Entity) const { return base[row]; }
    bool tableBound() const { return fast(); }
    bool presentBound(std::size_t, Entity) const { return true; }
    Arg& getBound(std::size_t row, Entity e) const { return fastGet(row, e); }
    bool present(std::size_t, Entity e) const { return base || (set && set->contains(e)); }
    Arg& get(std::size_t row, Entity e) const {
        return base ? base[row] : *static_cast<T*>(set->values().at(set->position(e)));
    }
};
template <class Arg>
struct Accessor<Arg, Storage::Table, true> {
    using T = typename QueryArg<Arg>::Component;
    T* base = nullptr;
    SparseSet* set = nullptr;
    void bind(Archetype& a, SparseSet* s) {
        ComponentColumn* c = a.column(componentId<T>());
        base = c ? static_cast<T*>(static_cast<void*>(c->data())) : nullptr;
        set = s;  // non-null only while the registry holds T sparse
    }
    bool fast() const { return set == nullptr; }
    T* fastGet(std::size_t row, Entity) const { return base ? base + row : nullptr; }
    bool tableBound() const { return fast(); }
    bool presentBound(std::size_t, Entity) const { return true; }
    T* getBound(std::size_t row, Entity e) const { return fastGet(row, e); }
    bool present(std::size_t, Entity) const { return true; }
    T* get(std::size_t row, Entity e) const { return base ? base + row : set ? static_cast<T*>(set->get(e)) : nullptr; }
};
template <class Arg>
struct Accessor<Arg, Storage::Sparse, false> {
    using T = typename QueryArg<Arg>::Component;
    SparseSet* set = nullptr;
    void bind(Archetype&, SparseSet* s) { set = s; }
    bool fast() const { return false; }
    Arg& fastGet(std::size_t row, Entity e) const { return get(row, e); }
    bool tableBound() const { return true; }
    bool presentBound(std::size_t row, Entity e) const { return present(row, e); }
    Arg& getBound(std::size_t row, Entity e) const { return get(row, e); }
    bool present(std::size_t, Entity e) const { return set && set->contains(e); }
    Arg& get(std::size_t, Entity e) const { return *static_cast<T*>(set->values().at(set->position(e))); }
};
template <class Arg>
struct Accessor<Arg, Storage::Sparse, true> {
    using T = typename QueryArg<Arg>::Component;
    SparseSet* set = nullptr;
    void bind(Archetype&, SparseSet* s) { set = s; }
    bool fast() const { return true; }
    T* fastGet(std::size_t row, Entity e) const { return get(row, e); }
    bool tableBound() const { return true; }
    bool presentBound(std::size_t row, Entity e) const { return present(row, e); }
    T* getBound(std::size_t row, Entity e) const { return get(row, e); }
    bool present(std::size_t, Entity) const { return true; }
    T* get(std::size_t, Entity e) const { return set ? static_cast<T*>(set->get(e)) : nullptr; }
};

}  // namespace detail

template <class... Ts>
class Query {
public:
    explicit Query(Registry& registry) : r_(registry) {
        (require<Ts>(), ...);
        rebuild();
    }

    template <class... Us>
    Query& with() {
        (requireFilter<Us>(true), ...);
        return *this;
    }
    template <class... Us>
    Query& without() {
        (requireFilter<Us>(false), ...);
        return *this;
    }
    // Only entities whose U was added or changed after `tick`.
    template <class U>
    Query& changedSince(std::uint32_t tick) {
        tickFilter_ = {componentId<U>(), tick};
        return *this;
    }

    template <class F>
    void each(F&& f) {
        refresh();
        countCandidateRows();
        Registry::IterationGuard guard(r_);
        const bool tickSparse = tickFilter_.id != detail::kNone && r_.sparseNow(tickFilter_.id);
        std::tuple<detail::Accessor<Ts>...> acc;
        const std::tuple<decltype(sparseFor<Ts>())...> sets{sparseFor<Ts>()...};
        for (std::uint32_t ai : matches_) {
            detail::Archetype& a = *r_.archetypes_[ai];
            const std::size_t n = a.size();
            if (n == 0) continue;
            std::apply([&](auto&... x) {
                std::apply([&](auto... s) { (x.bind(a, s), ...); }, sets);
            }, acc);
            const Entity* entities = a.entities.data();
            const bool simple = std::apply([](const auto&... x) { return (x.fast() && ...); }, acc) &&
                                sparseFilters_.empty() && tickFilter_.id == detail::kNone;
            if (simple) {
                std::apply([&](auto&... x) {
                    for (std::size_t row = 0; row < n; ++row) f(entities[row], x.fastGet(row, entities[row])...);
                }, acc);
                continue;
            }
            const std::uint32_t* ticks = nullptr;
            detail::SparseSet* tickSet = nullptr;
            if (tickFilter_.id != detail::kNone) {
                if (tickSparse) {
                    tickSet = tickFilter_.id < r_.sparse_.size() ? r_.sparse_[tickFilter_.id].get() : nullptr;
                } else if (detail::ComponentColumn* c = a.column(tickFilter_.id)) {
                    ticks = c->changed;
                }
            }
            // Rows that need tests: when every Table-declared argument is in this table's columns (the usual
            // case), those read their column directly and only the sparse ones are tested.
            auto rows = [&]<bool kBound>(std::bool_constant<kBound>) {
                std::apply([&](auto&... x) {
                    for (std::size_t row = 0; row < n; ++row) {
                        const Entity e = entities[row];
                        if constexpr (kBound) {
                            if (!(x.presentBound(row, e) && ...)) continue;
                        } else {
                            if (!(x.present(row, e) && ...)) continue;
                        }
                        if (!passesSparseFilters(e)) continue;
                        if (tickFilter_.id != detail::kNone && !passesTick(ticks, tickSet, row, e)) continue;
                        if constexpr (kBound)
                            f(e, x.getBound(row, e)...);
                        else
                            f(e, x.get(row, e)...);
                    }
                }, acc);
            };
            if (std::apply([](const auto&... x) { return (x.tableBound() && ...); }, acc))
                rows(std::true_type{});
            else
                rows(std::false_type{});
        }
    }

    std::size_t count() {
        std::size_t n = 0;
        each([&](Entity, auto&&...) { ++n; });
        return n;
    }

private:
    struct SparseFilter {
        ComponentId id;
        bool mustHave;
    };
    struct TickFilter {
        ComponentId id = detail::kNone;
        std::uint32_t tick = 0;
    };
    enum class Role : std::uint8_t { Argument, With, Without };
    struct Declared {
        ComponentId id;
        Role role;
    };

    // What the query asks for, kept so the masks can be rebuilt when the registry moves an automatic type
    // between tables and sparse sets (storage epochs).
    template <class Arg>
    void require() {
        using T = typename detail::QueryArg<Arg>::Component;
        const ComponentId id = componentId<T>();
        if (componentType(id).automatic) automatic_.push_back(id);
        if constexpr (!detail::QueryArg<Arg>::optional) declared_.push_back({id, Role::Argument});
    }
    template <class U>
    void requireFilter(bool mustHave) {
        const ComponentId id = componentId<U>();
        if (componentType(id).automatic) automatic_.push_back(id);
        declared_.push_back({id, mustHave ? Role::With : Role::Without});
        epoch_ = ~r_.storageEpoch_;  // rebuild on the next run
    }
    void rebuild() {
        required_ = {};
        excluded_ = {};
        sparseFilters_.clear();
        candidateRequired_ = {};
        candidateExcluded_ = {};
        for (const Declared& d : declared_) {
            const bool sparse = r_.sparseNow(d.id);
            if (!componentType(d.id).automatic && !sparse) {
                if (d.role == Role::Without)
                    candidateExcluded_.set(d.id);
                else
                    candidateRequired_.set(d.id);
            }
            if (d.role == Role::Argument) {
                if (!sparse) required_.set(d.id);  // sparse arguments are tested per row by their accessor
            } else if (sparse) {
                sparseFilters_.push_back({d.id, d.role == Role::With});
            } else {
                (d.role == Role::With ? required_ : excluded_).set(d.id);
            }
        }
        matches_.clear();
        candidates_.clear();
        scanned_ = 0;
        epoch_ = r_.storageEpoch_;
    }
    template <class Arg>
    detail::SparseSet* sparseFor() {
        using T = typename detail::QueryArg<Arg>::Component;
        const ComponentId id = componentId<T>();
        return r_.sparseNow(id) && id < r_.sparse_.size() ? r_.sparse_[id].get() : nullptr;
    }
    bool passesSparseFilters(Entity e) const {
        for (const SparseFilter& s : sparseFilters_) {
            const detail::SparseSet* set = s.id < r_.sparse_.size() ? r_.sparse_[s.id].get() : nullptr;
            if ((set && set->contains(e)) != s.mustHave) return false;
        }
        return true;
    }
    bool passesTick(const std::uint32_t* ticks, detail::SparseSet* set, std::size_t row, Entity e) const {
        if (ticks) return ticks[row] > tickFilter_.tick;
        if (set && set->contains(e)) {
            const std::uint32_t pos = set->position(e);
            return set->values().changed[pos] > tickFilter_.tick;
        }
        return false;
    }
    void refresh() {
        if (epoch_ != r_.storageEpoch_) rebuild();
        for (; scanned_ < r_.archetypes_.size(); ++scanned_) {
            const detail::Archetype& a = *r_.archetypes_[scanned_];
            if (a.mask.containsAll(required_) && !a.mask.intersects(excluded_)) matches_.push_back(a.index);
            if (!automatic_.empty() && a.mask.containsAll(candidateRequired_) && !a.mask.intersects(candidateExcluded_))
                candidates_.push_back(a.index);
        }
    }
    // The automatic storage rule's measure of iteration, the same whether the registry holds the query's
    // automatic types in tables or sparse sets: the rows of the tables the query would test if they were all
    // sparse (its mask without them), which is what holding them sparse costs per run.
    void countCandidateRows() {
        if (automatic_.empty()) return;
        std::uint64_t rows = 0;
        for (std::uint32_t ai : candidates_) rows += r_.archetypes_[ai]->size();
        if (rows == 0) return;
        for (ComponentId id : automatic_) r_.iteratedRows_[id].fetch_add(rows, std::memory_order_relaxed);
    }

    Registry& r_;
    ComponentMask required_, excluded_;
    std::vector<SparseFilter> sparseFilters_;
    TickFilter tickFilter_;
    std::vector<std::uint32_t> matches_;
    std::size_t scanned_ = 0;
    std::vector<Declared> declared_;
    std::vector<ComponentId> automatic_;  // argument and filter types whose storage the registry chooses
    ComponentMask candidateRequired_, candidateExcluded_;  // the masks without them (countCandidateRows)
    std::vector<std::uint32_t> candidates_;
    std::uint32_t epoch_ = 0;
};

}  // namespace facet::ecs
