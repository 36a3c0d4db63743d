// The editor driven through its UI, headless (EGL, GL debug context): every scenario moves the mouse, clicks,
// drags, presses keys and types through UiInput, frame by frame, into the same Dear ImGui code a user's window
// runs, then checks the world, the undo history and the files written.
#include <gtest/gtest.h>

#include <GLFW/glfw3.h>
#include <sys/fsuid.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include <facet/content/GltfImporter.hpp>
#include <facet/content/SceneFormat.hpp>
#include <facet/ecs/Hierarchy.hpp>
#include <facet/ecs/Reflection.hpp>
#include <facet/render/gl/Gl.hpp>

#include <facet/editor/EditorApp.hpp>
#include "GlTestContext.hpp"
#include "GoldenSpec.hpp"
#include "ImageCompare.hpp"
#include "TempDir.hpp"

namespace facet::editor {
namespace {

const std::string kScene = std::string(FACET_SOURCE_DIR) + "/tests/scenes/editor.json";
const std::string kBoxTextured = std::string(FACET_TEST_ASSETS_DIR) + "/gltf/BoxTextured/glTF-Binary/BoxTextured.glb";
constexpr int kWidth = 960, kHeight = 540;

std::string readBytes(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

ecs::Entity named(ecs::Registry& r, const std::string& name) {
    ecs::Entity found;
    r.each<ecs::Name>([&](ecs::Entity e, const ecs::Name& n) {
        if (n.value == name) found = e;
    });
    return found;
}

std::size_t countNamed(ecs::Registry& r, const std::string& name) {
    std::size_t n = 0;
    r.each<ecs::Name>([&](ecs::Entity, const ecs::Name& v) { n += v.value == name; });
    return n;
}

// The scene as its file would hold it, with the entities in a canonical order: equal text is an equal world
// (every entity, component, field and parent). The file lists entities by registry slot and numbers them so;
// an entity re-created by an undo may take another slot, which changes neither the world nor a load of it.
std::string sceneText(EditorApp& editor) {
    auto text = content::sceneToText(editor.registry(), editor.assets(), std::filesystem::path(kScene).parent_path());
    EXPECT_TRUE(text) << (text ? "" : text.error().toString());
    if (!text) return {};
    nlohmann::json scene = nlohmann::json::parse(*text);
    std::vector<std::string> entities;
    for (nlohmann::json& e : scene["entities"]) {
        EXPECT_FALSE(e.contains("parent") && e["parent"].is_number()) << "parents are written by name in these scenes";
        e.erase("id");
        entities.push_back(e.dump(2));
    }
    std::sort(entities.begin(), entities.end());
    std::string out;
    for (const std::string& e : entities) out += e + "\n";
    return out;
}

// A glTF file imported into a registry of its own: its mesh entities and their world matrices.
struct Reimport {
    ecs::Registry registry;
    content::AssetCache assets;
    std::vector<ecs::Entity> meshes;
};
std::unique_ptr<Reimport> reimport(const std::string& file) {
    auto out = std::make_unique<Reimport>();
    auto imported = content::importGltf(file, out->registry, out->assets);
    EXPECT_TRUE(imported) << (imported ? "" : imported.error().toString());
    ecs::updateWorldTransforms(out->registry);
    out->registry.each<ecs::MeshRenderer>([&](ecs::Entity e, const ecs::MeshRenderer&) { out->meshes.push_back(e); });
    return out;
}

void expectNear(const glm::mat4& a, const glm::mat4& b, double tolerance) {
    for (int c = 0; c < 4; ++c)
        for (int k = 0; k < 4; ++k) EXPECT_NEAR(a[c][k], b[c][k], tolerance) << "column " << c << " row " << k;
}

// Drives one headless editor through UiInput, the way a user's hands would.
class Driver {
public:
    explicit Driver(const std::string& scene, std::function<void(runtime::Engine&)> configure = {}) {
        test::pinTestPlatform();
        EditorOptions options;
        options.scene = scene;
        options.headless = true;
        options.width = kWidth;
        options.height = kHeight;
        options.debugContext = true;
        options.timings = false;  // the golden screenshot must not hold wall-clock numbers
        options.configureEngine = std::move(configure);
        auto created = EditorApp::create(options);
        if (!created) {
            ADD_FAILURE() << created.error().toString();
            return;
        }
        editor = std::move(*created);
        frames(2);  // the first frame lays the panels out; the second has every widget where it stays
    }
    ~Driver() {
        editor.reset();
        EXPECT_EQ(render::gl::takeErrorCount(), 0) << "GL errors while the editor ran";
    }

    // One frame per queued input state, then `extra` more (so the UI reflects the last input).
    bool frames(int extra = 1) {
        do {
            if (!step()) return false;
        } while (editor->input().pending());
        for (int i = 0; i < extra; ++i)
            if (!step()) return false;
        return true;
    }
    bool step() {
        auto more = editor->frame();
        EXPECT_TRUE(more) << (more ? "" : more.error().toString());
        return more && *more;
    }

    glm::vec2 at(const std::string& id) {
        const auto rect = editor->itemRect(id);
        EXPECT_TRUE(rect) << "no widget '" << id << "' was drawn";
        return rect ? rect->centre() : glm::vec2(-100.0f);
    }
    // Where a world point is in the viewport, in UI pixels.
    glm::vec2 onScreen(glm::vec3 world) {
        glm::vec2 pixel;
        EXPECT_TRUE(editor->camera().project(world, editor->viewport().size, pixel));
        return pixel + editor->viewport().origin;
    }

    void click(glm::vec2 p, int button = 0) {
        UiInput& in = editor->input();
        in.moveMouse(p);
        in.mouseButton(button, true);
        in.mouseButton(button, false);
        frames();
    }
    void drag(glm::vec2 from, glm::vec2 to, int steps, int button = 0) {
        UiInput& in = editor->input();
        in.moveMouse(from);
        in.mouseButton(button, true);
        for (int i = 1; i <= steps; ++i) in.moveMouse(from + (to - from) * (float(i) / float(steps)));
        in.mouseButton(button, false);
        frames();
    }
    void press(int key, bool ctrl = false, bool shift = false) {
        UiInput& in = editor->input();
        if (ctrl) in.key(GLFW_KEY_LEFT_CONTROL, true);
        if (shift) in.key(GLFW_KEY_LEFT_SHIFT, true);
        in.key(key, true);
        in.key(key, false);
        if (shift) in.key(GLFW_KEY_LEFT_SHIFT, false);
        if (ctrl) in.key(GLFW_KEY_LEFT_CONTROL, false);
        frames();
    }
    // Clicks a text field, replaces its text and presses Enter.
    void type(const std::string& id, const std::string& text) {
        click(at(id));
        press(GLFW_KEY_A, true);  // select all
        press(GLFW_KEY_BACKSPACE);
        editor->input().text(text);
        press(GLFW_KEY_ENTER);
    }
    // Ctrl+click turns a drag field into a text field (ImGui), which starts with its text selected.
    void typeNumber(const std::string& id, const std::string& text) {
        UiInput& in = editor->input();
        in.key(GLFW_KEY_LEFT_CONTROL, true);
        click(at(id));
        in.key(GLFW_KEY_LEFT_CONTROL, false);
        frames();
        editor->input().text(text);
        press(GLFW_KEY_ENTER);
    }

    // Drags the Z ring of the gizmo at the origin (it faces the camera: a circle of handlePixels on screen) from
    // 45 to 135 degrees, counter-clockwise on screen, which is about +Z (towards the viewer). ImGui floors the
    // mouse to whole pixels, so the points are whole pixels; returns the angle they sweep about the centre.
    float sweepZRing() {
        const glm::vec2 c = onScreen({0.0f, 0.0f, 0.0f});
        const float radius = editor->gizmo().handlePixels;
        auto onRing = [&](float degrees) {
            return glm::floor(c + radius * glm::vec2(std::cos(glm::radians(degrees)), -std::sin(glm::radians(degrees))));
        };
        UiInput& in = editor->input();
        in.moveMouse(onRing(45.0f));
        in.mouseButton(0, true);
        for (int a = 50; a <= 135; a += 5) in.moveMouse(onRing(float(a)));
        in.mouseButton(0, false);
        frames();
        const glm::vec2 from = onRing(45.0f) - c, to = onRing(135.0f) - c;  // screen y runs down: negate the cross product
        return std::atan2(-(from.x * to.y - from.y * to.x), glm::dot(from, to));
    }

    // Clicks the sphere at the origin in the viewport (it is then selected and has the gizmo) and returns it.
    ecs::Entity clickSphere() {
        click(onScreen({0.0f, 0.0f, 0.0f}));
        return named(editor->registry(), "Sphere");
    }

    std::unique_ptr<EditorApp> editor;
};

TEST(EditorTest, ClickingAnObjectInTheViewportSelectsItMeshesAndSdfShapesAlike) {
    Driver d(kScene);
    ASSERT_TRUE(d.editor);
    ecs::Registry& r = d.editor->registry();
    d.click(d.onScreen({0.0f, 0.0f, 0.0f}));
    ASSERT_EQ(d.editor->selection().size(), 1u);
    EXPECT_EQ(d.editor->selection().front(), named(r, "Sphere"));
    d.click(d.onScreen({0.0f, -1.4f, 0.0f}));  // the SDF sphere's centre
    ASSERT_EQ(d.editor->selection().size(), 1u);
    EXPECT_EQ(d.editor->selection().front(), named(r, "Blob"));
    // Ctrl+click adds to the selection.
    UiInput& in = d.editor->input();
    in.key(GLFW_KEY_LEFT_CONTROL, true);
    d.click(d.onScreen({1.8f, 0.6f, 0.0f}));
    in.key(GLFW_KEY_LEFT_CONTROL, false);
    d.frames();
    EXPECT_EQ(d.editor->selection().size(), 2u);
    // Empty space (above everything, where only the black background is) clears it.
    d.click(d.editor->viewport().origin + glm::vec2(d.editor->viewport().size.x * 0.5f, 40.0f));
    EXPECT_TRUE(d.editor->selection().empty());
}

TEST(EditorTest, PickingRebuildsItsRayQueryOnlyWhenTheSceneChanged) {
    Driver d(kScene);
    ASSERT_TRUE(d.editor);
    ecs::Registry& r = d.editor->registry();
    const ecs::Entity sphere = d.clickSphere();
    d.click(d.onScreen({0.0f, -1.4f, 0.0f}));
    EXPECT_EQ(d.editor->selection().front(), named(r, "Blob"));
    d.drag(d.editor->viewport().origin + glm::vec2(40.0f, 300.0f), d.editor->viewport().origin + glm::vec2(90.0f, 300.0f), 5, 1);
    d.click(d.onScreen({0.0f, 0.0f, 0.0f}));  // the camera moved: the query still stands
    EXPECT_EQ(d.editor->selection().front(), sphere);
    EXPECT_EQ(d.editor->pickQueriesBuilt(), 1u);
    // Moving the sphere changes the draws: the next pick rebuilds and finds it where it is now.
    r.patch<ecs::Transform>(sphere, [](ecs::Transform& t) { t.translation = glm::vec3(0.0f, 2.0f, 0.0f); });
    d.frames();
    d.click(d.editor->viewport().origin + glm::vec2(2.0f, 2.0f));  // empty space first
    d.click(d.onScreen({0.0f, 2.0f, 0.0f}));
    ASSERT_EQ(d.editor->selection().size(), 1u);
    EXPECT_EQ(d.editor->selection().front(), sphere);
    EXPECT_EQ(d.editor->pickQueriesBuilt(), 2u);
}

TEST(EditorTest, DraggingTheXArrowMovesByTheDistanceUnderTheCursorAndUndoRedoAreExact) {
    Driver d(kScene);
    ASSERT_TRUE(d.editor);
    ecs::Registry& r = d.editor->registry();
    const ecs::Entity sphere = named(r, "Sphere");
    const std::string before = sceneText(*d.editor);
    d.click(d.onScreen({0.0f, 0.0f, 0.0f}));
    ASSERT_EQ(d.editor->selection(), std::vector<ecs::Entity>{sphere});
    // The X arrow runs right from the sphere's centre on screen (the camera looks down -Z); grab it at 70% of
    // its length and drag 100 pixels right.
    const glm::vec2 centre = d.onScreen({0.0f, 0.0f, 0.0f});
    const glm::vec2 grab = centre + glm::vec2(d.editor->gizmo().handlePixels * 0.7f, 0.0f);
    d.drag(grab, grab + glm::vec2(100.0f, 0.0f), 10);
    // Analytically: at depth z a pixel spans 2 z tan(fov / 2) / height metres (the camera is 6 m away).
    const EditorCamera& cam = d.editor->camera();
    const double metresPerPixel = 2.0 * 6.0 * std::tan(double(cam.verticalFov) * 0.5) / double(d.editor->viewport().size.y);
    const ecs::Transform moved = r.get<ecs::Transform>(sphere);
    EXPECT_NEAR(moved.translation.x, 100.0 * metresPerPixel, 1e-3);
    EXPECT_NEAR(moved.translation.y, 0.0, 1e-6);
    EXPECT_NEAR(moved.translation.z, 0.0, 1e-6);
    ASSERT_EQ(d.editor->history().applied(), 1u) << "one drag is one undo step";
    EXPECT_EQ(d.editor->history().edits().front().label, "Transform");
    EXPECT_NE(d.editor->title().find('*'), std::string::npos) << "an edit marks the scene unsaved";
    const std::string after = sceneText(*d.editor);

    d.press(GLFW_KEY_Z, true);
    EXPECT_EQ(r.get<ecs::Transform>(sphere), ecs::Transform{}) << "undo restores the exact transform";
    EXPECT_EQ(sceneText(*d.editor), before);
    EXPECT_EQ(d.editor->title().find('*'), std::string::npos) << "back at the opened state: nothing unsaved";
    d.press(GLFW_KEY_Z, true, true);
    EXPECT_EQ(r.get<ecs::Transform>(sphere), moved);
    EXPECT_EQ(sceneText(*d.editor), after);
}

TEST(EditorTest, SnappingRoundsTheDragToTheGrid) {
    Driver d(kScene);
    ASSERT_TRUE(d.editor);
    const ecs::Entity sphere = named(d.editor->registry(), "Sphere");
    d.editor->gizmo().snap.enabled = true;
    d.editor->gizmo().snap.grid = 0.5f;
    d.click(d.onScreen({0.0f, 0.0f, 0.0f}));
    const glm::vec2 grab = d.onScreen({0.0f, 0.0f, 0.0f}) + glm::vec2(d.editor->gizmo().handlePixels * 0.7f, 0.0f);
    d.drag(grab, grab + glm::vec2(100.0f, 0.0f), 5);  // 1.08 m at this depth and size: snaps to 1.0
    EXPECT_FLOAT_EQ(d.editor->registry().get<ecs::Transform>(sphere).translation.x, 1.0f);
}

TEST(EditorTest, ReparentingByDragAndDropKeepsTheWorldTransform) {
    Driver d(kScene);
    ASSERT_TRUE(d.editor);
    ecs::Registry& r = d.editor->registry();
    const ecs::Entity box = named(r, "Box"), parent = named(r, "Parent");
    const glm::mat4 world = r.get<ecs::WorldTransform>(box).matrix;
    const std::string before = sceneText(*d.editor);
    d.drag(d.at("hierarchy.Box"), d.at("hierarchy.Parent"), 8);
    ASSERT_EQ(ecs::parentOf(r, box), parent);
    expectNear(r.get<ecs::WorldTransform>(box).matrix, world, 1e-5);
    EXPECT_NE(r.get<ecs::Transform>(box).translation, glm::vec3(1.8f, 0.6f, 0.0f)) << "the local transform is re-expressed";
    d.press(GLFW_KEY_Z, true);
    EXPECT_TRUE(ecs::parentOf(r, box).isNull());
    EXPECT_EQ(sceneText(*d.editor), before);
    // A cycle is refused: Parent dropped onto its own child Box.
    d.press(GLFW_KEY_Z, true, true);
    ASSERT_EQ(ecs::parentOf(r, box), parent);
    d.drag(d.at("hierarchy.Parent"), d.at("hierarchy.Box"), 8);
    EXPECT_TRUE(ecs::parentOf(r, parent).isNull());
}

TEST(EditorTest, UndoingADeleteBringsTheSubtreeBackInItsSiblingOrder) {
    Driver d(kScene);
    ASSERT_TRUE(d.editor);
    ecs::Registry& r = d.editor->registry();
    d.drag(d.at("hierarchy.Box"), d.at("hierarchy.Parent"), 8);
    d.drag(d.at("hierarchy.Blob"), d.at("hierarchy.Parent"), 8);
    const ecs::Entity parent = named(r, "Parent");
    std::vector<std::string> order;
    for (ecs::Entity c : ecs::childrenOf(r, parent)) order.push_back(r.get<ecs::Name>(c).value);
    ASSERT_EQ(order.size(), 2u);
    const std::string before = sceneText(*d.editor);
    d.click(d.at("hierarchy.Parent"));
    d.press(GLFW_KEY_DELETE);
    EXPECT_TRUE(named(r, "Box").isNull()) << "the subtree goes with its root";
    d.press(GLFW_KEY_Z, true);
    std::vector<std::string> again;
    for (ecs::Entity c : ecs::childrenOf(r, named(r, "Parent"))) again.push_back(r.get<ecs::Name>(c).value);
    EXPECT_EQ(again, order) << "the order decides an SDF subtraction's operands: it must come back as it was";
    EXPECT_EQ(sceneText(*d.editor), before);
}

TEST(EditorTest, ALightAddedAndEditedInTheInspectorSavesAndReloadsEqual) {
    test::TempDir dir;
    Driver d(kScene);
    ASSERT_TRUE(d.editor);
    ecs::Registry& r = d.editor->registry();
    const ecs::Entity box = named(r, "Box");
    d.click(d.at("hierarchy.Box"));
    ASSERT_EQ(d.editor->selection(), std::vector<ecs::Entity>{box});
    d.click(d.at("inspector.add"));
    d.click(d.at("inspector.add.Light"));
    ASSERT_TRUE(r.has<ecs::Light>(box));
    d.typeNumber("inspector.Light.intensity", "250");
    EXPECT_FLOAT_EQ(r.get<ecs::Light>(box).intensity, 250.0f);
    ASSERT_EQ(d.editor->history().applied(), 2u);
    EXPECT_EQ(d.editor->history().edits()[0].label, "Add Light");
    EXPECT_EQ(d.editor->history().edits()[1].label, "Light.intensity");
    const ecs::Light light = r.get<ecs::Light>(box);

    const std::string saved = (dir / "edited.json").string();
    d.type("file.path", saved);
    d.click(d.at("file.save"));
    ASSERT_TRUE(d.editor->errorShown().empty()) << d.editor->errorShown();
    EXPECT_EQ(d.editor->title().find('*'), std::string::npos);

    Driver reopened(saved);
    ASSERT_TRUE(reopened.editor);
    ecs::Registry& r2 = reopened.editor->registry();
    const ecs::Entity box2 = named(r2, "Box");
    ASSERT_TRUE(r2.has<ecs::Light>(box2));
    EXPECT_EQ(r2.get<ecs::Light>(box2), light) << "every field of the light comes back";
    EXPECT_EQ(r2.get<ecs::Transform>(box2), r.get<ecs::Transform>(box));
}

TEST(EditorTest, DeleteAndDuplicateUndoToTheSameWorld) {
    Driver d(kScene);
    ASSERT_TRUE(d.editor);
    ecs::Registry& r = d.editor->registry();
    const std::string before = sceneText(*d.editor);
    d.click(d.at("hierarchy.Parent"));
    d.press(GLFW_KEY_DELETE);
    EXPECT_TRUE(named(r, "Parent").isNull());
    d.press(GLFW_KEY_Z, true);
    EXPECT_EQ(sceneText(*d.editor), before);
    ASSERT_EQ(d.editor->selection().size(), 1u) << "the selection follows the re-created entity";
    d.press(GLFW_KEY_D, true);
    EXPECT_EQ(countNamed(r, "Parent copy"), 1u);
    d.press(GLFW_KEY_Z, true);
    EXPECT_EQ(sceneText(*d.editor), before);
    d.press(GLFW_KEY_Z, true, true);
    EXPECT_EQ(countNamed(r, "Parent copy"), 1u);
}

TEST(EditorTest, ImportedBoxTexturedExportsToGltfAndReimportsTheSame) {
    test::TempDir dir;
    Driver d("");
    ASSERT_TRUE(d.editor);
    ecs::Registry& r = d.editor->registry();
    d.type("file.path", kBoxTextured);
    d.click(d.at("file.import"));
    ASSERT_TRUE(d.editor->errorShown().empty()) << d.editor->errorShown();
    std::vector<ecs::Entity> meshes;
    r.each<ecs::MeshRenderer>([&](ecs::Entity e, const ecs::MeshRenderer&) { meshes.push_back(e); });
    ASSERT_EQ(meshes.size(), 1u);
    const ecs::Material material = r.get<ecs::Material>(meshes[0]);
    EXPECT_FALSE(material.baseColorTexture.isNull());
    const glm::mat4 world = r.get<ecs::WorldTransform>(meshes[0]).matrix;

    const std::string exported = (dir / "exported.gltf").string();
    d.type("file.path", exported);
    d.click(d.at("file.export"));
    ASSERT_TRUE(d.editor->errorShown().empty()) << d.editor->errorShown();

    const auto again = reimport(exported);
    ASSERT_EQ(again->meshes.size(), 1u);
    expectNear(again->registry.get<ecs::WorldTransform>(again->meshes[0]).matrix, world, 1e-6);
    const ecs::Material m2 = again->registry.get<ecs::Material>(again->meshes[0]);
    EXPECT_EQ(m2.baseColorFactor, material.baseColorFactor);
    EXPECT_EQ(m2.metallic, material.metallic);
    EXPECT_EQ(m2.roughness, material.roughness);
    EXPECT_FALSE(m2.baseColorTexture.isNull());
    const content::MeshAsset* a = d.editor->assets().mesh(r.get<ecs::MeshRenderer>(meshes[0]).mesh);
    const content::MeshAsset* b = again->assets.mesh(again->registry.get<ecs::MeshRenderer>(again->meshes[0]).mesh);
    ASSERT_TRUE(a && b);
    EXPECT_EQ(a->data.positions, b->data.positions);
    EXPECT_EQ(a->data.indices, b->data.indices);
    // The import is one undo step.
    d.press(GLFW_KEY_Z, true);
    std::size_t left = 0;
    r.eachEntity([&](ecs::Entity) { ++left; });
    EXPECT_EQ(left, std::size_t(0));
}

TEST(EditorTest, SavingIntoAReadOnlyDirectoryShowsTheErrorAndKeepsTheOldFile) {
    test::TempDir dir;
    const std::filesystem::path locked = dir / "locked";
    std::filesystem::create_directories(locked);
    const std::filesystem::path file = locked / "scene.json";
    std::filesystem::copy_file(kScene, file);
    const std::string old = readBytes(file);
    Driver d(file.string());
    ASSERT_TRUE(d.editor);
    d.click(d.at("hierarchy.Sphere"));
    d.press(GLFW_KEY_DELETE);
    std::filesystem::permissions(locked, std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec |
                                             std::filesystem::perms::others_read | std::filesystem::perms::others_exec);
    // Root ignores permission bits: the save then runs with nobody's file-system identity, so they apply.
    const bool root = geteuid() == 0;
    if (root) setfsuid(65534);
    d.type("file.path", file.string());
    d.click(d.at("file.save"));
    if (root) setfsuid(0);
    std::filesystem::permissions(locked, std::filesystem::perms::owner_all);
    EXPECT_NE(d.editor->errorShown().find(file.string()), std::string::npos) << d.editor->errorShown();
    EXPECT_TRUE(d.editor->itemRect("error.ok")) << "the error dialog is shown";
    EXPECT_EQ(readBytes(file), old) << "the old file is byte-identical";
    EXPECT_NE(d.editor->title().find('*'), std::string::npos) << "still unsaved";
    d.click(d.at("error.ok"));
    EXPECT_TRUE(d.editor->errorShown().empty());
}

TEST(EditorTest, OpeningAMalformedFileShowsTheErrorAndLeavesTheWorldAndHistory) {
    test::TempDir dir;
    const std::string bad = (dir / "bad.json").string();
    test::writeText(bad, R"({"version": 1, "entities": [{"name": "x", "components": {"Transform": {"translation": [0, "a", 0]}}}]})");
    Driver d(kScene);
    ASSERT_TRUE(d.editor);
    d.click(d.at("hierarchy.Sphere"));
    d.press(GLFW_KEY_DELETE);
    const std::string before = sceneText(*d.editor);
    d.type("file.path", bad);
    d.click(d.at("file.open"));
    EXPECT_NE(d.editor->errorShown().find("bad.json"), std::string::npos) << d.editor->errorShown();
    EXPECT_NE(d.editor->errorShown().find("translation"), std::string::npos) << "the error names the field";
    EXPECT_EQ(sceneText(*d.editor), before);
    EXPECT_EQ(d.editor->history().applied(), 1u) << "the delete can still be undone";
    d.click(d.at("error.ok"));
    d.press(GLFW_KEY_Z, true);
    EXPECT_FALSE(named(d.editor->registry(), "Sphere").isNull());
}

// A game component and system, as a game's own editor registers them.
struct Drift {
    float speed = 1.0f;
};

TEST(EditorTest, PlayRunsTheGameSystemsAndStopRestoresTheEditedWorld) {
    static const bool registered = [] {
        ecs::reflect<Drift>("EditorTestDrift").field("speed", &Drift::speed);
        return true;
    }();
    (void)registered;
    Driver d(kScene, [](runtime::Engine& engine) {
        engine.addFrameSystem("drift", [](ecs::Registry& r, double dt) {
            r.each<Drift, ecs::Transform>([&](ecs::Entity e, const Drift& drift, const ecs::Transform&) {
                r.patch<ecs::Transform>(e, [&](ecs::Transform& t) { t.translation.x += drift.speed * float(dt); });
            });
            std::vector<ecs::Entity> doomed;
            r.each<ecs::Name>([&](ecs::Entity e, const ecs::Name& n) {
                if (n.value == "Blob") doomed.push_back(e);  // the game destroys one entity...
            });
            for (ecs::Entity e : doomed) r.destroy(e);
        });
    });
    ASSERT_TRUE(d.editor);
    ecs::Registry& r = d.editor->registry();
    r.emplace<Drift>(named(r, "Sphere"), Drift{2.0f});
    const std::string before = sceneText(*d.editor);
    d.click(d.at("play"));
    ASSERT_TRUE(d.editor->playing());
    r.emplace<ecs::Name>(r.create(), ecs::Name{"spawned"});  // ...and spawns another
    d.frames(10);
    EXPECT_GT(r.get<ecs::Transform>(named(r, "Sphere")).translation.x, 0.1f);
    EXPECT_TRUE(named(r, "Blob").isNull());
    d.click(d.at("play"));  // the same button reads Stop
    EXPECT_FALSE(d.editor->playing());
    EXPECT_EQ(sceneText(*d.editor), before);
    EXPECT_EQ(d.editor->history().applied(), 0u) << "playing is not an edit";
}

TEST(EditorTest, QuittingWithUnsavedChangesAsksFirst) {
    Driver d(kScene);
    ASSERT_TRUE(d.editor);
    d.click(d.at("hierarchy.Sphere"));
    d.press(GLFW_KEY_DELETE);
    d.press(GLFW_KEY_Q, true);
    ASSERT_TRUE(d.editor->itemRect("quit.cancel")) << "the unsaved-changes dialog is shown";
    d.click(d.at("quit.cancel"));
    EXPECT_TRUE(d.step()) << "cancel keeps the editor running";
    d.press(GLFW_KEY_Q, true);
    UiInput& in = d.editor->input();
    in.moveMouse(d.at("quit.discard"));
    in.mouseButton(0, true);
    in.mouseButton(0, false);
    bool running = true;
    for (int i = 0; i < 4 && running; ++i) running = d.step();
    EXPECT_FALSE(running) << "quit without saving ends the run";
}

TEST(EditorTest, DraggingTheZRingRotatesByTheAngleSweptOnScreen) {
    Driver d(kScene);
    ASSERT_TRUE(d.editor);
    const ecs::Entity sphere = d.clickSphere();
    d.press(GLFW_KEY_E);
    ASSERT_EQ(d.editor->gizmo().mode, GizmoMode::Rotate);
    const float swept = d.sweepZRing();
    const glm::quat q = d.editor->registry().get<ecs::Transform>(sphere).rotation;
    const glm::quat expected = glm::angleAxis(swept, glm::vec3(0, 0, 1));
    EXPECT_NEAR(glm::degrees(swept), 90.0f, 1.0f);
    EXPECT_NEAR(glm::degrees(2.0f * std::acos(std::min(1.0f, std::abs(glm::dot(q, expected))))), 0.0f, 0.05f)
        << "rotation off the angle swept on screen, about +Z";
    EXPECT_EQ(d.editor->history().applied(), 1u);
}

TEST(EditorTest, RotatingUnderAMirroredParentTurnsTheWorldPoseByTheSweep) {
    Driver d(kScene);
    ASSERT_TRUE(d.editor);
    ecs::Registry& r = d.editor->registry();
    // The sphere under a parent mirrored in X (and turned about Y), its world pose kept where it was.
    const ecs::Entity mirror = r.create();
    r.emplace<ecs::Name>(mirror, ecs::Name{"Mirror"});
    r.emplace<ecs::Transform>(mirror, ecs::Transform{glm::vec3(0.0f), glm::angleAxis(0.4f, glm::vec3(0, 1, 0)), glm::vec3(-1, 1, 1)});
    d.frames();
    ASSERT_TRUE(d.editor->reparent(named(r, "Sphere"), mirror));
    d.frames();
    const ecs::Entity sphere = d.clickSphere();
    ASSERT_EQ(d.editor->selection(), std::vector<ecs::Entity>{sphere});
    const glm::mat3 before(r.get<ecs::WorldTransform>(sphere).matrix);
    d.press(GLFW_KEY_E);
    const float swept = d.sweepZRing();
    d.frames();
    const glm::mat3 after(r.get<ecs::WorldTransform>(sphere).matrix);
    const glm::mat3 expected = glm::mat3_cast(glm::angleAxis(swept, glm::vec3(0, 0, 1))) * before;
    for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(after[c][k], expected[c][k], 1e-4) << "column " << c << " row " << k;
}

TEST(EditorTest, DraggingTheScaleHandleScalesByTheDragOverTheHandleLength) {
    Driver d(kScene);
    ASSERT_TRUE(d.editor);
    const ecs::Entity sphere = d.clickSphere();
    d.press(GLFW_KEY_R);
    const glm::vec2 grab = d.onScreen({0.0f, 0.0f, 0.0f}) + glm::vec2(d.editor->gizmo().handlePixels * 0.7f, 0.0f);
    d.drag(grab, grab + glm::vec2(d.editor->gizmo().handlePixels * 0.5f, 0.0f), 6);
    const glm::vec3 scale = d.editor->registry().get<ecs::Transform>(sphere).scale;
    EXPECT_NEAR(scale.x, 1.5f, 2e-3f) << "half a handle length more: 1.5x";
    EXPECT_EQ(scale.y, 1.0f);
    EXPECT_EQ(scale.z, 1.0f);
}

TEST(EditorTest, TheCameraOrbitsPansZoomsAndFramesTheSelection) {
    Driver d(kScene);
    ASSERT_TRUE(d.editor);
    ecs::Registry& r = d.editor->registry();
    EditorCamera& cam = d.editor->camera();
    const glm::vec2 middle = d.editor->viewport().origin + d.editor->viewport().size * 0.5f + glm::vec2(0.0f, 150.0f);
    const EditorCamera start = cam;
    d.drag(middle, middle + glm::vec2(100.0f, 0.0f), 5, 1);  // right drag: orbit
    EXPECT_NEAR(cam.yaw, start.yaw - 0.5f, 1e-5f) << "0.005 rad per pixel";
    EXPECT_EQ(cam.target, start.target);
    EXPECT_EQ(cam.distance, start.distance);
    d.editor->input().moveMouse(middle);
    d.editor->input().wheel(1.0f);
    d.frames();
    EXPECT_NEAR(cam.distance, start.distance * 0.85f, 1e-4f);
    // F frames the selection: the Box's bounding sphere fills the vertical field of view.
    d.click(d.at("hierarchy.Box"));
    d.editor->input().moveMouse(middle);
    d.press(GLFW_KEY_F);
    const content::Bounds b = d.editor->assets().mesh(r.get<ecs::MeshRenderer>(named(r, "Box")).mesh)->data.bounds();
    const glm::vec3 half = (b.max - b.min) * 0.5f * 0.6f;  // the Box's scale
    EXPECT_LT(glm::length(cam.target - glm::vec3(1.8f, 0.6f, 0.0f)), 1e-5f);
    EXPECT_NEAR(cam.distance, glm::length(half) / std::sin(cam.verticalFov * 0.5f), 1e-4f);
    // Middle drag pans: the point under the cursor at the target's depth stays under it.
    const glm::vec3 before = cam.target;
    d.drag(middle, middle + glm::vec2(40.0f, 0.0f), 4, 2);
    const float metresPerPixel = 2.0f * cam.distance * std::tan(cam.verticalFov * 0.5f) / d.editor->viewport().size.y;
    EXPECT_NEAR(glm::length(cam.target - before), 40.0f * metresPerPixel, 1e-4f);
    EXPECT_LT(glm::dot(cam.target - before, cam.orientation() * glm::vec3(1, 0, 0)), 0.0f) << "the scene follows the mouse";
}

TEST(EditorTest, RenameFilterAndTheHistoryListWorkThroughTheHierarchy) {
    Driver d(kScene);
    ASSERT_TRUE(d.editor);
    ecs::Registry& r = d.editor->registry();
    const ecs::Entity box = named(r, "Box");
    UiInput& in = d.editor->input();
    const glm::vec2 row = d.at("hierarchy.Box");
    in.moveMouse(row);
    for (int i = 0; i < 2; ++i) {  // a double click
        in.mouseButton(0, true);
        in.mouseButton(0, false);
    }
    d.frames(2);
    ASSERT_TRUE(d.editor->itemRect("hierarchy.rename")) << "double-click starts renaming";
    d.press(GLFW_KEY_A, true);
    in.text("Crate");
    d.press(GLFW_KEY_ENTER);
    EXPECT_EQ(r.get<ecs::Name>(box).value, "Crate");
    d.type("hierarchy.filter", "cra");
    EXPECT_TRUE(d.editor->itemRect("hierarchy.Crate"));
    EXPECT_FALSE(d.editor->itemRect("hierarchy.Sphere")) << "the filter hides entities that do not match";
    d.type("hierarchy.filter", "");
    // A second edit, then a click on the first in the history list undoes the second.
    d.click(d.at("hierarchy.Sphere"));
    d.press(GLFW_KEY_DELETE);
    ASSERT_EQ(d.editor->history().applied(), 2u);
    d.click(d.at("history.0"));
    EXPECT_EQ(d.editor->history().applied(), 1u);
    EXPECT_FALSE(named(r, "Sphere").isNull());
    EXPECT_EQ(r.get<ecs::Name>(box).value, "Crate");
}

TEST(EditorTest, TheMeshPickerSwapsTheMeshUndoably) {
    Driver d(kScene);
    ASSERT_TRUE(d.editor);
    ecs::Registry& r = d.editor->registry();
    const ecs::Entity sphere = named(r, "Sphere");
    const MeshHandle original = r.get<ecs::MeshRenderer>(sphere).mesh;
    d.click(d.at("hierarchy.Sphere"));
    // MeshRenderer is below the Material's fields: scroll the inspector down to it, as a user would.
    d.editor->input().moveMouse({kWidth - 100.0f, kHeight * 0.6f});
    d.editor->input().wheel(-30.0f);
    d.frames(2);
    d.click(d.at("inspector.MeshRenderer.mesh.pick"));
    d.click(d.at("inspector.MeshRenderer.mesh.pick.builtin:torus"));
    const content::MeshAsset* mesh = d.editor->assets().mesh(r.get<ecs::MeshRenderer>(sphere).mesh);
    ASSERT_TRUE(mesh);
    EXPECT_EQ(mesh->builtinName, "torus");
    d.press(GLFW_KEY_Z, true);
    EXPECT_EQ(r.get<ecs::MeshRenderer>(sphere).mesh, original);
}

TEST(EditorTest, AReferencedGltfSavesAsItsReferenceAndComesBackOnLoad) {
    test::TempDir dir;
    std::filesystem::copy_file(kBoxTextured, dir / "BoxTextured.glb");
    const std::string scene = (dir / "with-reference.json").string();
    {
        Driver d("");
        ASSERT_TRUE(d.editor);
        d.type("file.path", scene);
        d.click(d.at("file.save"));  // the scene's directory is where the reference is relative to
        d.type("file.path", (dir / "BoxTextured.glb").string());
        d.click(d.at("file.reference"));
        ASSERT_TRUE(d.editor->errorShown().empty()) << d.editor->errorShown();
        const ecs::Entity root = named(d.editor->registry(), "BoxTextured");
        ASSERT_TRUE(d.editor->registry().has<ecs::SceneInstance>(root));
        EXPECT_EQ(d.editor->registry().get<ecs::SceneInstance>(root).source, "BoxTextured.glb");
        d.type("file.path", scene);
        d.click(d.at("file.save"));
        ASSERT_TRUE(d.editor->errorShown().empty()) << d.editor->errorShown();
    }
    const std::string text = readBytes(scene);
    EXPECT_NE(text.find("\"SceneInstance\""), std::string::npos);
    EXPECT_EQ(text.find("MeshRenderer"), std::string::npos) << "the imported entities are not written";
    Driver reopened(scene);
    ASSERT_TRUE(reopened.editor);
    std::size_t meshes = 0;
    reopened.editor->registry().each<ecs::MeshRenderer>([&](ecs::Entity, const ecs::MeshRenderer&) { ++meshes; });
    EXPECT_EQ(meshes, 1u) << "loading re-imports the reference";
}

TEST(EditorTest, ExportingTheSelectionWritesOnlyItsSubtreeAtItsWorldPose) {
    test::TempDir dir;
    Driver d(kScene);
    ASSERT_TRUE(d.editor);
    ecs::Registry& r = d.editor->registry();
    const glm::mat4 world = r.get<ecs::WorldTransform>(named(r, "Parent")).matrix;
    d.click(d.at("hierarchy.Parent"));
    const std::string out = (dir / "parent.glb").string();
    d.type("file.path", out);
    d.click(d.at("file.export_selection"));
    ASSERT_TRUE(d.editor->errorShown().empty()) << d.editor->errorShown();
    const auto again = reimport(out);
    ASSERT_EQ(again->meshes.size(), 1u) << "only the selected subtree";
    expectNear(again->registry.get<ecs::WorldTransform>(again->meshes[0]).matrix, world, 1e-5);
}

TEST(EditorTest, TheViewportSwitchesRenderPaths) {
    Driver d(kScene);
    ASSERT_TRUE(d.editor);
    const std::pair<const char*, render::RenderPath> paths[] = {
        {"Deferred", render::RenderPath::Deferred}, {"Forward+", render::RenderPath::ForwardPlus}, {"Forward", render::RenderPath::Forward}};
    for (const auto& [name, path] : paths) {
        d.click(d.at("viewport.path"));
        d.click(d.at(std::string("viewport.path.") + name));
        d.frames(2);
        ASSERT_TRUE(d.editor->errorShown().empty()) << d.editor->errorShown();
        EXPECT_EQ(d.editor->app().settings().renderer.path, path);
    }
    // Picking still works on the new renderer.
    const ecs::Entity sphere = d.clickSphere();
    EXPECT_EQ(d.editor->selection(), std::vector<ecs::Entity>{sphere});
}

TEST(EditorTest, TheEditorMatchesItsGoldenScreenshot) {
    // Opened by a relative path, so the file field shows the same text in every clone.
    const std::filesystem::path cwd = std::filesystem::current_path();
    std::filesystem::current_path(FACET_SOURCE_DIR);
    Driver d("tests/scenes/editor.json");
    std::filesystem::current_path(cwd);
    ASSERT_TRUE(d.editor);
    d.click(d.onScreen({0.0f, 0.0f, 0.0f}));  // the sphere selected: outline, gizmo and inspector in the picture
    d.frames(2);
    const content::ImageRgba8 shot = d.editor->readUi();
    const std::filesystem::path spec = std::filesystem::path(FACET_SOURCE_DIR) / "tests/golden/editor/editor_960x540.json";
    auto check = test::loadGoldenCheck(spec);
    ASSERT_TRUE(check) << check.error().toString();
    const std::filesystem::path out = std::filesystem::path(FACET_TEST_OUTPUT_DIR) / "editor";
    std::filesystem::create_directories(out);
    // Rewrite mode (the update-goldens target alone sets it; never under ctest): the skip says the image was
    // written, not compared.
    if (std::getenv("FACET_UPDATE_EDITOR_GOLDEN")) {
        ASSERT_TRUE(content::writeImage(check->image, shot));
        GTEST_SKIP() << "rewrote " << check->image;
    }
    auto golden = content::readImageRgba8(check->image);
    ASSERT_TRUE(golden) << golden.error().toString();
    const test::CompareResult result = test::compareImages(shot, *golden, check->tolerance);
    if (!result.match) {
        (void)content::writeImage((out / "editor_960x540.png").string(), shot);
        test::writeDiffImage(shot, *golden, out / "editor_960x540_diff.png");
    }
    EXPECT_TRUE(result.match) << result.message << " (actual and diff in " << out << ")";
}

}  // namespace
}  // namespace facet::editor
