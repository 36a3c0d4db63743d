#pragma once
// Handle<Tag>: an index into an owner's slot array plus the slot's generation when the handle was made.
// Handles, not pointers, cross module boundaries; a handle whose generation no longer matches its slot is stale
// and its owner reports it (sokol's sg_buffer, EnTT's entity = index + version).
#include <compare>
#include <cstdint>

namespace facet::core {

template <class Tag>
struct Handle {
    static constexpr std::uint32_t kInvalidIndex = 0xffffffffu;
    std::uint32_t index = kInvalidIndex;
    std::uint32_t generation = 0;

    constexpr bool isNull() const { return index == kInvalidIndex; }
    constexpr explicit operator bool() const { return !isNull(); }
    // Index and generation in one integer, for maps keyed by handle.
    constexpr std::uint64_t key() const { return std::uint64_t(index) << 32 | generation; }
    friend constexpr auto operator<=>(const Handle&, const Handle&) = default;
};

}  // namespace facet::core
