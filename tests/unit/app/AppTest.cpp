// The application layer headless: a scripted run is deterministic and ends where the script or the game says;
// hot reload replaces the scene, the input map and the shaders from disk, and a broken file keeps the last good
// state with an error that names the file.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <facet/ecs/Components.hpp>
#include <facet/render/gl/Gl.hpp>
#include <facet/runtime/App.hpp>

#include "GlTestContext.hpp"
#include "TempDir.hpp"

using namespace facet;

namespace {

std::string sceneWithCubes(int cubes) {
    std::string s = R"({"version": 1, "entities": [
        {"name": "Camera", "components": {"Transform": {"translation": [0, 0, 4]}, "Camera": {"aperture": 1.4, "shutter": 0.0333, "iso": 1600}}},
        {"name": "Sun", "components": {"Transform": {"rotation": [-0.382683, 0, 0, 0.923880]}, "Light": {"type": "directional", "intensity": 3}}})";
    for (int i = 0; i < cubes; ++i)
        s += R"(, {"name": "Cube )" + std::to_string(i) + R"(", "components": {"Transform": {"translation": [)" +
             std::to_string(i - cubes / 2) + R"(, 0, 0], "scale": [0.4, 0.4, 0.4]}, "MeshRenderer": {"mesh": "builtin:cube"}}})";
    return s + "]}";
}

// Rewrites a file and moves its modification time on, so a check in the same clock tick still sees a change.
void rewrite(const std::filesystem::path& p, const std::string& text) {
    const auto before = std::filesystem::exists(p) ? std::filesystem::last_write_time(p) : std::filesystem::file_time_type{};
    test::writeText(p, text);
    std::filesystem::last_write_time(p, std::max(std::filesystem::last_write_time(p), before + std::chrono::seconds(1)));
}

runtime::AppSettings headless(int width = 64, int height = 36) {
    test::pinTestPlatform();
    runtime::AppSettings s;
    s.context.kind = runtime::ContextKind::Headless;
    s.context.width = width;
    s.context.height = height;
    return s;
}

std::size_t countCubes(runtime::Engine& engine) {
    std::size_t n = 0;
    engine.registry().each<ecs::MeshRenderer>([&](ecs::Entity, const ecs::MeshRenderer&) { ++n; });
    return n;
}

double meanRed(const content::ImageRgba8& image) {
    double sum = 0.0;
    for (std::size_t i = 0; i < image.pixels.size(); i += 4) sum += image.pixels[i];
    return sum / double(image.pixels.size() / 4);
}

}  // namespace

TEST(AppTest, AScriptedRunIsDeterministicAndStopsAtQuitAt) {
    test::TempDir dir;
    rewrite(dir / "script.json", R"({"events": [{"time": 0.05, "tap": "Space"}], "quitAt": 0.25})");
    runtime::AppSettings s = headless();
    s.scene = "showcase";
    s.inputScript = (dir / "script.json").string();
    s.frameSeconds = 1.0 / 20.0;
    auto app = runtime::App::create(s);
    ASSERT_TRUE(app) << app.error().toString();
    int presses = 0, loads = 0;
    (*app)->engine().addFixedSystem("count", [&](ecs::Registry& r, double) { presses += r.context<runtime::Input>().presses(control(runtime::Key::Space)); });
    (*app)->onSceneLoaded([&](runtime::Engine&) { ++loads; });
    auto code = (*app)->run();
    ASSERT_TRUE(code) << code.error().toString();
    EXPECT_EQ(*code, 0);
    EXPECT_EQ((*app)->frameCount(), 5u) << "0.25 s of 1/20 s frames";
    EXPECT_NEAR((*app)->elapsedSeconds(), 0.25, 1e-9);
    EXPECT_EQ(presses, 1);
    EXPECT_EQ(loads, 1);
}

TEST(AppTest, AGameEndsTheRunWithItsExitCode) {
    runtime::AppSettings s = headless();
    s.frames = 100;
    auto app = runtime::App::create(s);
    ASSERT_TRUE(app) << app.error().toString();
    (*app)->engine().addFrameSystem("quit", [](ecs::Registry& r, double) {
        if (r.context<runtime::Time>().frame == 3) r.context<runtime::AppControl>().quit(7);
    });
    auto code = (*app)->run();
    ASSERT_TRUE(code) << code.error().toString();
    EXPECT_EQ(*code, 7);
    EXPECT_EQ((*app)->frameCount(), 3u);
}

TEST(AppTest, BadFilesFailCreationNamingTheFile) {
    test::TempDir dir;
    rewrite(dir / "controls.json", R"({"actions": {"jump": ["Spcae"]}})");
    runtime::AppSettings s = headless();
    s.inputMap = (dir / "controls.json").string();
    auto app = runtime::App::create(s);
    ASSERT_FALSE(app);
    EXPECT_EQ(app.error().file, s.inputMap);
    EXPECT_EQ(app.error().field, "/actions/jump/0");
    s.inputMap.clear();
    s.scene = (dir / "missing.json").string();
    app = runtime::App::create(s);
    ASSERT_FALSE(app);
    EXPECT_NE(app.error().toString().find("missing.json"), std::string::npos) << app.error().toString();
}

TEST(AppTest, HotReloadReplacesTheSceneAndKeepsTheLastGoodOne) {
    test::TempDir dir;
    const auto scene = dir / "level.json";
    rewrite(scene, sceneWithCubes(1));
    runtime::AppSettings s = headless();
    s.scene = scene.string();
    s.hotReload = true;
    auto created = runtime::App::create(s);
    ASSERT_TRUE(created) << created.error().toString();
    runtime::App& app = **created;
    int loads = 0;
    app.onSceneLoaded([&](runtime::Engine&) { ++loads; });
    ASSERT_TRUE(app.frame());
    EXPECT_EQ(countCubes(app.engine()), 1u);
    EXPECT_EQ(loads, 1);

    rewrite(scene, sceneWithCubes(3));
    app.checkForChanges();
    EXPECT_EQ(app.reloads(), 1);
    EXPECT_EQ(app.lastReloadError(), "");
    EXPECT_EQ(countCubes(app.engine()), 3u);
    EXPECT_EQ(loads, 2) << "the game hears of every load";
    ASSERT_TRUE(app.frame());

    // A broken save keeps the three cubes and says which file and field.
    rewrite(scene, R"({"version": 1, "entities": [{"name": "Cube", "components": {"Transform": {"scale": "big"}}}]})");
    app.checkForChanges();
    EXPECT_EQ(app.reloads(), 1);
    EXPECT_NE(app.lastReloadError().find("level.json"), std::string::npos) << app.lastReloadError();
    EXPECT_NE(app.lastReloadError().find("/entities/0/components/Transform/scale"), std::string::npos) << app.lastReloadError();
    EXPECT_EQ(countCubes(app.engine()), 3u);
    auto more = app.frame();
    ASSERT_TRUE(more) << more.error().toString();
    // Fixed, it loads again.
    rewrite(scene, sceneWithCubes(2));
    app.checkForChanges();
    EXPECT_EQ(app.reloads(), 2);
    EXPECT_EQ(app.lastReloadError(), "");
    EXPECT_EQ(countCubes(app.engine()), 2u);
}

TEST(AppTest, HotReloadRebindsTheInputMap) {
    test::TempDir dir;
    const auto map = dir / "controls.json";
    rewrite(map, R"({"actions": {"jump": ["Space"]}})");
    runtime::AppSettings s = headless();
    s.inputMap = map.string();
    s.hotReload = true;
    auto created = runtime::App::create(s);
    ASSERT_TRUE(created) << created.error().toString();
    runtime::App& app = **created;
    app.input().apply(runtime::InputEvent::press(control(runtime::Key::J)));
    EXPECT_FALSE(app.input().actionDown("jump"));
    rewrite(map, R"({"actions": {"jump": ["J"]}})");
    app.checkForChanges();
    EXPECT_TRUE(app.input().actionDown("jump"));
    rewrite(map, R"({"actions": {"jump": ["Jay"]}})");
    app.checkForChanges();
    EXPECT_NE(app.lastReloadError().find("/actions/jump/0"), std::string::npos) << app.lastReloadError();
    EXPECT_TRUE(app.input().actionDown("jump")) << "the last good map stays";
}

// A copy of render/shaders/ as the shader directory: an edit to the tonemap shows in the next frame; an edit
// that does not compile keeps the last good program.
TEST(AppTest, HotReloadRebuildsShadersFromTheShaderDirectory) {
    test::TempDir dir;
    const auto shaders = dir / "shaders";
    std::filesystem::copy(std::filesystem::path(FACET_SOURCE_DIR) / "render/shaders", shaders,
                          std::filesystem::copy_options::recursive);
    runtime::AppSettings s = headless();
    s.scene = "showcase";
    s.renderer.shaderDirectory = shaders;
    s.hotReload = true;
    auto created = runtime::App::create(s);
    ASSERT_TRUE(created) << created.error().toString();
    runtime::App& app = **created;
    ASSERT_TRUE(app.frame());
    const double before = meanRed(app.readFrame());
    EXPECT_LT(before, 200.0);

    std::ifstream in(shaders / "tonemap.frag");
    std::stringstream text;
    text << in.rdbuf();
    const std::string original = text.str();
    const std::string marker = "    outColor = vec4(linearToSrgb(applyTonemap(max(hdr, vec3(0.0)))), 1.0);";
    ASSERT_NE(original.find(marker), std::string::npos) << "tonemap.frag changed: update this test's edit";
    std::string red = original;
    red.replace(red.find(marker), marker.size(), "    outColor = vec4(1.0, 0.0, 0.0, 1.0);");
    rewrite(shaders / "tonemap.frag", red);
    app.checkForChanges();
    EXPECT_EQ(app.lastReloadError(), "");
    ASSERT_TRUE(app.frame());
    EXPECT_EQ(meanRed(app.readFrame()), 255.0);

    std::string broken = original;
    broken.replace(broken.find(marker), marker.size(), "    outColor = vec4(1.0, 0.0, 0.0) this is not GLSL;");
    rewrite(shaders / "tonemap.frag", broken);
    app.checkForChanges();
    EXPECT_NE(app.lastReloadError().find("tonemap.frag"), std::string::npos) << app.lastReloadError();
    auto after = app.frame();
    ASSERT_TRUE(after) << after.error().toString();
    EXPECT_EQ(meanRed(app.readFrame()), 255.0) << "the last good program still draws";
    EXPECT_EQ(render::gl::takeErrorCount(), 0) << "a shader that fails to compile is an error by value, not a GL error";
}
