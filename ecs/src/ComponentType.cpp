// The process-wide component type table. Registration takes a lock (once per type); lookups by id read a
// fixed-size array that never moves, so they need no lock.
#include <array>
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

}  // namespace facet::ecs::detail
