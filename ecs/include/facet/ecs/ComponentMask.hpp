#pragma once
// A set of component ids as a fixed 256-bit mask: archetype signatures and query filters compare in a few
// word operations.
#include <array>
#include <bit>
#include <cstdint>

#include <facet/ecs/ComponentType.hpp>

namespace facet::ecs {

class ComponentMask {
public:
    void set(ComponentId id) { words_[id >> 6] |= std::uint64_t(1) << (id & 63); }
    void reset(ComponentId id) { words_[id >> 6] &= ~(std::uint64_t(1) << (id & 63)); }
    bool test(ComponentId id) const { return (words_[id >> 6] >> (id & 63)) & 1; }
    bool containsAll(const ComponentMask& o) const {
        for (std::size_t i = 0; i < kWords; ++i)
            if ((words_[i] & o.words_[i]) != o.words_[i]) return false;
        return true;
    }
    bool intersects(const ComponentMask& o) const {
        for (std::size_t i = 0; i < kWords; ++i)
            if (words_[i] & o.words_[i]) return true;
        return false;
    }
    bool empty() const {
        for (auto w : words_)
            if (w) return false;
        return true;
    }
    template <class F>
    void forEach(F&& f) const {
        for (std::size_t i = 0; i < kWords; ++i)
            for (std::uint64_t w = words_[i]; w; w &= w - 1) f(ComponentId(i * 64 + std::size_t(std::countr_zero(w))));
    }
    friend bool operator==(const ComponentMask&, const ComponentMask&) = default;
    std::size_t hash() const {
        std::size_t h = 1469598103934665603ull;
        for (auto w : words_) h = (h ^ w) * 1099511628211ull;
        return h;
    }

private:
    static constexpr std::size_t kWords = kMaxComponentTypes / 64;
    std::array<std::uint64_t, kWords> words_{};
};

}  // namespace facet::ecs
