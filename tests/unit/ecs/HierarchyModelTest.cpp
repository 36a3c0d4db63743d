// Random create / destroy / destroyRecursive / reparent / move sequences against a std::map reference model of
// the hierarchy; the incremental transform propagation must agree with a full recomputation throughout.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>

#include <facet/ecs/Hierarchy.hpp>

using namespace facet;
using ecs::Entity;

TEST(HierarchyModelTest, RandomOperationsMatchTheReferenceModel) {
    ecs::Registry r;
    std::map<std::uint64_t, Entity> alive;
    std::map<std::uint64_t, std::uint64_t> parent;  // child -> parent (absent: root)
    std::mt19937 rng(2024);
    auto pick = [&]() { return std::next(alive.begin(), long(rng() % alive.size()))->second; };
    auto isAncestor = [&](std::uint64_t a, std::uint64_t of) {
        for (auto it = parent.find(of); it != parent.end(); it = parent.find(it->second))
            if (it->second == a) return true;
        return false;
    };
    auto subtree = [&](std::uint64_t root) {
        std::set<std::uint64_t> out{root};
        for (bool grew = true; grew;) {
            grew = false;
            for (auto& [c, p] : parent)
                if (out.count(p) && out.insert(c).second) grew = true;
        }
        return out;
    };
    std::size_t largest = 0;
    for (int step = 0; step < 4000; ++step) {
        largest = std::max(largest, alive.size());
        // Creation is three times as likely as each other operation so that the population grows to ~100 and
        // deep chains form; destroyRecursive keeps it bounded.
        int op = alive.size() < 3 ? 0 : int(rng() % 8);
        if (op >= 6) op = 0;
        if (op == 2 && rng() % 4 != 0) op = 3;  // recursive destruction removes a lot: make it rarer
        if (op == 0) {
            const Entity e = r.create(ecs::Transform{vec3(float(rng() % 7), 0.5f, -1.0f)});
            alive[e.packed()] = e;
        } else if (op == 1) {  // plain destroy: children become roots
            const Entity e = pick();
            r.destroy(e);
            for (auto it = parent.begin(); it != parent.end();) it = it->second == e.packed() ? parent.erase(it) : std::next(it);
            parent.erase(e.packed());
            alive.erase(e.packed());
        } else if (op == 2) {
            const Entity e = pick();
            for (std::uint64_t id : subtree(e.packed())) {
                alive.erase(id);
                parent.erase(id);
            }
            ecs::destroyRecursive(r, e);
        } else if (op == 3 || op == 4) {
            const Entity c = pick();
            const Entity p = rng() % 5 == 0 ? ecs::kNullEntity : pick();
            const bool cycle = !p.isNull() && (p == c || isAncestor(c.packed(), p.packed()));
            ASSERT_EQ(ecs::setParent(r, c, p), !cycle);
            if (!cycle) {
                if (p.isNull())
                    parent.erase(c.packed());
                else
                    parent[c.packed()] = p.packed();
            }
        } else {
            r.patch<ecs::Transform>(pick(), [&](ecs::Transform& t) { t.translation.y += 0.25f; });
        }
        ASSERT_EQ(r.aliveCount(), alive.size());
        for (auto& [id, e] : alive) {
            const auto it = parent.find(id);
            ASSERT_EQ(ecs::parentOf(r, e), it == parent.end() ? ecs::kNullEntity : alive.at(it->second)) << "step " << step;
        }
        if (step % 50 == 0) {
            ecs::updateWorldTransforms(r);
            std::map<std::uint64_t, mat4> incremental;
            for (auto& [id, e] : alive) incremental[id] = r.get<ecs::WorldTransform>(e).matrix;
            ecs::updateAllWorldTransforms(r);
            for (auto& [id, e] : alive)
                ASSERT_EQ(incremental[id], r.get<ecs::WorldTransform>(e).matrix) << "step " << step;
            for (auto& [id, e] : alive) {
                std::set<std::uint64_t> kids;
                for (Entity c : ecs::childrenOf(r, e)) kids.insert(c.packed());
                std::set<std::uint64_t> expected;
                for (auto& [c, p] : parent)
                    if (p == id) expected.insert(c);
                ASSERT_EQ(kids, expected) << "step " << step;
                const ecs::Hierarchy* h = r.tryGet<ecs::Hierarchy>(e);
                ASSERT_EQ(h ? h->childCount : 0u, expected.size()) << "step " << step;
            }
        }
    }
    EXPECT_GT(largest, 30u) << "the sequence must build a non-trivial hierarchy";
}
