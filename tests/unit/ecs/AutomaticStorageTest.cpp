// Automatic storage: a type that declares no storage is moved into a sparse set while it is removed far more
// often than iterated, and back into the tables when iteration dominates. Checked against a twin registry in
// which the same data is a type pinned to the tables: after every phase both hold the same components, values,
// change ticks and query results, observers saw no extra calls, and the moves happen when the rule says.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <facet/ecs/Registry.hpp>

using namespace facet;
using ecs::Entity;

namespace {
struct Position {
    static constexpr ecs::Storage kStorage = ecs::Storage::Table;  // pinned: never moves
    float x = 0;
};
struct Velocity {
    static constexpr ecs::Storage kStorage = ecs::Storage::Table;
    float x = 0;
};
struct Burning {  // automatic
    int heat = 0;
};
struct BurningPinned {
    static constexpr ecs::Storage kStorage = ecs::Storage::Table;
    int heat = 0;
};

struct Row {
    float x;
    bool velocity;
    int heat;          // -1: absent
    std::uint32_t tick;  // Burning's change tick as a changedSince query sees it (0: absent or unchanged)
    friend bool operator==(const Row&, const Row&) = default;
};

// Everything observable about Burning (or its pinned twin), per entity index, through queries of every shape.
template <class B>
std::map<std::uint32_t, Row> observe(ecs::Registry& r, std::uint32_t sinceTick) {
    std::map<std::uint32_t, Row> rows;
    r.each<const Position, ecs::Optional<const Velocity>>([&](Entity e, const Position& p, const Velocity* v) {
        rows[e.index] = Row{p.x, v != nullptr, -1, 0};
    });
    r.each<const Position, const B>([&](Entity e, const Position&, const B& b) { rows[e.index].heat = b.heat; });
    r.each<const Position, ecs::Optional<const B>>([&](Entity e, const Position&, const B* b) {
        EXPECT_EQ(b ? b->heat : -1, rows[e.index].heat);
    });
    // Filters: with / without, and the change filter.
    std::size_t with = 0, without = 0;
    r.query<const Position>().template with<B>().each([&](Entity e, const Position&) {
        EXPECT_NE(rows[e.index].heat, -1);
        ++with;
    });
    r.query<const Position>().template without<B>().each([&](Entity e, const Position&) {
        EXPECT_EQ(rows[e.index].heat, -1);
        ++without;
    });
    EXPECT_EQ(with + without, rows.size());
    r.query<const B>().template changedSince<B>(sinceTick).each([&](Entity e, const B&) { rows[e.index].tick = 1; });
    return rows;
}

struct Twins {
    ecs::Registry automatic, pinned;
    std::vector<Entity> a, p;
    int observedAutomatic = 0, observedPinned = 0;
    explicit Twins(int n) {
        for (int i = 0; i < n; ++i) {
            a.push_back(i % 3 ? automatic.create(Position{float(i)}, Velocity{1}) : automatic.create(Position{float(i)}));
            p.push_back(i % 3 ? pinned.create(Position{float(i)}, Velocity{1}) : pinned.create(Position{float(i)}));
        }
        automatic.onAdd<Burning>([&](ecs::Registry&, Entity) { ++observedAutomatic; });
        automatic.onRemove<Burning>([&](ecs::Registry&, Entity) { ++observedAutomatic; });
        pinned.onAdd<BurningPinned>([&](ecs::Registry&, Entity) { ++observedPinned; });
        pinned.onRemove<BurningPinned>([&](ecs::Registry&, Entity) { ++observedPinned; });
    }
    void add(std::size_t i, int heat) {
        automatic.emplace<Burning>(a[i], Burning{heat});
        pinned.emplace<BurningPinned>(p[i], BurningPinned{heat});
    }
    void remove(std::size_t i) {
        EXPECT_EQ(automatic.remove<Burning>(a[i]), pinned.remove<BurningPinned>(p[i]));
    }
    void expectSame(std::uint32_t sinceTick) {
        EXPECT_EQ(observe<Burning>(automatic, sinceTick), observe<BurningPinned>(pinned, sinceTick));
        EXPECT_EQ(observedAutomatic, observedPinned);
    }
};
}  // namespace

TEST(AutomaticStorageTest, ATypeRemovedFarMoreThanIteratedMovesToASparseSetAndBack) {
    Twins t(3000);
    EXPECT_EQ(t.automatic.storage<Burning>(), ecs::Storage::Table);
    EXPECT_EQ(t.automatic.storage<Position>(), ecs::Storage::Table);
    // Queries made before any move must follow the moves (their cached masks are rebuilt).
    auto early = t.automatic.query<const Position, const Burning>();
    auto countEarly = [&] {
        std::size_t n = 0;
        early.each([&](Entity, const Position&, const Burning&) { ++n; });
        return n;
    };

    // Creation with the type while it is in the tables (a create plan is cached, and must be dropped on the move).
    t.a.push_back(t.automatic.create(Position{-2}, Burning{5}));
    t.p.push_back(t.pinned.create(Position{-2}, BurningPinned{5}));
    // Toggle Burning on and off with no iteration at all: the decision comes at the 1024th remove.
    for (std::size_t i = 0; i < 3000; ++i) t.add(i, int(i));
    EXPECT_EQ(countEarly(), 3001u);  // 3001 rows counted: fewer than 3 per remove of the 1024 to come
    const std::uint32_t tickBefore = t.automatic.tick();
    t.automatic.advanceTick();
    t.pinned.advanceTick();
    for (std::size_t i = 0; i < ecs::Registry::kRemovesPerDecision - 1; ++i) t.remove(i);
    EXPECT_EQ(t.automatic.storage<Burning>(), ecs::Storage::Table);
    t.remove(ecs::Registry::kRemovesPerDecision - 1);
    EXPECT_EQ(t.automatic.storage<Burning>(), ecs::Storage::Sparse);
    EXPECT_EQ(t.automatic.storage<Position>(), ecs::Storage::Table);  // pinned types never move

    // While sparse: adds, changes (patch and emplace over), removes, creation with the type, destruction. No
    // iteration yet, so advancing the tick keeps it sparse.
    for (std::size_t i = 0; i < 200; ++i) t.add(i, -int(i) - 5);
    t.automatic.advanceTick();
    t.pinned.advanceTick();
    EXPECT_EQ(t.automatic.storage<Burning>(), ecs::Storage::Sparse);
    const std::uint32_t tickSparse = t.automatic.tick();
    for (std::size_t i = 100; i < 150; ++i) {
        t.automatic.patch<Burning>(t.a[i], [](Burning& b) { b.heat += 1000; });
        t.pinned.patch<BurningPinned>(t.p[i], [](BurningPinned& b) { b.heat += 1000; });
    }
    t.add(2000, 77);
    for (std::size_t i = 2900; i < 2950; ++i) t.remove(i);
    t.a.push_back(t.automatic.create(Position{-1}, Burning{42}));
    t.p.push_back(t.pinned.create(Position{-1}, BurningPinned{42}));
    t.automatic.destroy(t.a[2500]);
    t.pinned.destroy(t.p[2500]);
    t.expectSame(tickSparse - 1);
    t.expectSame(tickBefore);
    EXPECT_EQ(t.automatic.storage<Burning>(), ecs::Storage::Sparse);
    const std::size_t pinnedCount = t.pinned.query<const Position, const BurningPinned>().count();
    EXPECT_EQ(countEarly(), pinnedCount);

    // That was a lot of iteration for 50 removes: at the next advanceTick it moves back, every value and tick
    // kept.
    t.automatic.advanceTick();
    t.pinned.advanceTick();
    EXPECT_EQ(t.automatic.storage<Burning>(), ecs::Storage::Table);
    t.expectSame(tickSparse - 1);
    EXPECT_EQ(countEarly(), pinnedCount);
    t.a.push_back(t.automatic.create(Position{-3}, Burning{6}));
    t.p.push_back(t.pinned.create(Position{-3}, BurningPinned{6}));
    t.expectSame(tickSparse - 1);
}

namespace {
// A value that owns memory and counts its live instances: a move that loses, duplicates or double-destroys
// values shows in the count or the text.
struct Label {
    static inline int live = 0;
    std::string text;
    explicit Label(std::string t = {}) : text(std::move(t)) { ++live; }
    Label(const Label& o) : text(o.text) { ++live; }
    Label(Label&& o) noexcept : text(std::move(o.text)) { ++live; }
    Label& operator=(const Label&) = default;
    Label& operator=(Label&&) noexcept = default;
    ~Label() { --live; }
};
}  // namespace

TEST(AutomaticStorageTest, ValuesThatOwnMemoryMoveBothWaysIntactAndAreDestroyedOnce) {
    Label::live = 0;
    {
        ecs::Registry r;
        std::vector<Entity> es;
        for (int i = 0; i < 2000; ++i) es.push_back(r.create(Position{float(i)}));
        for (int i = 0; i < 2000; ++i) r.emplace<Label>(es[std::size_t(i)], "label number " + std::to_string(i));
        for (std::size_t i = 0; i < ecs::Registry::kRemovesPerDecision; ++i) r.remove<Label>(es[i]);
        ASSERT_EQ(r.storage<Label>(), ecs::Storage::Sparse);
        EXPECT_EQ(Label::live, int(2000 - ecs::Registry::kRemovesPerDecision));
        auto check = [&] {
            for (std::size_t i = 0; i < es.size(); ++i) {
                const Label* l = r.tryGet<Label>(es[i]);
                if (i < ecs::Registry::kRemovesPerDecision) {
                    ASSERT_EQ(l, nullptr) << i;
                } else {
                    ASSERT_NE(l, nullptr) << i;
                    ASSERT_EQ(l->text, "label number " + std::to_string(i));
                }
            }
        };
        check();
        auto q = r.query<const Position, const Label>();
        for (int k = 0; k < 10; ++k) EXPECT_EQ(q.count(), 2000 - ecs::Registry::kRemovesPerDecision);
        r.advanceTick();
        ASSERT_EQ(r.storage<Label>(), ecs::Storage::Table);
        EXPECT_EQ(Label::live, int(2000 - ecs::Registry::kRemovesPerDecision));
        check();
        r.destroy(es.back());
        EXPECT_EQ(Label::live, int(2000 - ecs::Registry::kRemovesPerDecision) - 1);
    }
    EXPECT_EQ(Label::live, 0);
}

TEST(AutomaticStorageTest, RemoveObserversOnDestroySeeEveryComponentWhereverItIsHeld) {
    ecs::Registry r;
    std::vector<Entity> es;
    for (int i = 0; i < 1500; ++i) es.push_back(r.create(Position{float(i)}, Burning{i}));
    for (Entity e : es) r.emplace<Label>(e, "x");
    // Both held sparse (the case where erasing one set before notifying the other's observers would show).
    for (std::size_t i = 0; i < ecs::Registry::kRemovesPerDecision; ++i) {
        r.remove<Burning>(es[i]);
        r.remove<Label>(es[i]);
    }
    ASSERT_EQ(r.storage<Burning>(), ecs::Storage::Sparse);
    ASSERT_EQ(r.storage<Label>(), ecs::Storage::Sparse);
    for (std::size_t i = 0; i < 10; ++i) {
        r.emplace<Burning>(es[i], Burning{-1});
        r.emplace<Label>(es[i], "y");
    }
    int seen = 0;
    // Each observer reads the other component: both must still exist, in either order of ids and storages.
    r.onRemove<Label>([&](ecs::Registry& reg, Entity e) { seen += reg.has<Burning>(e) ? 1 : 100; });
    r.onRemove<Burning>([&](ecs::Registry& reg, Entity e) { seen += reg.has<Label>(e) ? 1 : 100; });
    for (std::size_t i = 0; i < 10; ++i) r.destroy(es[i]);
    EXPECT_EQ(seen, 20);
}

TEST(AutomaticStorageTest, ATypeIteratedAsOftenAsItIsToggledStaysInTheTables) {
    // A state toggled on a tenth of the entities per frame and iterated over all of its holders every frame:
    // about 9 rows iterated per remove, above the 3 the move to a sparse set needs.
    ecs::Registry r;
    std::vector<Entity> es;
    for (int i = 0; i < 2000; ++i) es.push_back(r.create(Position{float(i)}, Burning{i}));
    auto q = r.query<Position, const Burning>();
    for (int frame = 0; frame < 40; ++frame) {
        for (int i = 0; i < 200; ++i) r.remove<Burning>(es[std::size_t((frame * 200 + i) % 2000)]);
        q.each([](Entity, Position& p, const Burning& b) { p.x += float(b.heat); });
        for (int i = 0; i < 200; ++i) r.emplace<Burning>(es[std::size_t((frame * 200 + i) % 2000)], Burning{frame});
        r.advanceTick();
        ASSERT_EQ(r.storage<Burning>(), ecs::Storage::Table) << "frame " << frame;
    }
}

TEST(AutomaticStorageTest, TypeErasedAndBulkPathsFollowTheMove) {
    ecs::Registry r;
    std::vector<Entity> es;
    for (int i = 0; i < 1500; ++i) es.push_back(r.create(Position{float(i)}));
    for (Entity e : es) r.emplace<Burning>(e, Burning{1});
    const ecs::ComponentId id = ecs::componentId<Burning>();
    // Type-erased removes count too (the editor, prefabs and command buffers use them).
    for (std::size_t i = 0; i < ecs::Registry::kRemovesPerDecision; ++i) EXPECT_TRUE(r.removeRaw(es[i], id));
    ASSERT_EQ(r.storage<Burning>(), ecs::Storage::Sparse);
    EXPECT_EQ(r.emplaceAll<Burning>(es, Burning{9}), ecs::Registry::kRemovesPerDecision);
    std::size_t nine = 0, one = 0;
    r.each<const Burning>([&](Entity, const Burning& b) { (b.heat == 9 ? nine : one)++; });
    EXPECT_EQ(nine, ecs::Registry::kRemovesPerDecision);
    EXPECT_EQ(one, 1500 - ecs::Registry::kRemovesPerDecision);
    EXPECT_NE(r.getRaw(es[0], id), nullptr);
    const auto ids = r.componentsOf(es[0]);
    EXPECT_NE(std::find(ids.begin(), ids.end(), id), ids.end());
    EXPECT_EQ(r.removeAll<Burning>(es), 1500u);
    EXPECT_EQ(r.query<const Burning>().count(), 0u);
    EXPECT_EQ(r.query<const Position>().without<Burning>().count(), 1500u);
}
