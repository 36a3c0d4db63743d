#include <gtest/gtest.h>

#include <facet/ecs/Hierarchy.hpp>
#include <facet/ecs/Prefab.hpp>

using namespace facet;
using ecs::Entity;

TEST(PrefabTest, InstantiateCopiesTheSubtreeWithFreshLinks) {
    ecs::Registry r;
    const Entity root = r.create(ecs::Name{"lamp"}, ecs::Transform{vec3(1, 0, 0)});
    const Entity shade = r.create(ecs::Name{"shade"}, ecs::Transform{vec3(0, 1, 0)}, ecs::Light{});
    const Entity bulb = r.create(ecs::Name{"bulb"}, ecs::Transform{vec3(0, 0.5f, 0)});
    ecs::setParent(r, shade, root);
    ecs::setParent(r, bulb, shade);
    const Entity holder = r.create(ecs::Transform{vec3(10, 0, 0)});
    ecs::updateWorldTransforms(r);

    const Entity copy = ecs::instantiate(r, root, holder);
    ASSERT_TRUE(r.valid(copy));
    EXPECT_EQ(r.aliveCount(), 7u);
    EXPECT_EQ(r.get<ecs::Name>(copy).value, "lamp");
    EXPECT_EQ(ecs::parentOf(r, copy), holder);
    const auto kids = ecs::childrenOf(r, copy);
    ASSERT_EQ(kids.size(), 1u);
    EXPECT_NE(kids[0], shade);
    EXPECT_EQ(r.get<ecs::Name>(kids[0]).value, "shade");
    EXPECT_TRUE(r.has<ecs::Light>(kids[0]));
    ASSERT_EQ(ecs::childrenOf(r, kids[0]).size(), 1u);
    const Entity bulbCopy = ecs::childrenOf(r, kids[0])[0];
    ecs::updateWorldTransforms(r);
    EXPECT_EQ(vec3(r.get<ecs::WorldTransform>(bulbCopy).matrix[3]), vec3(11, 1.5f, 0));
    EXPECT_EQ(vec3(r.get<ecs::WorldTransform>(bulb).matrix[3]), vec3(1, 1.5f, 0)) << "the original is untouched";
    EXPECT_EQ(ecs::childrenOf(r, root).size(), 1u);
    EXPECT_EQ(ecs::instantiate(r, ecs::kNullEntity), ecs::kNullEntity);
}
