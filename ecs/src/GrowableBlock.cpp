#include <facet/ecs/GrowableBlock.hpp>

#include <sys/mman.h>

#include <cstdlib>
#include <cstring>
#include <new>

namespace facet::ecs::detail {
namespace {

void* mapBlock(std::size_t bytes) {
    void* p = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    return p;
}

// Faults in [from, to) of a mapping in one call. Best effort: on kernels before 5.14 (no MADV_POPULATE_WRITE)
// the pages fault in one by one as before.
void populate(void* base, std::size_t from, std::size_t to) {
#ifdef MADV_POPULATE_WRITE
    const std::size_t page = 4096;
    const std::size_t start = (from + page - 1) / page * page;
    if (to > start) (void)::madvise(static_cast<char*>(base) + start, to - start, MADV_POPULATE_WRITE);
#else
    (void)base, (void)from, (void)to;
#endif
}

}  // namespace

void* growBlock(void* p, std::size_t oldBytes, std::size_t newBytes) {
    if (newBytes < kLargeBlockBytes) {
        void* grown = std::realloc(p, newBytes);
        if (!grown) throw std::bad_alloc();
        return grown;
    }
    void* grown;
    if (p && oldBytes >= kLargeBlockBytes) {
        grown = ::mremap(p, oldBytes, newBytes, MREMAP_MAYMOVE);
        if (grown == MAP_FAILED) throw std::bad_alloc();
    } else {
        grown = mapBlock(newBytes);
        if (p) {
            std::memcpy(grown, p, oldBytes);
            std::free(p);
        }
    }
    populate(grown, oldBytes, newBytes);
    return grown;
}

void freeBlock(void* p, std::size_t bytes) {
    if (!p) return;
    if (bytes >= kLargeBlockBytes)
        ::munmap(p, bytes);
    else
        std::free(p);
}

}  // namespace facet::ecs::detail
