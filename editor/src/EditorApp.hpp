#pragma once
// The editor: a runtime::App window showing the scene through the runtime's renderer, with Dear ImGui panels to pick an
// entity, edit its components, and load or save scenes. Loading replaces the current scene only when the new
// file loads cleanly; saving is atomic (the old file survives a failed save).
#include <map>
#include <memory>
#include <optional>
#include <string>

#include <facet/render/Renderer.hpp>
#include <facet/runtime/App.hpp>

namespace facet::editor {

struct EditorOptions {
    std::string scene = "showcase";
    int frames = 0;          // > 0: quit after this many frames (automated runs)
    std::string screenshot;  // with frames: write the final window contents (UI included) here
    std::string select;      // name of an entity to select at start
};

class EditorApp {
public:
    static core::Expected<std::unique_ptr<EditorApp>> create(const EditorOptions& options);
    ~EditorApp();
    // Runs until the window closes (or options.frames have been shown). Returns the exit status.
    int run();

private:
    EditorApp() = default;
    void drawUi();
    void drawOverlay();  // the UI over the presented frame (App::setOverlay), and the screenshot
    void loadScene(const std::string& path);
    void saveScene(const std::string& path);

    EditorOptions options_;
    std::unique_ptr<runtime::App> app_;  // the window, the engine, the renderer and the loop
    std::string sceneName_;
    std::string screenshotError_;
    std::string status_;
    char pathBuffer_[512] = {};
    ecs::Entity selected_;
    render::FrameStats lastStats_;
    std::map<std::string, double> lastGpuMs_;  // newest GPU time per pass
};

}  // namespace facet::editor
