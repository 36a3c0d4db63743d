#pragma once
// The application layer a game is built on: it opens a window (GLFW) or a headless context (EGL), owns the
// Engine and the Renderer, and runs the loop
//
//   events (window or input script) -> Engine::update (fixed steps, frame systems, transforms)
//     -> extract + render -> present (windows) -> hot reload check
//
// handling resize (the renderer follows the framebuffer), minimise (no rendering while the framebuffer is 0x0),
// vsync, focus loss (held controls released) and a clean close. A game adds its systems to engine() and reads
// input from registry.context<Input>(); it ends the run with registry.context<AppControl>().quit(code).
//
// Time: a window's frames use real time, clamped to maxFrameSeconds so a stall (a breakpoint, a dragged
// window) does not arrive as one huge step. With an input script, or headless, every frame advances exactly
// frameSeconds, so a run is the same frame for frame on every machine: that is how games are tested.
//
// Hot reload (hotReload, on for windows): the scene file, the input map and, with a shader directory, the
// shaders are checked for changes four times a second; a changed file is reloaded without a restart. A file
// that no longer loads keeps the last good state and its error is printed (and kept in lastReloadError()).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <facet/content/Image.hpp>
#include <facet/core/Error.hpp>
#include <facet/render/Renderer.hpp>
#include <facet/runtime/Engine.hpp>
#include <facet/runtime/GlContext.hpp>
#include <facet/runtime/Input.hpp>

namespace facet::runtime {

struct AppSettings {
    ContextOptions context;             // window or headless, size, title, debug context
    EngineSettings engine;
    render::RendererSettings renderer;  // width and height follow the context's framebuffer; jobs default to the engine's
    bool vsync = true;                  // windows: wait for the display between frames
    double maxFrameSeconds = 0.25;      // windows: longer frames count as this long
    double frameSeconds = 1.0 / 60.0;   // headless or scripted: the fixed time each frame advances
    std::string scene;                  // a built-in scene name or a scene file; empty: start empty
    std::string inputMap;               // an input map file (InputMap.hpp); empty: no actions or axes
    std::string inputScript;            // an input script (InputScript.hpp); empty: none
    int frames = 0;                     // > 0: stop after this many frames
    std::optional<bool> hotReload;      // default: on for windows, off headless
    std::optional<float> ev100Override;
    // Runs on the new engine before the scene loads (asset policy, systems that must see the first load).
    std::function<void(Engine&)> configureEngine;
};

// What the last frame did and cost.
struct AppFrame {
    render::FrameStats stats;
    double updateMs = 0.0, extractMs = 0.0;
    bool rendered = false;  // false while minimised
};

// How a game ends the run from inside a system: registry.context<AppControl>().quit(0).
struct AppControl {
    bool quitRequested = false;
    int exitCode = 0;
    void quit(int code = 0) {
        quitRequested = true;
        exitCode = code;
    }
};

class App {
public:
    // Creates the context, the engine and the renderer, loads the input map and script, then the scene (so
    // onSceneLoaded set later still runs: call it before run()). Errors name the file and field.
    static core::Expected<std::unique_ptr<App>> create(AppSettings settings);
    ~App();
    App(const App&) = delete;
    App& operator=(const App&) = delete;

    Engine& engine() { return *engine_; }
    render::Renderer& renderer() { return *renderer_; }
    // A new renderer with other settings (the editor's render path switch); on failure the old one stays.
    core::Expected<void> replaceRenderer(render::RendererSettings settings);
    GlContext& context() { return *context_; }
    Input& input() { return engine_->registry().context<Input>(); }
    const AppSettings& settings() const { return settings_; }

    // Runs after every scene load (the first included, when run() starts; and every hot reload): a game finds
    // its entities by name or spawns what the scene does not hold.
    void onSceneLoaded(std::function<void(Engine&)> callback);

    // Frames until the window closes, AppControl::quit, `frames` or the script's quitAt. Returns the exit code
    // (AppControl's, else 0), or the error that stopped rendering.
    core::Expected<int> run();
    // One frame; false once the run should stop.
    core::Expected<bool> frame();

    // Draws over the presented frame, before the swap (windows): an editor's or a game's UI.
    void setOverlay(std::function<void()> overlay) { overlay_ = std::move(overlay); }
    // Replaces the update, render and overlay steps of every frame (window or headless): the editor, which runs
    // the engine only while playing and renders the scene at its viewport panel's size. App still polls events,
    // advances time, swaps and stops the run; the body's error stops it too.
    using FrameBody = std::function<core::Expected<void>(double frameSeconds)>;
    void setFrameBody(FrameBody body) { frameBody_ = std::move(body); }
    // Asked when the window's close button is pressed: false keeps the window open (an editor asking about
    // unsaved changes first). Without a guard a close ends the run.
    void setCloseGuard(std::function<bool()> guard) { closeGuard_ = std::move(guard); }

    std::uint64_t frameCount() const { return frames_; }
    const AppFrame& lastFrame() const { return lastFrame_; }
    double elapsedSeconds() const { return elapsed_; }  // frame time summed over the frames run
    // The last rendered frame, sRGB, top row first.
    content::ImageRgba8 readFrame() const { return renderer_->readColor(); }
    // The error of the last reload that failed (empty when the last one succeeded), and reloads done.
    const std::string& lastReloadError() const { return lastReloadError_; }
    int reloads() const { return reloads_; }
    // Checks the watched files now (what hot reload does four times a second).
    void checkForChanges();

private:
    App() = default;
    struct Watched;
    double nextFrameSeconds();
    core::Expected<void> updateAndRender(double dt);  // a frame's middle without a frame body: update, render, present
    void watch();

    AppSettings settings_;
    std::unique_ptr<GlContext> context_;
    std::unique_ptr<Engine> engine_;
    std::unique_ptr<render::Renderer> renderer_;
    std::unique_ptr<class InputScriptPlayer> script_;
    std::unique_ptr<Watched> watched_;
    std::function<void(Engine&)> onSceneLoaded_;
    std::function<void()> overlay_;
    FrameBody frameBody_;
    std::function<bool()> closeGuard_;
    AppFrame lastFrame_;
    bool sceneAnnounced_ = false;
    bool hotReload_ = false;
    bool mouseCaptured_ = false;
    std::uint64_t frames_ = 0;
    double elapsed_ = 0.0;
    double lastCheck_ = 0.0;
    double lastFrameClock_ = -1.0;
    std::string lastReloadError_;
    int reloads_ = 0;
};

}  // namespace facet::runtime
