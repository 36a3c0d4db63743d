#include <gtest/gtest.h>

#include <facet/ecs/Components.hpp>
#include <facet/runtime/Engine.hpp>

using namespace facet;

TEST(EngineTest, FixedStepsFollowAccumulatedTimeAndSystemsRunInOrder) {
    runtime::Engine engine({.fixedTimestep = 0.01, .maxFixedStepsPerFrame = 8});
    std::vector<std::string> order;
    engine.addFixedSystem("a", [&](ecs::Registry&, double dt) {
        EXPECT_EQ(dt, 0.01);
        order.push_back("a");
    });
    engine.addFixedSystem("b", [&](ecs::Registry&, double) { order.push_back("b"); });
    engine.addFrameSystem("frame", [&](ecs::Registry&, double dt) { order.push_back("frame:" + std::to_string(int(dt * 1000))); });
    engine.update(0.025);  // two whole steps, 5 ms carried over
    EXPECT_EQ(engine.fixedStepCount(), 2u);
    EXPECT_EQ(order, (std::vector<std::string>{"a", "b", "a", "b", "frame:25"}));
    engine.update(0.005);  // the carried 5 ms completes a third step
    EXPECT_EQ(engine.fixedStepCount(), 3u);
    EXPECT_NEAR(engine.interpolationAlpha(), 0.0, 1e-9);
}

TEST(EngineTest, StallsDoNotSpiral) {
    runtime::Engine engine({.fixedTimestep = 0.01, .maxFixedStepsPerFrame = 4});
    engine.update(10.0);  // a 10 s hitch
    EXPECT_EQ(engine.fixedStepCount(), 4u);
    engine.update(0.0);
    EXPECT_LE(engine.fixedStepCount(), 5u);
    engine.update(-1.0);  // nonsense input is ignored
    engine.update(NAN);
    EXPECT_LE(engine.fixedStepCount(), 5u);
}

TEST(EngineTest, ByDefaultAStallRunsAtMostEightFixedSteps) {
    runtime::Engine engine;  // docs/architecture.md: at most 8 fixed steps per frame by default
    engine.update(10.0);
    EXPECT_EQ(engine.fixedStepCount(), 8u);
}

TEST(EngineTest, UpdatePropagatesTransformsForSystemsChanges) {
    runtime::Engine engine;
    const auto e = engine.registry().create();
    engine.registry().emplace<ecs::Transform>(e);
    engine.addFixedSystem("move", [&](ecs::Registry& r, double dt) {
        r.patch<ecs::Transform>(e, [&](ecs::Transform& t) { t.translation.x += float(dt); });
    });
    engine.update(1.0 / 60.0);
    EXPECT_NEAR(engine.registry().get<ecs::WorldTransform>(e).matrix[3].x, 1.0f / 60.0f, 1e-6f);
}

TEST(EngineTest, LoadSceneReportsMissingFiles) {
    runtime::Engine engine;
    auto r = engine.loadScene("/nonexistent/scene.json");
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().file, "/nonexistent/scene.json");
    ASSERT_TRUE(engine.loadScene("showcase"));
    EXPECT_GT(engine.registry().aliveCount(), 25u);
}

TEST(EngineTest, ParallelSystemsDeclareAccessAndShareAStage) {
    runtime::Engine engine({.fixedTimestep = 0.01, .maxFixedStepsPerFrame = 8, .threads = 2});
    const auto e = engine.registry().create(ecs::Transform{}, ecs::Light{});
    engine.addParallelSystem("spin", [&](ecs::Registry& r, double) {
        r.patch<ecs::Transform>(e, [](ecs::Transform& t) { t.translation.x += 1; });
    }).writes<ecs::Transform>();
    engine.addParallelSystem("dim", [&](ecs::Registry& r, double) { r.get<ecs::Light>(e).intensity *= 0.5f; }).writes<ecs::Light>();
    engine.addFixedSystem("serial", [](ecs::Registry&, double) {});
    EXPECT_EQ(engine.scheduler().stages(), (std::vector<std::vector<std::string>>{{"spin", "dim"}, {"serial"}}));
    engine.update(0.02);
    EXPECT_EQ(engine.registry().get<ecs::Transform>(e).translation.x, 2.0f);
    EXPECT_EQ(engine.registry().get<ecs::Light>(e).intensity, 25.0f);
    EXPECT_NEAR(engine.registry().get<ecs::WorldTransform>(e).matrix[3].x, 2.0f, 1e-6f);
}
