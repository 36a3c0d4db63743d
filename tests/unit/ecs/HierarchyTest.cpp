#include <gtest/gtest.h>

#include <cmath>

#include <facet/ecs/Hierarchy.hpp>

using namespace facet;
using ecs::Entity;

namespace {
bool near(const vec3& a, const vec3& b, float eps = 1e-5f) { return glm::length(a - b) < eps; }
}  // namespace

TEST(HierarchyTest, WorldTransformComposesParentThenChild) {
    ecs::Registry r;
    const Entity parent = r.create(), child = r.create();
    r.emplace<ecs::Transform>(parent, ecs::Transform{vec3(1, 0, 0), glm::angleAxis(kPi / 2, vec3(0, 1, 0)), vec3(2.0f)});
    r.emplace<ecs::Transform>(child, ecs::Transform{vec3(0, 0, -1), quat(1, 0, 0, 0), vec3(1.0f)});
    ASSERT_TRUE(ecs::setParent(r, child, parent));
    EXPECT_EQ(ecs::updateWorldTransforms(r), 2u);
    // Child at local -Z, scaled by 2, rotated 90 degrees about +Y (-Z -> -X), then moved by +X.
    const vec3 p = vec3(r.get<ecs::WorldTransform>(child).matrix[3]);
    EXPECT_TRUE(near(p, vec3(1 - 2, 0, 0))) << p.x << " " << p.y << " " << p.z;
}

TEST(HierarchyTest, SetParentRefusesCyclesAndStaleIds) {
    ecs::Registry r;
    const Entity a = r.create(), b = r.create(), c = r.create();
    ASSERT_TRUE(ecs::setParent(r, b, a));
    ASSERT_TRUE(ecs::setParent(r, c, b));
    EXPECT_FALSE(ecs::setParent(r, a, c)) << "a -> c -> b -> a would be a cycle";
    EXPECT_FALSE(ecs::setParent(r, a, a));
    const Entity dead = r.create();
    r.destroy(dead);
    EXPECT_FALSE(ecs::setParent(r, a, dead));
    EXPECT_EQ(ecs::parentOf(r, c), b);
    EXPECT_TRUE(ecs::setParent(r, c, ecs::kNullEntity));
    EXPECT_EQ(ecs::parentOf(r, c), ecs::kNullEntity);
}

TEST(HierarchyTest, DestroyRecursiveRemovesTheSubtreeOnly) {
    ecs::Registry r;
    const Entity root = r.create(), a = r.create(), b = r.create(), other = r.create();
    ecs::setParent(r, a, root);
    ecs::setParent(r, b, a);
    ecs::destroyRecursive(r, root);
    EXPECT_FALSE(r.valid(root));
    EXPECT_FALSE(r.valid(a));
    EXPECT_FALSE(r.valid(b));
    EXPECT_TRUE(r.valid(other));
}

TEST(HierarchyTest, ChildOfADestroyedParentBecomesARoot) {
    ecs::Registry r;
    const Entity p = r.create(), c = r.create();
    r.emplace<ecs::Transform>(p, ecs::Transform{vec3(5, 0, 0)});
    r.emplace<ecs::Transform>(c, ecs::Transform{vec3(0, 1, 0)});
    ecs::setParent(r, c, p);
    r.destroy(p);
    ecs::updateWorldTransforms(r);
    EXPECT_TRUE(near(vec3(r.get<ecs::WorldTransform>(c).matrix[3]), vec3(0, 1, 0)));
}

TEST(HierarchyTest, NonFiniteTransformsMarkTheirWholeSubtreeNonFinite) {
    ecs::Registry r;
    const Entity p = r.create(), c = r.create();
    r.emplace<ecs::Transform>(p, ecs::Transform{vec3(NAN, 0, 0)});
    r.emplace<ecs::Transform>(c, ecs::Transform{vec3(0, 2, 0)});
    ecs::setParent(r, c, p);
    const ecs::Entity sibling = r.create();
    r.emplace<ecs::Transform>(sibling, ecs::Transform{vec3(0, 3, 0)});
    ecs::updateWorldTransforms(r);
    EXPECT_FALSE(isFinite(r.get<ecs::WorldTransform>(p).matrix));
    EXPECT_FALSE(isFinite(r.get<ecs::WorldTransform>(c).matrix)) << "children of a broken parent are not drawn";
    EXPECT_TRUE(near(vec3(r.get<ecs::WorldTransform>(sibling).matrix[3]), vec3(0, 3, 0)));
}

TEST(HierarchyTest, PlainDestroyUnlinksAndOrphansBecomeRoots) {
    ecs::Registry r;
    const Entity p = r.create(), a = r.create(), b = r.create(), c = r.create(), grandchild = r.create();
    for (Entity e : {p, a, b, c, grandchild}) r.emplace<ecs::Transform>(e, ecs::Transform{vec3(1, 0, 0)});
    ecs::setParent(r, a, p);
    ecs::setParent(r, b, p);
    ecs::setParent(r, c, p);
    ecs::setParent(r, grandchild, b);
    ecs::updateWorldTransforms(r);
    EXPECT_TRUE(near(vec3(r.get<ecs::WorldTransform>(grandchild).matrix[3]), vec3(3, 0, 0)));
    r.destroy(b);  // middle sibling
    EXPECT_EQ(ecs::childrenOf(r, p).size(), 2u);
    EXPECT_EQ(r.get<ecs::Hierarchy>(p).childCount, 2u);
    EXPECT_EQ(ecs::parentOf(r, grandchild), ecs::kNullEntity);
    ecs::updateWorldTransforms(r);
    EXPECT_TRUE(near(vec3(r.get<ecs::WorldTransform>(grandchild).matrix[3]), vec3(1, 0, 0))) << "re-propagated as a root";
}

TEST(HierarchyTest, ReparentingMovesTheWholeSubtree) {
    ecs::Registry r;
    const Entity a = r.create(), b = r.create(), child = r.create(), leaf = r.create();
    r.emplace<ecs::Transform>(a, ecs::Transform{vec3(10, 0, 0)});
    r.emplace<ecs::Transform>(b, ecs::Transform{vec3(0, 10, 0)});
    r.emplace<ecs::Transform>(child, ecs::Transform{vec3(1, 0, 0)});
    r.emplace<ecs::Transform>(leaf, ecs::Transform{vec3(0, 0, 1)});
    ecs::setParent(r, child, a);
    ecs::setParent(r, leaf, child);
    ecs::updateWorldTransforms(r);
    EXPECT_TRUE(near(vec3(r.get<ecs::WorldTransform>(leaf).matrix[3]), vec3(11, 0, 1)));
    ecs::setParent(r, child, b);
    EXPECT_EQ(ecs::childrenOf(r, a).size(), 0u);
    ecs::updateWorldTransforms(r);
    EXPECT_TRUE(near(vec3(r.get<ecs::WorldTransform>(leaf).matrix[3]), vec3(1, 10, 1)));
    r.patch<ecs::Transform>(b, [](ecs::Transform& t) { t.translation.y = 20; });
    EXPECT_EQ(ecs::updateWorldTransforms(r), 3u) << "only b's subtree is recomputed";
    EXPECT_TRUE(near(vec3(r.get<ecs::WorldTransform>(leaf).matrix[3]), vec3(1, 20, 1)));
    EXPECT_EQ(ecs::updateWorldTransforms(r), 0u) << "nothing changed";
}
