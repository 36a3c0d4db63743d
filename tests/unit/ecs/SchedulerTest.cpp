#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include <facet/core/JobSystem.hpp>
#include <facet/ecs/Scheduler.hpp>

using namespace facet;
using namespace std::chrono_literals;

namespace {
struct Position {
    float x = 0;
};
struct Velocity {
    float x = 1;
};
struct Health {
    int hp = 10;
};

// Waits (up to 2 s) until `count` reaches `target`; true when it did.
bool waitFor(std::atomic<int>& count, int target) {
    const auto deadline = std::chrono::steady_clock::now() + 2s;
    while (count.load() < target)
        if (std::chrono::steady_clock::now() > deadline) return false;
    return true;
}
}  // namespace

TEST(SchedulerTest, StagesFollowConflictsDeterministically) {
    ecs::Scheduler s;
    s.add("move", [](ecs::Registry&) {}).reads<Velocity>().writes<Position>();
    s.add("regen", [](ecs::Registry&) {}).writes<Health>();
    s.add("render-prep", [](ecs::Registry&) {}).reads<Position>();
    s.add("damage", [](ecs::Registry&) {}).reads<Position>().writes<Health>();
    s.add("spawn", [](ecs::Registry&) {}).exclusive();
    s.add("late-read", [](ecs::Registry&) {}).reads<Velocity>();
    EXPECT_EQ(s.stages(), (std::vector<std::vector<std::string>>{
                              {"move", "regen"}, {"render-prep", "damage"}, {"spawn"}, {"late-read"}}));
    EXPECT_FALSE(s.conflicts(2, 3)) << "two readers of Position do not conflict";
    EXPECT_TRUE(s.conflicts(0, 2)) << "writer and reader of Position conflict";
}

TEST(SchedulerTest, ConflictingSystemsNeverOverlap) {
    core::JobSystem jobs(4);
    ecs::Registry r;
    std::atomic<int> active{0}, maxActive{0};
    auto body = [&](ecs::Registry&) {
        const int now = ++active;
        int seen = maxActive.load();
        while (now > seen && !maxActive.compare_exchange_weak(seen, now)) {
        }
        std::this_thread::sleep_for(20ms);
        --active;
    };
    ecs::Scheduler s;
    for (int i = 0; i < 4; ++i) s.add("writer" + std::to_string(i), body).writes<Position>();
    s.run(r, jobs);
    EXPECT_EQ(maxActive.load(), 1);
    EXPECT_EQ(s.stages().size(), 4u);
}

TEST(SchedulerTest, IndependentSystemsRunConcurrently) {
    core::JobSystem jobs(2);
    ASSERT_GE(jobs.threadCount(), 2u);
    ecs::Registry r;
    for (int i = 0; i < 1000; ++i) r.create(Position{}, Velocity{}, Health{});
    std::atomic<int> arrived{0};
    bool firstSawSecond = false, secondSawFirst = false;
    ecs::Scheduler s;
    // Each system waits until both are inside: possible only if they run at the same time.
    s.add("move", [&](ecs::Registry& reg) {
         ++arrived;
         firstSawSecond = waitFor(arrived, 2);
         reg.each<Position, const Velocity>([](ecs::Entity, Position& p, const Velocity& v) { p.x += v.x; });
     }).reads<Velocity>().writes<Position>();
    s.add("heal", [&](ecs::Registry& reg) {
         ++arrived;
         secondSawFirst = waitFor(arrived, 2);
         reg.each<Health>([](ecs::Entity, Health& h) { ++h.hp; });
     }).writes<Health>();
    ASSERT_EQ(s.stages().size(), 1u);
    s.run(r, jobs);
    EXPECT_TRUE(firstSawSecond && secondSawFirst) << "the two independent systems did not overlap";
    r.each<Position, Health>([](ecs::Entity, Position& p, Health& h) {
        EXPECT_EQ(p.x, 1.0f);
        EXPECT_EQ(h.hp, 11);
    });
}

TEST(JobSystemTest, ParallelForCoversTheRangeExactlyOnce) {
    core::JobSystem jobs(3);
    std::vector<std::atomic<int>> hits(10007);
    jobs.parallelFor(hits.size(), 64, [&](std::size_t b, std::size_t e) {
        for (std::size_t i = b; i < e; ++i) ++hits[i];
    });
    for (auto& h : hits) ASSERT_EQ(h.load(), 1);
    jobs.run({});  // an empty batch returns at once
}
