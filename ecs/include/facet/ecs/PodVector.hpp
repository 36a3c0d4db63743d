#pragma once
// PodVector<T>: a vector for trivially copyable T whose storage grows as a GrowableBlock (realloc when small;
// remapped, not copied, and populated in one call when large). Used for the entity records and archetype entity lists, which grow to millions.
#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <new>
#include <type_traits>
#include <utility>

#include <facet/ecs/GrowableBlock.hpp>

namespace facet::ecs::detail {

template <class T>
class PodVector {
    static_assert(std::is_trivially_copyable_v<T>);

public:
    PodVector() = default;
    PodVector(const PodVector&) = delete;
    PodVector& operator=(const PodVector&) = delete;
    PodVector(PodVector&& o) noexcept
        : data_(std::exchange(o.data_, nullptr)), size_(std::exchange(o.size_, 0)), capacity_(std::exchange(o.capacity_, 0)) {}
    PodVector& operator=(PodVector&& o) noexcept {
        std::swap(data_, o.data_);
        std::swap(size_, o.size_);
        std::swap(capacity_, o.capacity_);
        return *this;
    }
    ~PodVector() { freeBlock(data_, capacity_ * sizeof(T)); }

    std::size_t size() const { return size_; }
    bool empty() const { return size_ == 0; }
    T* data() { return data_; }
    const T* data() const { return data_; }
    T& operator[](std::size_t i) { return data_[i]; }
    const T& operator[](std::size_t i) const { return data_[i]; }
    T& back() { return data_[size_ - 1]; }
    const T& back() const { return data_[size_ - 1]; }
    T* begin() { return data_; }
    T* end() { return data_ + size_; }
    const T* begin() const { return data_; }
    const T* end() const { return data_ + size_; }

    void reserve(std::size_t n) {
        if (n <= capacity_) return;
        data_ = static_cast<T*>(growBlock(static_cast<void*>(data_), capacity_ * sizeof(T), n * sizeof(T)));
        capacity_ = n;
    }
    void append(const T* values, std::size_t n) {
        if (size_ + n > capacity_) reserve(std::max(size_ + n, capacity_ * 2));
        if (n) std::memcpy(static_cast<void*>(data_ + size_), values, n * sizeof(T));
        size_ += n;
    }
    void push_back(const T& v) {
        if (size_ == capacity_) reserve(capacity_ ? capacity_ * 2 : 16);
        data_[size_++] = v;
    }
    T& emplace_back() {
        push_back(T{});
        return back();
    }
    void pop_back() { --size_; }
    void clear() { size_ = 0; }

private:
    T* data_ = nullptr;
    std::size_t size_ = 0;
    std::size_t capacity_ = 0;
};

}  // namespace facet::ecs::detail
