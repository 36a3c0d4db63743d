// The editor's undo machinery on a bare registry (no GL, so it also runs under the sanitizers): edits recorded as
// entity states, undo and redo through deletes and re-creations (the id aliases), merging, sibling order, and
// Play's capture and restore. Non-trivial components (Name holds a std::string) exercise the type-erased copies.
#include <gtest/gtest.h>

#include <facet/ecs/Components.hpp>
#include <facet/ecs/Hierarchy.hpp>
#include <facet/editor/History.hpp>

#include "SceneEdits.hpp"

namespace facet::editor {
namespace {

ecs::Entity make(ecs::Registry& r, const std::string& name, glm::vec3 at = glm::vec3(0.0f)) {
    const ecs::Entity e = r.create();
    r.emplace<ecs::Name>(e, ecs::Name{name});
    r.emplace<ecs::Transform>(e, ecs::Transform{at});
    return e;
}

ecs::Entity named(ecs::Registry& r, const std::string& name) {
    ecs::Entity found;
    r.each<ecs::Name>([&](ecs::Entity e, const ecs::Name& n) {
        if (n.value == name) found = e;
    });
    return found;
}

std::vector<std::string> childNames(ecs::Registry& r, ecs::Entity e) {
    std::vector<std::string> names;
    for (ecs::Entity c : ecs::childrenOf(r, e)) names.push_back(r.get<ecs::Name>(c).value);
    return names;
}

TEST(HistoryTest, AnEditUndoesAndRedoesExactly) {
    ecs::Registry r;
    History h(r);
    const ecs::Entity e = make(r, "a", {1, 2, 3});
    EditRecorder rec(h, r, "Move");
    rec.touch(e);
    r.patch<ecs::Transform>(e, [](ecs::Transform& t) { t.translation = glm::vec3(4, 5, 6); });
    r.emplace<ecs::Light>(e);
    rec.commit();
    ASSERT_TRUE(h.canUndo());
    EXPECT_TRUE(h.dirty());
    h.undo();
    EXPECT_EQ(r.get<ecs::Transform>(e).translation, glm::vec3(1, 2, 3));
    EXPECT_FALSE(r.has<ecs::Light>(e)) << "a component the edit added is removed by its undo";
    EXPECT_FALSE(h.dirty());
    h.redo();
    EXPECT_EQ(r.get<ecs::Transform>(e).translation, glm::vec3(4, 5, 6));
    EXPECT_TRUE(r.has<ecs::Light>(e));
}

TEST(HistoryTest, DeletesUndoThroughReCreationsAndOlderEditsFollowTheNewIds) {
    ecs::Registry r;
    History h(r);
    const ecs::Entity e = make(r, "a");
    {
        EditRecorder rec(h, r, "Rename");
        rec.touch(e);
        r.get<ecs::Name>(e).value = "renamed";
        rec.commit();
    }
    deleteSubtrees(r, h, {e});
    EXPECT_FALSE(r.valid(e));
    for (int round = 0; round < 3; ++round) {  // undo the delete, redo it, again: new ids each time
        h.undo();
        const ecs::Entity back = named(r, "renamed");
        ASSERT_FALSE(back.isNull());
        EXPECT_EQ(h.resolve(e), back) << "the recorded id resolves to the live one";
        EXPECT_EQ(h.recordedId(back), e);
        h.redo();
        EXPECT_TRUE(named(r, "renamed").isNull());
    }
    h.undo();  // the delete
    h.undo();  // the rename, applied to the re-created entity
    EXPECT_FALSE(named(r, "a").isNull());
    h.redo();
    h.redo();
    EXPECT_TRUE(named(r, "a").isNull() && named(r, "renamed").isNull());
}

TEST(HistoryTest, ACreateRedoneAndEditedStillUndoesInOrder) {
    // The case an alias of the first id alone would get wrong: an edit recorded on the id a redo created.
    ecs::Registry r;
    History h(r);
    const ecs::Entity made = createEntity(r, h, "new", ecs::kNullEntity);
    h.undo();
    h.redo();
    const ecs::Entity live = named(r, "new");
    {
        EditRecorder rec(h, r, "Move");
        rec.touch(live);
        r.get<ecs::Transform>(live).translation = glm::vec3(7, 0, 0);
        rec.commit();
    }
    h.undo();
    h.undo();
    EXPECT_TRUE(named(r, "new").isNull());
    h.redo();
    h.redo();
    const ecs::Entity again = named(r, "new");
    ASSERT_FALSE(again.isNull());
    EXPECT_EQ(r.get<ecs::Transform>(again).translation, glm::vec3(7, 0, 0));
    EXPECT_EQ(h.resolve(made), again);
}

TEST(HistoryTest, MergedEditsKeepTheFirstBeforeState) {
    ecs::Registry r;
    History h(r);
    const ecs::Entity e = make(r, "a");
    for (int step = 1; step <= 5; ++step) {
        EditRecorder rec(h, r, "Drag", "drag:a");
        rec.touch(e);
        r.get<ecs::Transform>(e).translation.x = float(step);
        rec.commit();
    }
    EXPECT_EQ(h.edits().size(), 1u);
    h.closeMerge();
    {
        EditRecorder rec(h, r, "Drag", "drag:a");
        rec.touch(e);
        r.get<ecs::Transform>(e).translation.x = 10.0f;
        rec.commit();
    }
    EXPECT_EQ(h.edits().size(), 2u) << "a closed merge starts a new step";
    h.undo();
    EXPECT_EQ(r.get<ecs::Transform>(e).translation.x, 5.0f);
    h.undo();
    EXPECT_EQ(r.get<ecs::Transform>(e).translation.x, 0.0f);
}

TEST(HistoryTest, SubtreesComeBackWithTheirChildrenInOrder) {
    ecs::Registry r;
    History h(r);
    const ecs::Entity root = make(r, "root");
    for (const char* n : {"c", "b", "a"}) ecs::setParent(r, make(r, n), root);  // setParent prepends: a, b, c
    ASSERT_EQ(childNames(r, root), (std::vector<std::string>{"a", "b", "c"}));
    ecs::setParent(r, make(r, "grandchild"), named(r, "b"));
    deleteSubtrees(r, h, {root});
    EXPECT_TRUE(named(r, "grandchild").isNull());
    h.undo();
    EXPECT_EQ(childNames(r, named(r, "root")), (std::vector<std::string>{"a", "b", "c"}));
    EXPECT_EQ(childNames(r, named(r, "b")), std::vector<std::string>{"grandchild"});
    const auto copies = duplicateSubtrees(r, h, {named(r, "root")});
    ASSERT_EQ(copies.size(), 1u);
    EXPECT_EQ(childNames(r, copies[0]), (std::vector<std::string>{"a", "b", "c"}));
}

TEST(HistoryTest, ReparentingKeepsTheWorldTransformAndRefusesCyclesAndZeroScale) {
    ecs::Registry r;
    History h(r);
    const ecs::Entity parent = make(r, "parent", {1, 0, 0});
    r.get<ecs::Transform>(parent).rotation = glm::angleAxis(0.7f, glm::vec3(0, 1, 0));
    r.get<ecs::Transform>(parent).scale = glm::vec3(2.0f);
    const ecs::Entity child = make(r, "child", {0, 3, 0});
    ecs::updateWorldTransforms(r);
    const glm::mat4 world = r.get<ecs::WorldTransform>(child).matrix;
    ASSERT_TRUE(reparentKeepingWorld(r, h, child, parent));
    const glm::mat4 now = r.get<ecs::WorldTransform>(child).matrix;
    for (int c = 0; c < 4; ++c)
        for (int k = 0; k < 4; ++k) EXPECT_NEAR(now[c][k], world[c][k], 1e-5);
    EXPECT_FALSE(reparentKeepingWorld(r, h, parent, child)) << "a cycle";
    const ecs::Entity flat = make(r, "flat");
    r.get<ecs::Transform>(flat).scale = glm::vec3(1, 0, 1);
    ecs::updateWorldTransforms(r);
    EXPECT_FALSE(reparentKeepingWorld(r, h, child, flat)) << "no local transform keeps the pose under a zero scale";
    EXPECT_EQ(h.edits().size(), 1u) << "refusals record nothing";
}

TEST(HistoryTest, PlayStateIsRestoredWhateverTheGameDid) {
    ecs::Registry r;
    History h(r);
    const ecs::Entity a = make(r, "a"), b = make(r, "b");
    ecs::setParent(r, b, a);
    const auto snapshot = captureWorld(r, h);
    // The game: destroys a (b becomes a root), spawns an entity, renames b and nests things the other way.
    r.destroy(a);
    make(r, "spawned");
    r.get<ecs::Name>(b).value = "changed";
    const ecs::Entity c = make(r, "c");
    ecs::setParent(r, c, b);
    restoreWorld(r, h, snapshot);
    EXPECT_TRUE(named(r, "spawned").isNull());
    EXPECT_TRUE(named(r, "c").isNull());
    const ecs::Entity a2 = named(r, "a");
    ASSERT_FALSE(a2.isNull());
    EXPECT_EQ(ecs::parentOf(r, named(r, "b")), a2);
    EXPECT_EQ(h.resolve(a), a2) << "the re-created entity is aliased for the history";
    std::size_t live = 0;
    r.eachEntity([&](ecs::Entity) { ++live; });
    EXPECT_EQ(live, 2u);
}

}  // namespace
}  // namespace facet::editor
