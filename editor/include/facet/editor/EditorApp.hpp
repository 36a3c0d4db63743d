#pragma once
// The scene editor: a runtime::App (window, or the headless EGL context for tests) whose frame body draws Dear
// ImGui panels over a UI target: a menu and file bar, the hierarchy, a viewport showing the scene through the
// runtime's renderer (at the panel's size, from an editor camera that is no scene entity), the inspector
// generated from reflection and the edit history. Every edit goes through History, so it can be undone; the
// engine's systems run only between Play and Stop, on the edited world, which Stop restores.
//
// The panels record where their widgets were drawn (itemRect), so a test can click a button or drag an entity
// the way a user does, through UiInput (headless) and the same ImGui code paths.
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

#include <facet/reference/RayQuery.hpp>
#include <facet/render/Renderer.hpp>
#include <facet/render/gl/Gl.hpp>
#include <facet/runtime/App.hpp>

#include <facet/editor/EditorCamera.hpp>
#include <facet/editor/Gizmo.hpp>
#include <facet/editor/History.hpp>
#include <facet/editor/UiInput.hpp>

struct ImGuiContext;  // Dear ImGui's (not included by the editor's headers)

namespace facet::editor {

struct EditorOptions {
    std::string scene = "showcase";  // a built-in scene name, a .json scene or a glTF file; empty: an empty scene
    int frames = 0;          // > 0: quit after this many frames (automated runs)
    std::string screenshot;  // with frames: write the final window contents (UI included) here
    std::string select;      // name of an entity to select at start
    std::string inputMap;    // the game's input map (runtime/InputMap.hpp): what its systems read while playing
    bool headless = false;   // the EGL context and UiInput instead of a window (tests)
    int width = 1280, height = 720;
    bool debugContext = false;  // a GL debug context (tests)
    bool timings = true;        // CPU and GPU milliseconds in the viewport's overlay (off for golden screenshots)
    // A game's editor registers its systems (and anything else) here; its components are found by reflection.
    std::function<void(runtime::Engine&)> configureEngine;
    // Runs as Play starts, on the world about to be played (a game resets its level state here).
    std::function<void(runtime::Engine&)> onPlay;
};

struct ItemRect {
    glm::vec2 min{0.0f}, max{0.0f};
    glm::vec2 centre() const { return (min + max) * 0.5f; }
};

class EditorApp {
public:
    static core::Expected<std::unique_ptr<EditorApp>> create(const EditorOptions& options);
    ~EditorApp();
    EditorApp(const EditorApp&) = delete;
    EditorApp& operator=(const EditorApp&) = delete;

    // Runs until the window closes (or options.frames have been shown). Returns the exit status.
    int run();
    // One frame (tests drive the editor frame by frame).
    core::Expected<bool> frame();

    // Headless input for the next frames.
    UiInput& input() { return input_; }
    // Where the widget `id` was drawn in the last frame (ids are listed in docs/editor.md), if it was.
    std::optional<ItemRect> itemRect(const std::string& id) const;
    // The viewport image's rectangle in UI pixels.
    const ViewportRect& viewport() const { return viewport_; }

    runtime::App& app() { return *app_; }
    ecs::Registry& registry() { return app_->engine().registry(); }
    content::AssetCache& assets() { return app_->engine().assets(); }
    History& history() { return *history_; }
    EditorCamera& camera() { return camera_; }
    Gizmo& gizmo() { return gizmo_; }
    // Selected entities (live ids; the first is the one the inspector and gizmo show).
    std::vector<ecs::Entity> selection() const;
    void select(ecs::Entity e, bool add = false);
    const std::string& scenePath() const { return scenePath_; }
    const std::string& status() const { return status_; }
    const std::string& errorShown() const { return error_; }  // the error dialog's text; empty when none is open
    std::string title() const;  // the window title: the scene's name, '*' when unsaved
    bool playing() const { return playSnapshot_.has_value(); }
    const std::vector<std::string>& recentFiles() const { return recent_; }
    std::size_t pickQueriesBuilt() const { return pickBuilds_; }  // BVH builds for picking so far
    // The UI as last drawn (sRGB, top row first).
    content::ImageRgba8 readUi() const;

    // What the menu and file bar do (also reachable through the UI; returns false and shows the error on failure).
    bool openScene(const std::string& path);
    bool saveScene(const std::string& path);
    bool importGltf(const std::string& path, bool asReference);
    bool exportGltf(const std::string& path, bool selectionOnly);
    void play();
    void stop();
    void undo();
    void redo();
    void duplicateSelection();
    void deleteSelection();
    ecs::Entity createEntity(const std::string& name, ecs::Entity parent = ecs::kNullEntity);
    // Makes `parent` the parent of `child` keeping its world transform; false when the link would be a cycle.
    bool reparent(ecs::Entity child, ecs::Entity parent);
    void frameSelection();

private:
    EditorApp() = default;
    void makeCurrent();  // this editor's GL and ImGui contexts
    core::Expected<void> drawFrame(double dt);
    void drawUi(double dt);
    void drawMenu();
    void drawFileBar();
    void drawHierarchy();
    // One row and, when open, its children; `shown` (with a filter): the entities to draw.
    void drawHierarchyNode(ecs::Entity e, const std::unordered_set<std::uint64_t>* shown, int depth);
    void drawViewport(double dt);
    void viewportInput(double dt);
    void drawSelectionOverlays(ImDrawList* draw);
    void drawInspector();
    void drawHistory();
    void drawDialogs();
    void handleShortcuts();
    void requestQuit();  // asks first when there are unsaved changes
    void remember(const std::string& id);  // the last item's rectangle under `id`
    void showError(const std::string& message);
    void addRecent(const std::string& path);
    core::Expected<void> renderViewport(int width, int height);
    void pick(glm::vec2 pixel, bool add);

    EditorOptions options_;
    std::unique_ptr<runtime::App> app_;
    ::ImGuiContext* imgui_ = nullptr;
    UiInput input_;
    std::unique_ptr<History> history_;  // over the engine's registry (the same object across scene loads)
    EditorCamera camera_;
    Gizmo gizmo_;
    std::vector<ecs::Entity> selection_;  // recorded ids (History::recordedId)
    std::string scenePath_, status_, error_, screenshotError_;
    std::vector<std::string> recent_;
    char pathBuffer_[1024] = {};
    char filterBuffer_[128] = {};
    ecs::Entity renaming_;                 // recorded id of the entity being renamed in the hierarchy
    char renameBuffer_[256] = {};
    bool renameFocus_ = false;
    bool confirmQuit_ = false, quitting_ = false;
    std::optional<std::vector<EntityChange>> playSnapshot_;
    ViewportRect viewport_;
    std::map<std::string, ItemRect> items_, itemsDrawing_;
    render::FrameStats lastStats_;
    std::map<std::string, double> lastGpuMs_;
    bool viewportHovered_ = false;
    std::optional<render::RenderPath> pendingPath_;  // the path chosen in the viewport, applied next frame
    // The last pick's world and ray query, kept while the scene's draws do not change (ViewportPanel.cpp).
    std::unique_ptr<render::RenderWorld> pickWorld_;
    std::unique_ptr<reference::RayQuery> pickQuery_;
    std::uint64_t pickSignature_ = 0;
    std::size_t pickBuilds_ = 0;
    std::optional<ecs::Entity> dropOnRoot_;
    // Headless: the UI target the frame is drawn into (a window draws into its default framebuffer).
    render::gl::Texture2D uiColour_;
    render::gl::Framebuffer uiTarget_;
};

// The editor's command line over `options` (facet-editor's main; a game's editor passes its scene, input map and
// configureEngine): [SCENE] [--select NAME] [--headless] [--frames N] [--screenshot OUT.png]. The exit status.
int runEditor(int argc, char** argv, EditorOptions options);

}  // namespace facet::editor
