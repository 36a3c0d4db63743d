#include <gtest/gtest.h>

#include <set>
#include <string>

#include <facet/ecs/Registry.hpp>

using namespace facet;
using ecs::Entity;

namespace {
struct A {
    int v = 0;
};
struct B {
    float v = 0;
};
struct Tag {
    static constexpr ecs::Storage kStorage = ecs::Storage::Sparse;
};
struct SparseValue {
    static constexpr ecs::Storage kStorage = ecs::Storage::Sparse;
    int v = 0;
};
struct Heavy {  // not trivially copyable: exercises relocation through constructors
    std::string text;
};
}  // namespace

TEST(QueryTest, WithWithoutOptionalAndSparseFilters) {
    ecs::Registry r;
    std::vector<Entity> e;
    for (int i = 0; i < 40; ++i) {
        e.push_back(r.create(A{i}));
        if (i % 2 == 0) r.emplace<B>(e.back(), B{float(i)});
        if (i % 3 == 0) r.emplace<Tag>(e.back());
        if (i % 5 == 0) r.emplace<SparseValue>(e.back(), SparseValue{i * 10});
    }
    std::set<int> seen;
    r.query<const A>().with<B>().without<Tag>().each([&](Entity, const A& a) { seen.insert(a.v); });
    std::set<int> expected;
    for (int i = 0; i < 40; ++i)
        if (i % 2 == 0 && i % 3 != 0) expected.insert(i);
    EXPECT_EQ(seen, expected);

    int withOptional = 0, present = 0;
    r.each<A, ecs::Optional<B>>([&](Entity, A& a, B* b) {
        ++withOptional;
        if (b) {
            ++present;
            EXPECT_EQ(b->v, float(a.v));
        }
    });
    EXPECT_EQ(withOptional, 40);
    EXPECT_EQ(present, 20);

    int sparse = 0;
    r.each<A, SparseValue>([&](Entity, A& a, SparseValue& s) {
        EXPECT_EQ(s.v, a.v * 10);
        ++sparse;
    });
    EXPECT_EQ(sparse, 8);
    int optionalSparse = 0;
    r.each<A, ecs::Optional<SparseValue>>([&](Entity, A&, SparseValue* s) { optionalSparse += s != nullptr; });
    EXPECT_EQ(optionalSparse, 8);
}

TEST(QueryTest, ChangedSinceSeesOnlyPatchedAndAddedValues) {
    ecs::Registry r;
    std::vector<Entity> e;
    for (int i = 0; i < 10; ++i) e.push_back(r.create(A{i}));
    EXPECT_EQ(r.query<A>().changedSince<A>(r.tick() - 1).count(), 10u) << "everything was added in this tick";
    EXPECT_EQ(r.query<A>().changedSince<A>(r.tick()).count(), 0u);
    const std::uint32_t t = r.tick();
    r.advanceTick();
    r.patch<A>(e[3], [](A& a) { a.v = 33; });
    r.markChanged<A>(e[7]);
    r.emplace<A>(e[8], A{88});  // emplace over an existing value counts as a change
    std::set<int> changed;
    r.query<const A>().changedSince<A>(t).each([&](Entity, const A& a) { changed.insert(a.v); });
    EXPECT_EQ(changed, (std::set<int>{33, 7, 88}));
}

TEST(QueryTest, CachedQueryPicksUpNewArchetypes) {
    ecs::Registry r;
    auto q = r.query<A>();
    r.create(A{1});
    EXPECT_EQ(q.count(), 1u);
    r.create(A{2}, B{});  // a new archetype after the query first ran
    EXPECT_EQ(q.count(), 2u);
}

TEST(QueryTest, NonTrivialComponentsSurviveArchetypeMoves) {
    ecs::Registry r;
    std::vector<Entity> e;
    for (int i = 0; i < 100; ++i) e.push_back(r.create(Heavy{"entity number " + std::to_string(i) + " with a long name"}));
    for (int i = 0; i < 100; i += 2) r.emplace<A>(e[std::size_t(i)], A{i});
    for (int i = 0; i < 100; i += 4) r.remove<A>(e[std::size_t(i)]);
    for (int i = 0; i < 100; i += 3) r.destroy(e[std::size_t(i)]);
    for (int i = 0; i < 100; ++i) {
        if (i % 3 == 0) {
            EXPECT_FALSE(r.valid(e[std::size_t(i)]));
            continue;
        }
        EXPECT_EQ(r.get<Heavy>(e[std::size_t(i)]).text, "entity number " + std::to_string(i) + " with a long name");
        EXPECT_EQ(r.has<A>(e[std::size_t(i)]), i % 2 == 0 && i % 4 != 0);
    }
}

TEST(ObserverTest, AddChangeRemoveRunInOrderAroundTheValue) {
    ecs::Registry r;
    std::vector<std::string> log;
    r.onAdd<A>([&](ecs::Registry& reg, Entity e) { log.push_back("add1:" + std::to_string(reg.get<A>(e).v)); });
    r.onAdd<A>([&](ecs::Registry&, Entity) { log.push_back("add2"); });
    r.onChange<A>([&](ecs::Registry& reg, Entity e) { log.push_back("change:" + std::to_string(reg.get<A>(e).v)); });
    r.onRemove<A>([&](ecs::Registry& reg, Entity e) { log.push_back("remove:" + std::to_string(reg.get<A>(e).v)); });
    const Entity e = r.create();
    r.emplace<A>(e, A{5});
    r.patch<A>(e, [](A& a) { a.v = 6; });
    r.remove<A>(e);
    const Entity f = r.create(A{9});
    r.destroy(f);
    EXPECT_EQ(log, (std::vector<std::string>{"add1:5", "add2", "change:6", "remove:6", "add1:9", "add2", "remove:9"}));
}

TEST(ObserverTest, ChangeListsCollectEntitiesForIncrementalSystems) {
    ecs::Registry r;
    r.trackChanges<A>();
    const Entity a = r.create(A{1}), b = r.create(A{2});
    (void)b;
    EXPECT_EQ(r.takeChanged<A>().size(), 2u);
    EXPECT_TRUE(r.takeChanged<A>().empty());
    r.patch<A>(a, [](A& x) { ++x.v; });
    const auto changed = r.takeChanged<A>();
    ASSERT_EQ(changed.size(), 1u);
    EXPECT_EQ(changed[0], a);
}

TEST(RegistryContextTest, ContextIsAPerRegistrySingleton) {
    struct Settings {
        int quality = 3;
    };
    ecs::Registry r1, r2;
    r1.context<Settings>().quality = 7;
    EXPECT_EQ(r1.context<Settings>().quality, 7);
    EXPECT_EQ(r2.context<Settings>().quality, 3);
}

TEST(ComponentTypeTest, QualifiedTypesShareTheirPlainTypesId) {
    EXPECT_EQ(ecs::componentId<const A&>(), ecs::componentId<A>());
    EXPECT_EQ(ecs::componentId<A&>(), ecs::componentId<A>());
    EXPECT_EQ(ecs::componentId<const A>(), ecs::componentId<A>());
    ecs::Registry r;
    const A value{7};
    const Entity e = r.create(value);  // Ts = const A&
    ASSERT_TRUE(r.has<A>(e));
    EXPECT_EQ(r.get<A>(e).v, 7);
}
