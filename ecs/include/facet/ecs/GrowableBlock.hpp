#pragma once
// Memory for the arrays that grow to millions of rows (entity records, entity lists, columns and their ticks).
// Small blocks live on the heap (malloc/realloc). From kLargeBlockBytes on, a block is its own anonymous mapping:
// growth remaps its pages (mremap) instead of copying them, and the pages the growth adds are populated in one
// call (MADV_POPULATE_WRITE) instead of one page fault per 4 KiB when the rows are first written. That was most
// of creating a million entities (perf: ~17,000 faults per million, the kernel's fault path and realloc's
// copies about 40% of the time). The cost: capacity past the used rows is resident (the growth doubles, so at
// most as much again as the block's size at its last growth).
#include <cstddef>

namespace facet::ecs::detail {

inline constexpr std::size_t kLargeBlockBytes = std::size_t(1) << 20;

// Grows (or first allocates, for p == nullptr) a block of oldBytes to newBytes, keeping its first oldBytes.
// Throws std::bad_alloc when the memory is not there.
void* growBlock(void* p, std::size_t oldBytes, std::size_t newBytes);
// Releases a block made by growBlock; `bytes` is its current size.
void freeBlock(void* p, std::size_t bytes);

}  // namespace facet::ecs::detail
