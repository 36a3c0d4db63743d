#include <gtest/gtest.h>

#include <facet/ecs/CommandBuffer.hpp>

using namespace facet;
using ecs::Entity;

namespace {
struct Health {
    int hp = 0;
};
struct Dead {};
}  // namespace

TEST(CommandBufferTest, DestroyAndSpawnDuringIterationApplyAtTheSyncPoint) {
    ecs::Registry r;
    for (int i = 0; i < 100; ++i) r.create(Health{i % 4 == 0 ? 0 : 10});
    ecs::CommandBuffer cb;
    int visited = 0;
    r.each<Health>([&](Entity e, Health& h) {
        ++visited;
        if (h.hp == 0) {
            cb.destroy(e);
            const auto ghost = cb.create();
            cb.emplace(ghost, Dead{});
        }
    });
    EXPECT_EQ(visited, 100) << "nothing changed while iterating";
    EXPECT_EQ(r.aliveCount(), 100u);
    const auto created = cb.apply(r);
    EXPECT_EQ(created.size(), 25u);
    EXPECT_EQ(r.aliveCount(), 100u);  // 25 destroyed, 25 created
    EXPECT_EQ(r.query<Health>().count(), 75u);
    EXPECT_EQ(r.query<Dead>().count(), 25u);
    for (Entity e : created) EXPECT_TRUE(r.has<Dead>(e));
    EXPECT_TRUE(cb.empty());
}

TEST(CommandBufferTest, StaleTargetsAreSkippedAndCounted) {
    ecs::Registry r;
    const Entity e = r.create(Health{1});
    ecs::CommandBuffer cb;
    cb.destroy(e);
    cb.emplace(e, Health{5});  // e is gone by then
    cb.destroy(e);
    cb.apply(r);
    EXPECT_FALSE(r.valid(e));
    EXPECT_EQ(cb.skipped(), 2u);
}

#if defined(FACET_ENABLE_ASSERTS)
TEST(CommandBufferDeathTest, DirectStructuralChangeDuringIterationIsCaught) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_DEATH(
        {
            ecs::Registry r;
            r.create(Health{1});
            r.each<Health>([&](Entity, Health&) { r.create(Health{2}); });
        },
        "structural change during iteration");
}
#endif
