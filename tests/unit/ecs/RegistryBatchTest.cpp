// The bulk toggles (Registry::emplaceAll / removeAll) against one-at-a-time emplace / remove: the same
// components, values, change ticks, observer calls and change lists, for whole tables (moved as blocks), partial
// batches, duplicates, stale ids and Sparse components.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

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
struct Stunned {
    int turns = 0;
};
struct Marked {
    static constexpr ecs::Storage kStorage = ecs::Storage::Sparse;
    int value = 0;
};

// Every entity's Position, Velocity presence, Stunned value and Marked value, in a comparable form.
struct Snapshot {
    std::vector<std::tuple<std::uint32_t, float, bool, int, int>> rows;
    friend bool operator==(const Snapshot&, const Snapshot&) = default;
};
Snapshot snapshot(ecs::Registry& r, const std::vector<Entity>& all) {
    Snapshot s;
    for (Entity e : all) {
        if (!r.valid(e)) continue;
        const Position* p = r.tryGet<Position>(e);
        const Stunned* st = r.tryGet<Stunned>(e);
        const Marked* m = r.tryGet<Marked>(e);
        s.rows.emplace_back(e.index, p ? p->x : -1.0f, r.has<Velocity>(e), st ? st->turns : -1, m ? m->value : -1);
    }
    return s;
}

// Two registries built alike: a mix of archetypes (with and without Velocity), some entities destroyed.
struct Twins {
    ecs::Registry batch, single;
    std::vector<Entity> all;
    Twins() {
        for (ecs::Registry* r : {&batch, &single}) {
            std::vector<Entity> made;
            for (int i = 0; i < 300; ++i) {
                const Entity e = (i % 3 == 0) ? r->create(Position{float(i)}) : r->create(Position{float(i)}, Velocity{});
                made.push_back(e);
            }
            for (int i = 0; i < 300; i += 17) r->destroy(made[std::size_t(i)]);
            all = made;
        }
    }
};
}  // namespace

TEST(RegistryBatchTest, WholeTablesPartialBatchesAndDuplicatesMatchOneAtATime) {
    Twins t;
    int addsBatch = 0, addsSingle = 0, removesBatch = 0, removesSingle = 0;
    t.batch.onAdd<Stunned>([&](ecs::Registry& r, Entity e) { addsBatch += r.get<Stunned>(e).turns; });
    t.single.onAdd<Stunned>([&](ecs::Registry& r, Entity e) { addsSingle += r.get<Stunned>(e).turns; });
    t.batch.onRemove<Stunned>([&](ecs::Registry& r, Entity e) { removesBatch += r.get<Stunned>(e).turns; });
    t.single.onRemove<Stunned>([&](ecs::Registry& r, Entity e) { removesSingle += r.get<Stunned>(e).turns; });
    t.batch.trackChanges<Stunned>();
    t.single.trackChanges<Stunned>();

    // Every entity (destroyed ones included, and each listed twice): the archetypes move whole.
    std::vector<Entity> list = t.all;
    list.insert(list.end(), t.all.begin(), t.all.end());
    const std::size_t added = t.batch.emplaceAll<Stunned>(list, Stunned{2});
    std::size_t expected = 0;
    for (Entity e : list)
        if (t.single.valid(e) && !t.single.has<Stunned>(e)) {
            t.single.emplace<Stunned>(e, Stunned{2});
            ++expected;
        }
    EXPECT_EQ(added, expected);
    EXPECT_EQ(snapshot(t.batch, t.all), snapshot(t.single, t.all));
    EXPECT_EQ(addsBatch, addsSingle);
    auto changedBatch = t.batch.takeChanged<Stunned>(), changedSingle = t.single.takeChanged<Stunned>();
    std::sort(changedBatch.begin(), changedBatch.end(), [](Entity a, Entity b) { return a.index < b.index; });
    std::sort(changedSingle.begin(), changedSingle.end(), [](Entity a, Entity b) { return a.index < b.index; });
    EXPECT_EQ(changedBatch, changedSingle);

    // A shuffled half: row by row.
    std::vector<Entity> half;
    for (std::size_t i = 0; i < t.all.size(); i += 2) half.push_back(t.all[i]);
    std::shuffle(half.begin(), half.end(), std::mt19937(5));
    const std::size_t removed = t.batch.removeAll<Stunned>(half);
    std::size_t expectedRemoved = 0;
    for (Entity e : half) expectedRemoved += t.single.remove<Stunned>(e) ? 1 : 0;
    EXPECT_EQ(removed, expectedRemoved);
    EXPECT_EQ(snapshot(t.batch, t.all), snapshot(t.single, t.all));
    EXPECT_EQ(removesBatch, removesSingle);

    // The rest, whole again; then a Sparse component both ways.
    std::size_t stillStunned = 0;
    for (Entity e : t.all) stillStunned += t.single.has<Stunned>(e) ? 1 : 0;
    EXPECT_GT(stillStunned, 100u);
    EXPECT_EQ(t.batch.removeAll<Stunned>(t.all), stillStunned);
    for (Entity e : t.all) t.single.remove<Stunned>(e);
    EXPECT_EQ(snapshot(t.batch, t.all), snapshot(t.single, t.all));
    const std::size_t marked = t.batch.emplaceAll<Marked>(half, Marked{7});
    for (Entity e : half)
        if (t.single.valid(e)) t.single.emplace<Marked>(e, Marked{7});
    EXPECT_EQ(snapshot(t.batch, t.all), snapshot(t.single, t.all));
    EXPECT_EQ(t.batch.removeAll<Marked>(t.all), marked);
    for (Entity e : t.all) t.single.remove<Marked>(e);
    EXPECT_EQ(snapshot(t.batch, t.all), snapshot(t.single, t.all));
    EXPECT_EQ(removesBatch, removesSingle);
}

TEST(RegistryBatchTest, BlockMovesKeepRowsAndQueriesConsistent) {
    ecs::Registry r;
    std::vector<Entity> es;
    for (int i = 0; i < 1000; ++i) es.push_back(r.create(Position{float(i)}, Velocity{float(i), 0, 0}));
    EXPECT_EQ(r.emplaceAll<Stunned>(es, Stunned{1}), 1000u);
    std::size_t seen = 0;
    r.each<Position, Velocity, Stunned>([&](Entity e, Position& p, Velocity& v, Stunned& s) {
        EXPECT_EQ(p.x, v.x);
        EXPECT_EQ(p.x, float(e.index));
        EXPECT_EQ(s.turns, 1);
        ++seen;
    });
    EXPECT_EQ(seen, 1000u);
    // Individual operations after a block move find every entity where its record says.
    r.remove<Stunned>(es[10]);
    r.destroy(es[20]);
    EXPECT_FALSE(r.has<Stunned>(es[10]));
    EXPECT_EQ(r.get<Position>(es[999]).x, 999.0f);
    EXPECT_EQ(r.removeAll<Stunned>(es), 998u);
    seen = 0;
    r.each<Position, Velocity>([&](Entity e, Position& p, Velocity&) {
        EXPECT_EQ(p.x, float(e.index));
        ++seen;
    });
    EXPECT_EQ(seen, 999u);
}
