#pragma once
// Registry: owns entities and one Storage per component type. Checked access (valid, tryGet, has) tolerates
// stale or null ids; get() is the unchecked fast path for systems, asserted in debug builds.
//
// Structural changes (create/destroy/emplace/remove) while iterating a view over the same component types are
// not allowed in this first cut: they may reorder the storage being walked. Collect entities first.
#include <atomic>
#include <cstdint>
#include <memory>
#include <tuple>
#include <vector>

#include <facet/core/Assert.hpp>
#include <facet/ecs/Entity.hpp>
#include <facet/ecs/Storage.hpp>

namespace facet::ecs {

namespace detail {
inline std::uint32_t nextComponentTypeId() {
    static std::atomic<std::uint32_t> next{0};
    return next++;
}
template <class T>
std::uint32_t componentTypeId() {
    static const std::uint32_t id = nextComponentTypeId();
    return id;
}
}  // namespace detail

class Registry {
public:
    Registry() = default;
    Registry(const Registry&) = delete;
    Registry& operator=(const Registry&) = delete;
    Registry(Registry&&) = default;
    Registry& operator=(Registry&&) = default;

    Entity create();
    // Destroys e and all its components. Returns false (and does nothing) for a stale or null id.
    bool destroy(Entity e);
    bool valid(Entity e) const {
        return e.index < versions_.size() && alive_[e.index] && versions_[e.index] == e.version;
    }
    std::size_t aliveCount() const { return aliveCount_; }
    void clear();

    template <class T, class... Args>
    T& emplace(Entity e, Args&&... args) {
        FACET_ASSERT(valid(e));
        return storage<T>().emplace(e, std::forward<Args>(args)...);
    }
    template <class T>
    void remove(Entity e) {
        if (auto* s = findStorage<T>()) s->remove(e);
    }
    template <class T>
    bool has(Entity e) const {
        const auto* s = findStorage<T>();
        return s && valid(e) && s->contains(e);
    }
    template <class T>
    T* tryGet(Entity e) {
        auto* s = findStorage<T>();
        return s && valid(e) ? s->tryGet(e) : nullptr;
    }
    template <class T>
    const T* tryGet(Entity e) const {
        const auto* s = findStorage<T>();
        return s && valid(e) ? s->tryGet(e) : nullptr;
    }
    template <class T>
    T& get(Entity e) {
        FACET_ASSERT(valid(e));
        return storage<T>().get(e);
    }
    template <class T>
    const T& get(Entity e) const {
        FACET_ASSERT(valid(e) && findStorage<T>());
        return findStorage<T>()->get(e);
    }

    // Calls f(Entity, Ts&...) for every entity that has all of Ts, walking the smallest storage.
    template <class... Ts, class F>
    void each(F&& f) {
        static_assert(sizeof...(Ts) > 0);
        std::tuple<Storage<Ts>*...> stores{findStorage<Ts>()...};
        bool any_missing = false;
        std::apply([&](auto*... s) { any_missing = ((s == nullptr) || ...); }, stores);
        if (any_missing) return;
        const StorageBase* smallest = nullptr;
        std::apply([&](auto*... s) { ((smallest = (!smallest || s->size() < smallest->size()) ? s : smallest), ...); },
                   stores);
        const std::vector<Entity>& candidates = smallest->entities();
        for (std::size_t i = candidates.size(); i-- > 0;) {
            const Entity e = candidates[i];
            if ((std::get<Storage<Ts>*>(stores)->contains(e) && ...)) f(e, std::get<Storage<Ts>*>(stores)->get(e)...);
        }
    }
    template <class... Ts, class F>
    void each(F&& f) const {
        const_cast<Registry*>(this)->each<Ts...>(
            [&](Entity e, Ts&... c) { f(e, static_cast<const Ts&>(c)...); });
    }

    // Calls f(Entity) for every live entity in index order.
    template <class F>
    void eachEntity(F&& f) const {
        for (std::uint32_t i = 0; i < versions_.size(); ++i)
            if (alive_[i]) f(Entity{i, versions_[i]});
    }

private:
    template <class T>
    Storage<T>& storage() {
        const std::uint32_t id = detail::componentTypeId<T>();
        if (id >= storages_.size()) storages_.resize(std::size_t(id) + 1);
        if (!storages_[id]) storages_[id] = std::make_unique<Storage<T>>();
        return static_cast<Storage<T>&>(*storages_[id]);
    }
    template <class T>
    Storage<T>* findStorage() const {
        const std::uint32_t id = detail::componentTypeId<T>();
        return id < storages_.size() ? static_cast<Storage<T>*>(storages_[id].get()) : nullptr;
    }

    std::vector<std::uint32_t> versions_;
    std::vector<std::uint8_t> alive_;
    std::vector<std::uint32_t> freeList_;
    std::size_t aliveCount_ = 0;
    std::vector<std::unique_ptr<StorageBase>> storages_;
};

}  // namespace facet::ecs
