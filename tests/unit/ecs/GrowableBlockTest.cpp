// The large-block growth under the entity records, entity lists and columns: contents survive every
// transition (heap -> heap, heap -> mapping, mapping -> mapping), and a registry whose arrays cross the
// threshold keeps every value.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

#include <facet/ecs/GrowableBlock.hpp>
#include <facet/ecs/Registry.hpp>

using namespace facet;

namespace {

struct Slot {
    std::uint32_t index;
    float value;
};
struct Count {  // pinned, so every toggle below is a row move between two large tables
    static constexpr ecs::Storage kStorage = ecs::Storage::Table;
    int value;
};

TEST(GrowableBlockTest, GrowthKeepsContentsAcrossTheLargeBlockThreshold) {
    // 1 KiB, then sizes either side of the threshold, then three doublings above it.
    const std::size_t sizes[] = {1024, ecs::detail::kLargeBlockBytes / 2, ecs::detail::kLargeBlockBytes - 8,
                                 ecs::detail::kLargeBlockBytes, 2 * ecs::detail::kLargeBlockBytes + 4096,
                                 8 * ecs::detail::kLargeBlockBytes};
    void* block = nullptr;
    std::size_t bytes = 0;
    for (std::size_t next : sizes) {
        block = ecs::detail::growBlock(block, bytes, next);
        ASSERT_NE(block, nullptr);
        auto* words = static_cast<std::uint32_t*>(block);
        for (std::size_t i = 0; i < bytes / 4; ++i) ASSERT_EQ(words[i], std::uint32_t(i * 2654435761u)) << "word " << i << " after growing to " << next;
        for (std::size_t i = bytes / 4; i < next / 4; ++i) words[i] = std::uint32_t(i * 2654435761u);  // the new part is writable
        bytes = next;
    }
    ecs::detail::freeBlock(block, bytes);
}

TEST(GrowableBlockTest, ARegistryWhoseArraysOutgrowTheThresholdKeepsEveryValue) {
    // 300,000 entities: records (16 B), entity lists and the two columns all pass 1 MiB while they grow, and
    // toggling a component moves every row between two large tables.
    ecs::Registry r;
    std::vector<ecs::Entity> entities;
    constexpr std::uint32_t kCount = 300'000;
    for (std::uint32_t i = 0; i < kCount; ++i) entities.push_back(r.create(Slot{i, float(i) * 0.5f}));
    for (std::uint32_t i = 0; i < kCount; i += 2) r.emplace<Count>(entities[i], Count{int(i)});
    for (std::uint32_t i = 0; i < kCount; i += 4) r.remove<Count>(entities[i]);
    for (std::uint32_t i = 0; i < kCount; ++i) {
        const Slot& s = r.get<Slot>(entities[i]);
        ASSERT_EQ(s.index, i);
        ASSERT_EQ(s.value, float(i) * 0.5f);
        const Count* k = r.tryGet<Count>(entities[i]);
        if (i % 4 == 2) {
            ASSERT_NE(k, nullptr) << i;
            ASSERT_EQ(k->value, int(i));
        } else {
            ASSERT_EQ(k, nullptr) << i;
        }
    }
}

}  // namespace
