#pragma once
// Sparse-set component storage: components of one type packed contiguously in `dense` order; `sparse` maps an
// entity index to its dense position. Add, remove (swap with last) and lookup are O(1); iteration is a linear
// walk over contiguous memory. This is the first-cut storage; the ECS issue revisits it per component type.
#include <cstdint>
#include <utility>
#include <vector>

#include <facet/core/Assert.hpp>
#include <facet/ecs/Entity.hpp>

namespace facet::ecs {

class StorageBase {
public:
    static constexpr std::uint32_t kAbsent = 0xffffffffu;
    virtual ~StorageBase() = default;

    bool contains(Entity e) const {
        return e.index < sparse_.size() && sparse_[e.index] != kAbsent && dense_[sparse_[e.index]] == e;
    }
    std::size_t size() const { return dense_.size(); }
    const std::vector<Entity>& entities() const { return dense_; }
    virtual void remove(Entity e) = 0;

protected:
    std::uint32_t insertSlot(Entity e) {
        if (e.index >= sparse_.size()) sparse_.resize(std::size_t(e.index) + 1, kAbsent);
        sparse_[e.index] = static_cast<std::uint32_t>(dense_.size());
        dense_.push_back(e);
        return sparse_[e.index];
    }
    // Removes e's slot by moving the last slot into it; returns the freed dense position.
    std::uint32_t eraseSlot(Entity e) {
        const std::uint32_t pos = sparse_[e.index];
        const Entity last = dense_.back();
        dense_[pos] = last;
        sparse_[last.index] = pos;
        dense_.pop_back();
        sparse_[e.index] = kAbsent;
        return pos;
    }
    std::uint32_t position(Entity e) const { return sparse_[e.index]; }

private:
    std::vector<std::uint32_t> sparse_;
    std::vector<Entity> dense_;
};

template <class T>
class Storage final : public StorageBase {
public:
    template <class... Args>
    T& emplace(Entity e, Args&&... args) {
        if (contains(e)) {
            T& existing = data_[position(e)];
            existing = T{std::forward<Args>(args)...};
            return existing;
        }
        insertSlot(e);
        return data_.emplace_back(T{std::forward<Args>(args)...});
    }
    void remove(Entity e) override {
        if (!contains(e)) return;
        const std::uint32_t pos = eraseSlot(e);
        if (pos != data_.size() - 1) data_[pos] = std::move(data_.back());
        data_.pop_back();
    }
    T& get(Entity e) {
        FACET_ASSERT(contains(e));
        return data_[position(e)];
    }
    const T& get(Entity e) const {
        FACET_ASSERT(contains(e));
        return data_[position(e)];
    }
    T* tryGet(Entity e) { return contains(e) ? &data_[position(e)] : nullptr; }
    const T* tryGet(Entity e) const { return contains(e) ? &data_[position(e)] : nullptr; }

private:
    std::vector<T> data_;
};

}  // namespace facet::ecs
