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

// Per-argument access to one archetype's storage.
template <class Arg, Storage S = storageOf<typename QueryArg<Arg>::Component>(), bool Opt = QueryArg<Arg>::optional>
struct Accessor;

template <class Arg>
struct Accessor<Arg, Storage::Table, false> {
    using T = typename QueryArg<Arg>::Component;
    T* base = nullptr;
    void bind(Archetype& a, SparseSet*) { base = static_cast<T*>(static_cast<void*>(a.column(componentId<T>())->data())); }
    static constexpr bool kAlwaysPresent = true;
    bool present(std::size_t, Entity) const { return true; }
    Arg& get(std::size_t row, Entity) const { return base[row]; }
};
template <class Arg>
struct Accessor<Arg, Storage::Table, true> {
    using T = typename QueryArg<Arg>::Component;
    T* base = nullptr;
    void bind(Archetype& a, SparseSet*) {
        ComponentColumn* c = a.column(componentId<T>());
        base = c ? static_cast<T*>(static_cast<void*>(c->data())) : nullptr;
    }
    static constexpr bool kAlwaysPresent = true;
    bool present(std::size_t, Entity) const { return true; }
    T* get(std::size_t row, Entity) const { return base ? base + row : nullptr; }
};
template <class Arg>
struct Accessor<Arg, Storage::Sparse, false> {
    using T = typename QueryArg<Arg>::Component;
    SparseSet* set = nullptr;
    void bind(Archetype&, SparseSet* s) { set = s; }
    static constexpr bool kAlwaysPresent = false;
    bool present(std::size_t, Entity e) const { return set && set->contains(e); }
    Arg& get(std::size_t, Entity e) const { return *static_cast<T*>(set->values().at(set->position(e))); }
};
template <class Arg>
struct Accessor<Arg, Storage::Sparse, true> {
    using T = typename QueryArg<Arg>::Component;
    SparseSet* set = nullptr;
    void bind(Archetype&, SparseSet* s) { set = s; }
    static constexpr bool kAlwaysPresent = true;
    bool present(std::size_t, Entity) const { return true; }
    T* get(std::size_t, Entity e) const { return set ? static_cast<T*>(set->get(e)) : nullptr; }
};

}  // namespace detail

template <class... Ts>
class Query {
public:
    explicit Query(Registry& registry) : r_(registry) {
        (require<Ts>(), ...);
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
        tickFilter_ = {componentId<U>(), tick, detail::storageOf<U>() == Storage::Sparse};
        return *this;
    }

    template <class F>
    void each(F&& f) {
        refresh();
        Registry::IterationGuard guard(r_);
        for (std::uint32_t ai : matches_) {
            detail::Archetype& a = *r_.archetypes_[ai];
            const std::size_t n = a.size();
            if (n == 0) continue;
            std::tuple<detail::Accessor<Ts>...> acc;
            std::apply([&](auto&... x) { (x.bind(a, sparseFor<Ts>()), ...); }, acc);
            const Entity* entities = a.entities.data();
            const bool simple = (detail::Accessor<Ts>::kAlwaysPresent && ...) && sparseFilters_.empty() &&
                                tickFilter_.id == detail::kNone;
            if (simple) {
                std::apply([&](auto&... x) {
                    for (std::size_t row = 0; row < n; ++row) f(entities[row], x.get(row, entities[row])...);
                }, acc);
                continue;
            }
            const std::uint32_t* ticks = nullptr;
            detail::SparseSet* tickSet = nullptr;
            if (tickFilter_.id != detail::kNone) {
                if (tickFilter_.sparse) {
                    tickSet = r_.sparse_[tickFilter_.id].get();
                } else if (detail::ComponentColumn* c = a.column(tickFilter_.id)) {
                    ticks = c->changed;
                }
            }
            std::apply([&](auto&... x) {
                for (std::size_t row = 0; row < n; ++row) {
                    const Entity e = entities[row];
                    if (!(x.present(row, e) && ...)) continue;
                    if (!passesSparseFilters(e)) continue;
                    if (tickFilter_.id != detail::kNone && !passesTick(ticks, tickSet, row, e)) continue;
                    f(e, x.get(row, e)...);
                }
            }, acc);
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
        bool sparse = false;
    };

    template <class Arg>
    void require() {
        using T = typename detail::QueryArg<Arg>::Component;
        if constexpr (detail::QueryArg<Arg>::optional) {
            (void)componentId<T>();
        } else if constexpr (detail::storageOf<T>() == Storage::Table) {
            required_.set(componentId<T>());
        }
    }
    template <class U>
    void requireFilter(bool mustHave) {
        const ComponentId id = componentId<U>();
        if constexpr (detail::storageOf<U>() == Storage::Table) {
            (mustHave ? required_ : excluded_).set(id);
            matches_.clear();
            scanned_ = 0;
        } else {
            sparseFilters_.push_back({id, mustHave});
        }
    }
    template <class Arg>
    detail::SparseSet* sparseFor() {
        using T = typename detail::QueryArg<Arg>::Component;
        if constexpr (detail::storageOf<T>() == Storage::Sparse) {
            const ComponentId id = componentId<T>();
            return id < r_.sparse_.size() ? r_.sparse_[id].get() : nullptr;
        } else {
            return nullptr;
        }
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
        for (; scanned_ < r_.archetypes_.size(); ++scanned_) {
            const detail::Archetype& a = *r_.archetypes_[scanned_];
            if (a.mask.containsAll(required_) && !a.mask.intersects(excluded_)) matches_.push_back(a.index);
        }
    }

    Registry& r_;
    ComponentMask required_, excluded_;
    std::vector<SparseFilter> sparseFilters_;
    TickFilter tickFilter_;
    std::vector<std::uint32_t> matches_;
    std::size_t scanned_ = 0;
};

}  // namespace facet::ecs
