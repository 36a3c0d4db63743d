#pragma once
// Entity ids: a slot index plus the slot's version. Destroying an entity bumps its slot's version, so every id
// that still names the old version is detected as stale by Registry::valid().
//
//   bits   63 .. 32   31 .. 0
//         +---------+---------+
//         | version |  index  |
//         +---------+---------+
#include <compare>
#include <cstdint>

namespace facet::ecs {

struct Entity {
    static constexpr std::uint32_t kNullIndex = 0xffffffffu;
    std::uint32_t index = kNullIndex;
    std::uint32_t version = 0;

    constexpr bool isNull() const { return index == kNullIndex; }
    constexpr std::uint64_t packed() const { return (std::uint64_t(version) << 32) | index; }
    friend constexpr auto operator<=>(const Entity&, const Entity&) = default;
};

inline constexpr Entity kNullEntity{};

}  // namespace facet::ecs
