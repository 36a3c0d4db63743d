// Input: edges seen exactly once by fixed-step systems whatever the number of steps per frame (Bevy issue
// #6183), frame edges for frame systems, taps shorter than a frame, actions and axes from an input map, the
// map's and the input script's errors, and fixed-step pose interpolation.
#include <gtest/gtest.h>

#include <memory>

#include <facet/ecs/Components.hpp>
#include <facet/ecs/Hierarchy.hpp>
#include <facet/runtime/Engine.hpp>
#include <facet/runtime/Input.hpp>
#include <facet/runtime/InputScript.hpp>

using namespace facet;
using runtime::InputEvent;
using runtime::Key;

namespace {

// Steps of 1/16 s and frame times in sixteenths, so the accumulator is exact in binary floating point.
constexpr double kStep = 1.0 / 16.0;

struct Counts {
    int fixedPresses = 0, fixedReleases = 0, fixedSteps = 0, framePresses = 0;
    bool fixedSawDown = false;
};

std::unique_ptr<runtime::Engine> countingEngine(Counts& counts) {
    auto engine = std::make_unique<runtime::Engine>(runtime::EngineSettings{.fixedTimestep = kStep, .maxFixedStepsPerFrame = 8});
    engine->addFixedSystem("count", [&](ecs::Registry& r, double) {
        const auto& in = r.context<runtime::Input>();
        EXPECT_TRUE(in.inFixedStep());
        counts.fixedPresses += in.presses(control(Key::Space));
        counts.fixedReleases += in.released(Key::Space) ? 1 : 0;
        counts.fixedSawDown |= in.down(Key::Space);
        ++counts.fixedSteps;
    });
    engine->addFrameSystem("frame", [&](ecs::Registry& r, double) {
        const auto& in = r.context<runtime::Input>();
        EXPECT_FALSE(in.inFixedStep());
        counts.framePresses += in.presses(control(Key::Space));
    });
    return engine;
}

// One frame as the App runs it: new frame, the frame's events, then the update.
void frame(runtime::Engine& engine, double seconds, std::initializer_list<InputEvent> events = {}) {
    auto& in = engine.registry().context<runtime::Input>();
    in.beginFrame();
    for (const InputEvent& e : events) in.apply(e);
    engine.update(seconds);
}

const InputEvent kPress = InputEvent::press(control(Key::Space));
const InputEvent kRelease = InputEvent::release(control(Key::Space));

}  // namespace

// Bevy #6183: a press in a frame that runs no fixed step must reach the next step, once.
TEST(InputTest, APressInAFrameWithNoFixedStepReachesTheNextStepOnce) {
    Counts counts;
    auto owned = countingEngine(counts);
    runtime::Engine& engine = *owned;
    frame(engine, kStep / 2, {kPress});  // no step this frame
    EXPECT_EQ(counts.fixedSteps, 0);
    EXPECT_EQ(counts.fixedPresses, 0);
    EXPECT_EQ(counts.framePresses, 1);
    frame(engine, kStep * 3);  // the half step carried over + 3: three steps
    EXPECT_EQ(counts.fixedSteps, 3);
    EXPECT_EQ(counts.fixedPresses, 1);
    EXPECT_EQ(counts.framePresses, 1) << "a frame system sees the press in its own frame only";
}

// ... and a press in a frame that runs three steps is seen by the first of them only.
TEST(InputTest, APressInAFrameWithThreeFixedStepsIsSeenOnce) {
    Counts counts;
    auto owned = countingEngine(counts);
    runtime::Engine& engine = *owned;
    frame(engine, kStep * 3, {kPress});
    EXPECT_EQ(counts.fixedSteps, 3);
    EXPECT_EQ(counts.fixedPresses, 1);
    EXPECT_TRUE(counts.fixedSawDown);
    frame(engine, kStep * 3);
    EXPECT_EQ(counts.fixedPresses, 1);
    EXPECT_EQ(counts.fixedReleases, 0);
    frame(engine, kStep, {kRelease});
    EXPECT_EQ(counts.fixedReleases, 1);
}

// A tap shorter than a frame: both edges reach the fixed step (and the frame), though the key is up again.
TEST(InputTest, ATapInsideOneFrameGivesBothEdgesOnce) {
    Counts counts;
    auto owned = countingEngine(counts);
    runtime::Engine& engine = *owned;
    frame(engine, kStep / 4, {kPress, kRelease});
    frame(engine, kStep / 4);
    EXPECT_EQ(counts.fixedSteps, 0);
    frame(engine, kStep * 2);
    EXPECT_EQ(counts.fixedSteps, 2);
    EXPECT_EQ(counts.fixedPresses, 1);
    EXPECT_EQ(counts.fixedReleases, 1);
    EXPECT_FALSE(counts.fixedSawDown);
    EXPECT_EQ(counts.framePresses, 1);
}

// Two presses (press, release, press) between steps are two presses, not one; key repeat is no press.
TEST(InputTest, EveryPressIsCountedAndRepeatsAreNot) {
    Counts counts;
    auto owned = countingEngine(counts);
    runtime::Engine& engine = *owned;
    frame(engine, kStep / 2, {kPress, kPress, kRelease, kPress});
    frame(engine, kStep / 2);
    EXPECT_EQ(counts.fixedPresses, 2);
    EXPECT_EQ(counts.fixedReleases, 1);
    EXPECT_EQ(counts.framePresses, 2);
}

TEST(InputTest, MouseMotionAccumulatesUntilTheNextStep) {
    runtime::Engine engine({.fixedTimestep = kStep});
    std::vector<vec2> seen;
    engine.addFixedSystem("look", [&](ecs::Registry& r, double) { seen.push_back(r.context<runtime::Input>().mouseDelta()); });
    frame(engine, kStep / 2, {InputEvent::mouseMove({10, 10})});  // the first position gives no motion
    frame(engine, kStep / 4, {InputEvent::mouseMove({14, 7})});
    frame(engine, kStep / 4, {InputEvent::mouseMove({20, 7})});  // completes a step
    frame(engine, kStep, {InputEvent::mouseMove({20, 9})});
    ASSERT_EQ(seen.size(), 2u);
    EXPECT_EQ(seen[0], vec2(10, -3));
    EXPECT_EQ(seen[1], vec2(0, 2));
    const auto& in = engine.registry().context<runtime::Input>();
    EXPECT_EQ(in.mousePosition(), vec2(20, 9));
    EXPECT_EQ(in.mouseDelta(), vec2(0, 2)) << "outside a step: this frame's motion";
}

TEST(InputTest, ReleaseAllProducesReleaseEdgesAndRestsTheSticks) {
    runtime::Input in;
    in.apply(kPress);
    in.apply(InputEvent::gamepadAxisMove(0, runtime::GamepadAxis::LeftX, 0.7f));
    in.beginFrame();
    in.releaseAll();
    EXPECT_FALSE(in.down(Key::Space));
    EXPECT_TRUE(in.released(Key::Space));
    EXPECT_EQ(in.gamepadAxis(0, runtime::GamepadAxis::LeftX), 0.0f);
    EXPECT_EQ(in.gamepadAxis(0, runtime::GamepadAxis::RightTrigger), -1.0f);
}

TEST(InputTest, HostileEventsAreIgnored) {
    runtime::Input in;
    in.apply(InputEvent::press(runtime::Control{}));  // no control
    in.apply(InputEvent::press(runtime::Control{60000}));
    in.apply(InputEvent::mouseMove({NAN, 1.0f}));
    in.apply(InputEvent::scroll({INFINITY, 0.0f}));
    in.apply(InputEvent::gamepadAxisMove(9, runtime::GamepadAxis::LeftX, 1.0f));
    in.apply(InputEvent::gamepadAxisMove(0, runtime::GamepadAxis::LeftX, NAN));
    in.apply(InputEvent::gamepadAxisMove(0, runtime::GamepadAxis::LeftY, 7.0f));
    EXPECT_EQ(in.mousePosition(), vec2(0.0f));
    EXPECT_EQ(in.wheel(), vec2(0.0f));
    EXPECT_EQ(in.gamepadAxis(0, runtime::GamepadAxis::LeftX), 0.0f);
    EXPECT_EQ(in.gamepadAxis(0, runtime::GamepadAxis::LeftY), 1.0f) << "clamped to the axis's range";
    EXPECT_FALSE(in.down(runtime::Control{60000}));
}

TEST(InputMapTest, EveryControlNameRoundTrips) {
    for (std::uint16_t i = 0; i < runtime::kControlCount; ++i) {
        const runtime::Control c{i};
        const std::string name = runtime::controlName(c);
        const auto parsed = runtime::controlNamed(name);
        ASSERT_TRUE(parsed) << name;
        EXPECT_EQ(parsed->index, i) << name;
    }
    EXPECT_EQ(runtime::controlName(control(runtime::GamepadButton::DpadLeft, 1)), "Gamepad2.DpadLeft");
    EXPECT_FALSE(runtime::controlNamed("Gamepad5.A"));
    EXPECT_FALSE(runtime::controlNamed("Gamepad0.A"));
    EXPECT_FALSE(runtime::controlNamed("Mouse.Fourth"));
    EXPECT_FALSE(runtime::controlNamed("space")) << "names are case-sensitive";
}

TEST(InputMapTest, ActionsAndAxesFromAMap) {
    auto map = runtime::parseInputMap(R"({
        "actions": { "jump": ["Space", "Gamepad.A"], "fire": ["Mouse.Left"] },
        "axes": { "moveX": [ { "negative": "A", "positive": "D" }, { "gamepadAxis": "LeftX", "deadZone": 0.2 } ],
                  "throttle": [ { "gamepadAxis": "RightTrigger", "deadZone": 0.0 } ],
                  "turn": [ { "gamepadAxis": "Gamepad2.RightX", "deadZone": 0.0, "scale": -0.5 } ] } })",
                                      "map.json");
    ASSERT_TRUE(map) << map.error().toString();
    runtime::Input in;
    in.setMap(*map);
    ASSERT_TRUE(in.actionId("jump"));
    EXPECT_FALSE(in.actionId("crouch"));
    EXPECT_FALSE(in.actionDown("crouch")) << "an unknown action reads as not pressed";
    in.apply(InputEvent::press(control(runtime::GamepadButton::A)));
    EXPECT_TRUE(in.actionDown("jump"));
    EXPECT_TRUE(in.actionPressed("jump"));
    EXPECT_FALSE(in.actionDown("fire"));
    in.apply(InputEvent::press(control(Key::D)));
    EXPECT_EQ(in.axis("moveX"), 1.0f);
    in.apply(InputEvent::press(control(Key::A)));
    EXPECT_EQ(in.axis("moveX"), 0.0f);
    in.apply(InputEvent::release(control(Key::A)));
    in.apply(InputEvent::release(control(Key::D)));
    // Dead zone 0.2: 0.1 reads 0, 0.6 reads (0.6 - 0.2) / 0.8 = 0.5, -1 reads -1.
    in.apply(InputEvent::gamepadAxisMove(0, runtime::GamepadAxis::LeftX, 0.1f));
    EXPECT_EQ(in.axis("moveX"), 0.0f);
    in.apply(InputEvent::gamepadAxisMove(0, runtime::GamepadAxis::LeftX, 0.6f));
    EXPECT_NEAR(in.axis("moveX"), 0.5f, 1e-6f);
    in.apply(InputEvent::gamepadAxisMove(0, runtime::GamepadAxis::LeftX, -1.0f));
    EXPECT_NEAR(in.axis("moveX"), -1.0f, 1e-6f);
    in.apply(InputEvent::press(control(Key::D)));
    EXPECT_NEAR(in.axis("moveX"), 0.0f, 1e-6f) << "bindings sum";
    // A trigger rests at -1 (reads 0) and reads 1 when pulled.
    EXPECT_EQ(in.axis("throttle"), 0.0f);
    in.apply(InputEvent::gamepadAxisMove(0, runtime::GamepadAxis::RightTrigger, 0.0f));
    EXPECT_NEAR(in.axis("throttle"), 0.5f, 1e-6f);
    // The second pad's stick, scaled by -0.5.
    in.apply(InputEvent::gamepadAxisMove(1, runtime::GamepadAxis::RightX, 1.0f));
    EXPECT_NEAR(in.axis("turn"), -0.5f, 1e-6f);
}

TEST(InputMapTest, ErrorsNameTheFileAndTheField) {
    struct Case {
        const char* json;
        const char* field;
    } cases[] = {
        {R"({"actions": {"jump": ["Space", "Spcae"]}})", "/actions/jump/1"},
        {R"({"actions": {"jump": "Space"}})", "/actions/jump"},
        {R"({"axes": {"x": [{"negative": "A"}, {"gamepadAxis": "LeftZ"}]}})", "/axes/x/1/gamepadAxis"},
        {R"({"axes": {"x": [{"gamepadAxis": "LeftX", "deadZone": 1.5}]}})", "/axes/x/0/deadZone"},
        {R"({"axes": {"x": [{"gamepadAxis": "LeftX", "positive": "D"}]}})", "/axes/x/0"},
        {R"({"axes": {"x": [{"gamepadAxis": "LeftX", "sensitivity": 2}]}})", "/axes/x/0/sensitivity"},
        {R"({"axis": {}})", "/axis"},
        {R"([1, 2])", ""},
        {R"({"actions": )", ""},
    };
    for (const Case& c : cases) {
        auto map = runtime::parseInputMap(c.json, "controls.json");
        ASSERT_FALSE(map) << c.json;
        EXPECT_EQ(map.error().file, "controls.json");
        EXPECT_EQ(map.error().field, c.field) << c.json << ": " << map.error().toString();
    }
    auto missing = runtime::loadInputMap("/nonexistent/controls.json");
    ASSERT_FALSE(missing);
    EXPECT_NE(missing.error().toString().find("/nonexistent/controls.json"), std::string::npos);
}

TEST(InputScriptTest, EventsPlayIntoTheFramesThatCoverTheirTimes) {
    auto script = runtime::parseInputScript(R"({
        "events": [ { "time": 0.0, "press": "Right" },
                    { "time": 0.10, "tap": "Space" },
                    { "time": 0.10, "mouse": [320, 180] },
                    { "time": 0.25, "release": "Right" },
                    { "time": 0.30, "gamepadAxis": "LeftY", "value": -0.5 },
                    { "time": 0.30, "wheel": [0, -1] } ],
        "quitAt": 0.5 })",
                                            "play.json");
    ASSERT_TRUE(script) << script.error().toString();
    EXPECT_EQ(script->events.size(), 7u) << "a tap is a press and a release";
    runtime::InputScriptPlayer player(*script);
    runtime::Input in;
    // Frames of 1/16 s: [0, 0.0625) gets the press, [0.0625, 0.125) the tap and the cursor, ...
    in.beginFrame();
    player.playUntil(0.0625, in);
    EXPECT_TRUE(in.down(Key::Right));
    EXPECT_FALSE(in.pressed(Key::Space));
    in.beginFrame();
    player.playUntil(0.125, in);
    EXPECT_TRUE(in.pressed(Key::Space));
    EXPECT_TRUE(in.released(Key::Space));
    EXPECT_EQ(in.mousePosition(), vec2(320, 180));
    in.beginFrame();
    player.playUntil(0.3125, in);
    EXPECT_FALSE(in.down(Key::Right));
    EXPECT_EQ(in.gamepadAxis(0, runtime::GamepadAxis::LeftY), -0.5f);
    EXPECT_EQ(in.wheel(), vec2(0, -1));
    EXPECT_FALSE(player.finished(0.4375));
    EXPECT_TRUE(player.finished(0.5));
}

TEST(InputScriptTest, ErrorsNameTheEvent) {
    struct Case {
        const char* json;
        const char* field;
    } cases[] = {
        {R"({"events": [{"time": 1.0, "press": "A"}, {"time": 0.5, "press": "B"}]})", "/events/1/time"},
        {R"({"events": [{"press": "A"}]})", "/events/0/time"},
        {R"({"events": [{"time": 0, "press": "Banana"}]})", "/events/0/press"},
        {R"({"events": [{"time": 0, "press": "A", "release": "A"}]})", "/events/0"},
        {R"({"events": [{"time": 0}]})", "/events/0"},
        {R"({"events": [{"time": 0, "mouse": [1]}]})", "/events/0/mouse"},
        {R"({"events": [{"time": 0, "gamepadAxis": "LeftX", "value": 3}]})", "/events/0/value"},
        {R"({"events": [{"time": -1, "tap": "A"}]})", "/events/0/time"},
        {R"({"events": [], "quitAt": "soon"})", "/quitAt"},
        {R"({"events": {}})", "/events"},
        {R"({"event": []})", "/event"},
    };
    for (const Case& c : cases) {
        auto script = runtime::parseInputScript(c.json, "play.json");
        ASSERT_FALSE(script) << c.json;
        EXPECT_EQ(script.error().file, "play.json");
        EXPECT_EQ(script.error().field, c.field) << c.json << ": " << script.error().toString();
    }
}

// Fixed steps at 1/16 s move an entity 1 m per step; frames of 1/32 s show it halfway between the last two
// stepped poses, and never beyond the last one.
TEST(InterpolationTest, EntitiesAreShownBetweenTheirLastTwoSteppedPoses) {
    runtime::Engine engine({.fixedTimestep = kStep});
    auto& r = engine.registry();
    const ecs::Entity smooth = r.create(ecs::Transform{}, ecs::InterpolateTransform{});
    const ecs::Entity stepped = r.create(ecs::Transform{});
    const ecs::Entity child = r.create(ecs::Transform{vec3(0, 1, 0)});
    ecs::setParent(r, child, smooth);
    engine.addFixedSystem("move", [&](ecs::Registry& reg, double) {
        for (ecs::Entity e : {smooth, stepped}) reg.patch<ecs::Transform>(e, [](ecs::Transform& t) { t.translation.x += 1.0f; });
    });
    std::vector<float> shown, raw;
    for (int i = 0; i < 6; ++i) {
        engine.update(kStep / 2);
        shown.push_back(r.get<ecs::Transform>(smooth).translation.x);
        raw.push_back(r.get<ecs::Transform>(stepped).translation.x);
    }
    // Steps run on frames 2, 4, 6: the stepped entity jumps, the interpolated one glides 0.5 m per frame.
    EXPECT_EQ(raw, (std::vector<float>{0, 1, 1, 2, 2, 3}));
    EXPECT_EQ(shown, (std::vector<float>{0, 0, 0.5f, 1, 1.5f, 2}));
    EXPECT_EQ(engine.registry().get<ecs::WorldTransform>(child).matrix[3], vec4(2, 1, 0, 1)) << "children follow the shown pose";
    // The next step starts from the stepped pose (3), not the shown one (2.5).
    engine.update(kStep / 2);
    engine.update(kStep / 2);
    EXPECT_EQ(r.get<ecs::Transform>(smooth).translation.x, 3.0f);
    EXPECT_EQ(r.get<ecs::Transform>(stepped).translation.x, 4.0f);
}

TEST(InterpolationTest, AFrameSystemThatMovesTheEntityTeleportsIt) {
    runtime::Engine engine({.fixedTimestep = kStep});
    auto& r = engine.registry();
    const ecs::Entity e = r.create(ecs::Transform{}, ecs::InterpolateTransform{});
    bool teleport = false;
    engine.addFixedSystem("move", [&](ecs::Registry& reg, double) { reg.patch<ecs::Transform>(e, [](ecs::Transform& t) { t.translation.x += 1.0f; }); });
    engine.addFrameSystem("teleport", [&](ecs::Registry& reg, double) {
        if (teleport) reg.patch<ecs::Transform>(e, [](ecs::Transform& t) { t.translation = vec3(100, 0, 0); });
        teleport = false;
    });
    engine.update(kStep);
    engine.update(kStep / 2);  // shown halfway between 0 and 1
    teleport = true;
    engine.update(kStep / 2);  // a step (to 2), then the teleport
    EXPECT_EQ(r.get<ecs::Transform>(e).translation.x, 100.0f);
    engine.update(kStep);      // steps from the teleported pose, not from a blend
    EXPECT_EQ(r.get<ecs::InterpolateTransform>(e).current.translation.x, 101.0f);
    EXPECT_EQ(r.get<ecs::Transform>(e).translation.x, 100.0f) << "shown: alpha 0 after the step, the pose before it";
}

TEST(TimeTest, TheClockResourceFollowsTheEngine) {
    runtime::Engine engine({.fixedTimestep = kStep});
    std::vector<double> stepStarts;
    engine.addFixedSystem("t", [&](ecs::Registry& r, double) { stepStarts.push_back(r.context<runtime::Time>().elapsed); });
    engine.update(kStep * 2.5);
    const auto& t = engine.registry().context<runtime::Time>();
    EXPECT_EQ(t.frame, 1u);
    EXPECT_EQ(t.frameSeconds, kStep * 2.5);
    EXPECT_EQ(t.stepsThisFrame, 2);
    EXPECT_EQ(t.elapsed, kStep * 2);
    EXPECT_EQ(t.alpha, 0.5);
    EXPECT_EQ(stepStarts, (std::vector<double>{0.0, kStep}));
}
