#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>

#include <facet/ecs/Registry.hpp>

using namespace facet;
using ecs::Entity;

namespace {
struct Position {
    float x = 0, y = 0, z = 0;
};
struct Velocity {
    float x = 0, y = 0, z = 0;
};
struct Tag {};
struct NeverAdded {};
struct Flag {  // sparse storage: toggled often
    static constexpr ecs::Storage kStorage = ecs::Storage::Sparse;
    int value = 0;
};
}  // namespace

TEST(RegistryTest, DestroyedIdsAreStaleAndSlotsAreReusedWithANewVersion) {
    ecs::Registry r;
    const Entity a = r.create();
    EXPECT_TRUE(r.valid(a));
    EXPECT_TRUE(r.destroy(a));
    EXPECT_FALSE(r.valid(a));
    EXPECT_FALSE(r.destroy(a)) << "destroying a stale id is refused";
    const Entity b = r.create();
    EXPECT_EQ(b.index, a.index);
    EXPECT_NE(b.version, a.version);
    EXPECT_FALSE(r.valid(a));
    EXPECT_TRUE(r.valid(b));
    EXPECT_FALSE(r.valid(ecs::kNullEntity));
    EXPECT_EQ(r.aliveCount(), 1u);
}

TEST(RegistryTest, StaleIdsSeeNoComponents) {
    ecs::Registry r;
    const Entity a = r.create();
    r.emplace<Position>(a, Position{1, 2, 3});
    r.destroy(a);
    const Entity b = r.create();  // same slot
    EXPECT_EQ(r.tryGet<Position>(a), nullptr);
    EXPECT_EQ(r.tryGet<Position>(b), nullptr) << "components must not survive their entity";
    EXPECT_FALSE(r.has<Position>(a));
}

TEST(RegistryTest, EmplaceGetRemove) {
    ecs::Registry r;
    const Entity e = r.create();
    r.emplace<Position>(e, Position{1, 2, 3});
    ASSERT_TRUE(r.has<Position>(e));
    EXPECT_EQ(r.get<Position>(e).y, 2.0f);
    r.emplace<Position>(e, Position{4, 5, 6});  // replaces
    EXPECT_EQ(r.get<Position>(e).x, 4.0f);
    r.remove<Position>(e);
    EXPECT_FALSE(r.has<Position>(e));
    r.remove<Position>(e);  // removing twice is harmless
    r.remove<Velocity>(e);  // and removing a type never added
}

TEST(RegistryTest, EachVisitsExactlyTheEntitiesWithAllComponents) {
    ecs::Registry r;
    std::set<std::uint32_t> expected;
    for (int i = 0; i < 100; ++i) {
        const Entity e = r.create();
        r.emplace<Position>(e, Position{float(i), 0, 0});
        if (i % 3 == 0) r.emplace<Velocity>(e, Velocity{1, 0, 0});
        if (i % 3 == 0 && i % 2 == 0) expected.insert(e.index);
        if (i % 2 == 0) r.emplace<Tag>(e);
    }
    std::set<std::uint32_t> seen;
    r.each<Position, Velocity, Tag>([&](Entity e, Position& p, Velocity& v, Tag&) {
        EXPECT_TRUE(seen.insert(e.index).second);
        p.x += v.x;  // references, not copies
    });
    EXPECT_EQ(seen, expected);
    r.each<Position, Velocity, Tag>([&](Entity e, Position& p, Velocity&, Tag&) { EXPECT_EQ(p.x, float(e.index) + 1.0f); });
    int none = 0;
    r.each<Position, NeverAdded>([&](Entity, Position&, NeverAdded&) { ++none; });
    EXPECT_EQ(none, 0);
}

// Random create/destroy/emplace/remove against a std::map model; after every step the visible state agrees.
TEST(RegistryTest, RandomOperationsMatchAReferenceModel) {
    ecs::Registry r;
    std::map<std::uint64_t, std::pair<Entity, std::optional<int>>> model;  // packed id -> (entity, Position.x)
    std::map<std::uint64_t, int> flags;                                     // packed id -> Flag.value (sparse)
    std::vector<Entity> dead;
    std::mt19937 rng(1234);
    for (int step = 0; step < 20000; ++step) {
        const int op = int(rng() % 7);
        if (op == 0 || model.empty()) {
            const Entity e = r.create();
            ASSERT_FALSE(model.count(e.packed()));
            model[e.packed()] = {e, std::nullopt};
        } else {
            auto it = std::next(model.begin(), long(rng() % model.size()));
            const Entity e = it->second.first;
            if (op == 1) {
                ASSERT_TRUE(r.destroy(e));
                dead.push_back(e);
                flags.erase(e.packed());
                model.erase(it);
            } else if (op == 5) {
                const int v = int(rng() % 1000);
                r.emplace<Flag>(e, Flag{v});
                flags[e.packed()] = v;
            } else if (op == 6) {
                r.remove<Flag>(e);
                flags.erase(e.packed());
            } else if (op == 2) {
                const int v = int(rng() % 1000);
                r.emplace<Position>(e, Position{float(v), 0, 0});
                it->second.second = v;
            } else if (op == 3) {
                r.remove<Position>(e);
                it->second.second.reset();
            } else {
                const Position* p = r.tryGet<Position>(e);
                ASSERT_EQ(p != nullptr, it->second.second.has_value());
                if (p) {
                    ASSERT_EQ(p->x, float(*it->second.second));
                }
            }
        }
        if (step % 500 == 0) {
            ASSERT_EQ(r.aliveCount(), model.size());
            std::size_t withPosition = 0;
            r.each<Position>([&](Entity e, Position& p) {
                auto m = model.find(e.packed());
                ASSERT_NE(m, model.end());
                ASSERT_TRUE(m->second.second.has_value());
                ASSERT_EQ(p.x, float(*m->second.second));
                ++withPosition;
            });
            ASSERT_EQ(withPosition, std::size_t(std::count_if(model.begin(), model.end(),
                                                              [](auto& kv) { return kv.second.second.has_value(); })));
            for (const Entity& d : dead) ASSERT_FALSE(r.valid(d));
            std::size_t flagged = 0;
            r.each<Flag>([&](Entity e, Flag& f) {
                ASSERT_EQ(flags.at(e.packed()), f.value);
                ++flagged;
            });
            ASSERT_EQ(flagged, flags.size());
            std::size_t both = 0;
            r.each<Position, Flag>([&](Entity e, Position&, Flag&) {
                ASSERT_TRUE(model.at(e.packed()).second.has_value());
                ++both;
            });
            std::size_t expectedBoth = 0;
            for (auto& [id, f] : flags) expectedBoth += model.at(id).second.has_value();
            ASSERT_EQ(both, expectedBoth);
        }
    }
}
