// The process-wide component type table. Registration takes a lock (once per type); lookups by id read a
// fixed-size array that never moves, so they need no lock.
#include <array>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <mutex>

#include <facet/ecs/ComponentType.hpp>

namespace facet::ecs::detail {
namespace {
std::mutex gMutex;
ComponentId gCount = 0;
}  // namespace

ComponentType gComponentTypes[kMaxComponentTypes];

ComponentId registerComponentType(ComponentType type) {
    std::lock_guard lock(gMutex);
    if (gCount >= kMaxComponentTypes) {
        std::fprintf(stderr, "facet: more than %u component types registered\n", kMaxComponentTypes);
        std::abort();
    }
    type.id = gCount;
    gComponentTypes[gCount] = type;
    return gCount++;
}

std::uint32_t nextComponentListId() {
    static std::atomic<std::uint32_t> next{0};
    return next.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace facet::ecs::detail
