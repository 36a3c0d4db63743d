#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include <facet/content/BuiltinScenes.hpp>
#include <facet/content/GltfExporter.hpp>
#include <facet/content/GltfImporter.hpp>
#include <facet/content/SceneFormat.hpp>
#include <facet/ecs/Hierarchy.hpp>
#include <facet/ecs/Prefab.hpp>
#include <facet/render/gl/Gl.hpp>

#include <facet/editor/EditorApp.hpp>
#include "SceneEdits.hpp"

namespace facet::editor {
namespace {

std::filesystem::path recentFilesPath() {
    const char* config = std::getenv("XDG_CONFIG_HOME");
    const char* home = std::getenv("HOME");
    if (config && *config) return std::filesystem::path(config) / "facet" / "editor-recent.txt";
    if (home && *home) return std::filesystem::path(home) / ".config" / "facet" / "editor-recent.txt";
    return {};
}

constexpr std::size_t kRecentFiles = 8;

}  // namespace

core::Expected<std::unique_ptr<EditorApp>> EditorApp::create(const EditorOptions& options) {
    std::unique_ptr<EditorApp> editor(new EditorApp());
    editor->options_ = options;
    runtime::AppSettings settings;
    settings.context.kind = options.headless ? runtime::ContextKind::Headless : runtime::ContextKind::Window;
    settings.context.width = options.width;
    settings.context.height = options.height;
    settings.context.title = "Facet editor";
    settings.context.debug = options.debugContext;
    settings.scene = options.scene;
    settings.frames = options.frames;
    settings.hotReload = false;  // the editor saves the file it shows: reloading it would drop the selection and history
    settings.renderer.width = 320;
    settings.renderer.height = 180;
    settings.renderer.gpuTimings = render::RendererSettings::GpuTimings::Pipelined;  // never stall the interactive loop
    settings.configureEngine = options.configureEngine;
    settings.inputMap = options.inputMap;
    auto app = runtime::App::create(settings);
    if (!app) return std::unexpected(app.error());
    editor->app_ = std::move(*app);
    editor->history_ = std::make_unique<History>(editor->app_->engine().registry());
    const bool builtin = content::isBuiltinScene(options.scene);
    editor->scenePath_ = builtin ? std::string() : options.scene;
    std::strncpy(editor->pathBuffer_, editor->scenePath_.c_str(), sizeof editor->pathBuffer_ - 1);
    editor->registry().each<ecs::Name>([&](ecs::Entity e, const ecs::Name& n) {
        if (!options.select.empty() && n.value == options.select && editor->selection_.empty()) editor->selection_.push_back(e);
    });
    editor->camera_ = cameraFromScene(editor->registry());
    if (!options.headless) {
        if (const auto path = recentFilesPath(); !path.empty()) {
            std::ifstream in(path);
            for (std::string line; std::getline(in, line) && editor->recent_.size() < kRecentFiles;)
                if (!line.empty()) editor->recent_.push_back(line);
        }
    }

    IMGUI_CHECKVERSION();
    // Each editor its own ImGui context, made current with its GL context for its frames (two may be open).
    editor->imgui_ = ImGui::CreateContext();
    ImGui::SetCurrentContext(editor->imgui_);
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // the layout is computed from the window size; no imgui.ini in the working directory
    ImGui::StyleColorsDark();
    if (options.headless) {
        io.DisplaySize = ImVec2(float(options.width), float(options.height));
        io.BackendPlatformName = "facet-editor-headless";
        editor->uiColour_ = render::gl::Texture2D::create(options.width, options.height, render::gl::Format::Rgba8);
        const render::gl::Texture2D* colours[] = {&editor->uiColour_};
        auto target = render::gl::Framebuffer::create(colours, nullptr);
        if (!target) return std::unexpected(target.error());
        editor->uiTarget_ = std::move(*target);
    } else {
        // After the App's own GLFW callbacks: ImGui's back end chains to them, so the engine's Input still sees input.
        ImGui_ImplGlfw_InitForOpenGL(static_cast<GLFWwindow*>(editor->app_->context().nativeWindow()), true);
    }
    ImGui_ImplOpenGL3_Init("#version 450 core");
    EditorApp* self = editor.get();
    editor->app_->setFrameBody([self](double dt) { return self->drawFrame(dt); });
    editor->app_->setCloseGuard([self] {
        if (!self->history_->dirty() || self->quitting_) return true;
        self->confirmQuit_ = true;  // asked in drawDialogs; the window stays open
        return false;
    });
    return editor;
}

EditorApp::~EditorApp() {
    if (imgui_) {
        makeCurrent();
        ImGui_ImplOpenGL3_Shutdown();
        if (!options_.headless) ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext(imgui_);
    }
}

void EditorApp::makeCurrent() {
    app_->context().makeCurrent();
    render::gl::invalidateStateCache();  // the cache described the other context
    ImGui::SetCurrentContext(imgui_);
}

std::vector<ecs::Entity> EditorApp::selection() const {
    std::vector<ecs::Entity> live;
    for (ecs::Entity id : selection_)
        if (const ecs::Entity e = history_->resolve(id); !e.isNull()) live.push_back(e);
    return live;
}

void EditorApp::select(ecs::Entity e, bool add) {
    if (!add) selection_.clear();
    if (e.isNull() || !registry().valid(e)) return;
    const ecs::Entity id = history_->recordedId(e);
    auto it = std::find(selection_.begin(), selection_.end(), id);
    if (it != selection_.end() && add) selection_.erase(it);
    else if (it == selection_.end()) selection_.push_back(id);
}

std::string EditorApp::title() const {
    const std::string name = scenePath_.empty() ? (options_.scene.empty() ? "untitled" : options_.scene)
                                                : std::filesystem::path(scenePath_).filename().string();
    return "Facet editor - " + name + (history_->dirty() ? " *" : "") + (playing() ? " (playing)" : "");
}

std::optional<ItemRect> EditorApp::itemRect(const std::string& id) const {
    auto it = items_.find(id);
    if (it == items_.end()) return std::nullopt;
    return it->second;
}

void EditorApp::remember(const std::string& id) {
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    itemsDrawing_[id] = ItemRect{{a.x, a.y}, {b.x, b.y}};
}

void EditorApp::showError(const std::string& message) {
    error_ = message;
    status_ = "error: " + message;
}

void EditorApp::addRecent(const std::string& path) {
    const std::string absolute = std::filesystem::absolute(path).lexically_normal().string();
    recent_.erase(std::remove(recent_.begin(), recent_.end(), absolute), recent_.end());
    recent_.insert(recent_.begin(), absolute);
    if (recent_.size() > kRecentFiles) recent_.resize(kRecentFiles);
    if (options_.headless) return;  // tests leave the user's settings alone
    if (const auto file = recentFilesPath(); !file.empty()) {
        std::error_code ec;
        std::filesystem::create_directories(file.parent_path(), ec);
        std::ofstream out(file, std::ios::trunc);
        for (const std::string& r : recent_) out << r << '\n';
    }
}

bool EditorApp::openScene(const std::string& path) {
    if (playing()) stop();
    // replaceScene loads into a scratch engine first: the current scene is replaced only when the new one loads.
    if (auto loaded = app_->engine().replaceScene(path); !loaded) {
        showError("could not open " + path + ": " + loaded.error().toString());
        return false;
    }
    history_->clear();
    selection_.clear();
    scenePath_ = content::isBuiltinScene(path) ? std::string() : path;
    options_.scene = path;
    camera_ = cameraFromScene(registry());
    if (!scenePath_.empty()) addRecent(path);
    status_ = "opened " + path;
    return true;
}

bool EditorApp::saveScene(const std::string& path) {
    if (playing()) {
        // The world is the game's now; the edited one comes back on Stop.
        showError("save: stop playing first (the file would hold the game's state, not the edited scene)");
        return false;
    }
    if (path.empty()) {
        showError("save: no file name (type one into the file field)");
        return false;
    }
    // Atomic (content::saveScene writes a temporary file and renames it): a failed save leaves the old file.
    if (auto saved = content::saveScene(path, registry(), assets()); !saved) {
        showError("could not save " + path + ": " + saved.error().toString());
        return false;
    }
    history_->markSaved();
    scenePath_ = path;
    addRecent(path);
    status_ = "saved " + path;
    return true;
}

bool EditorApp::importGltf(const std::string& path, bool asReference) {
    if (playing()) {
        showError("import: stop playing first (Stop would drop what was imported)");
        return false;
    }
    auto result = importModel(registry(), assets(), *history_, path, asReference, scenePath_);
    if (!result) {
        showError("could not import " + path + ": " + result.error().toString());
        return false;
    }
    select(*result);
    status_ = std::string(asReference ? "referenced " : "imported ") + path;
    return true;
}

bool EditorApp::exportGltf(const std::string& path, bool selectionOnly) {
    ecs::updateWorldTransforms(registry());
    core::Expected<void> written = selectionOnly ? exportSubtrees(path, registry(), assets(), selection())
                                                 : content::exportGltf(path, registry(), assets());
    if (!written) {
        showError("could not export " + path + ": " + written.error().toString());
        return false;
    }
    status_ = "exported " + path;
    return true;
}

void EditorApp::play() {
    if (playing()) return;
    ecs::updateWorldTransforms(registry());
    playSnapshot_ = captureWorld(registry(), *history_);
    if (options_.onPlay) options_.onPlay(app_->engine());
    status_ = "playing";
}

void EditorApp::stop() {
    if (!playing()) return;
    restoreWorld(registry(), *history_, *playSnapshot_);
    playSnapshot_.reset();
    ecs::updateWorldTransforms(registry());
    status_ = "stopped: the edited world is back";
}

void EditorApp::undo() {
    if (playing()) return;
    history_->undo();
}

void EditorApp::redo() {
    if (playing()) return;
    history_->redo();
}

void EditorApp::duplicateSelection() {
    const auto copies = duplicateSubtrees(registry(), *history_, selection());
    selection_.clear();
    for (ecs::Entity c : copies) select(c, true);
}

void EditorApp::deleteSelection() {
    // The selection keeps the deleted ids: undoing the delete brings them back selected.
    deleteSubtrees(registry(), *history_, selection());
}

ecs::Entity EditorApp::createEntity(const std::string& name, ecs::Entity parent) {
    const ecs::Entity e = editor::createEntity(registry(), *history_, name, parent);
    select(e);
    return e;
}

bool EditorApp::reparent(ecs::Entity child, ecs::Entity parent) {
    return reparentKeepingWorld(registry(), *history_, child, parent);
}

void EditorApp::frameSelection() {
    ecs::updateWorldTransforms(registry());
    const auto sphere = boundingSphere(registry(), assets(), selection().empty() ? allEntities(registry()) : selection());
    if (sphere) camera_.frame(sphere->first, sphere->second);
}

content::ImageRgba8 EditorApp::readUi() const {
    const int w = options_.width, h = options_.height;
    content::ImageRgba8 shot{w, h, std::vector<std::uint8_t>(std::size_t(w) * std::size_t(h) * 4)};
    std::vector<std::uint8_t> bottomUp(shot.pixels.size());
    if (options_.headless) uiTarget_.readRgba8(0, w, h, bottomUp.data());
    else render::gl::readDefaultFramebufferRgba8(w, h, bottomUp.data());
    const std::size_t row = std::size_t(w) * 4;
    for (int y = 0; y < h; ++y) std::copy_n(&bottomUp[std::size_t(h - 1 - y) * row], row, &shot.pixels[std::size_t(y) * row]);
    return shot;
}

core::Expected<void> EditorApp::drawFrame(double dt) {
    ImGuiIO& io = ImGui::GetIO();
    int width = options_.width, height = options_.height;
    if (options_.headless) {
        io.DeltaTime = float(dt);
        input_.apply(io);
    } else {
        app_->context().framebufferSize(width, height);
        ImGui_ImplGlfw_NewFrame();
    }
    if (width <= 0 || height <= 0) return {};  // minimised
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    itemsDrawing_.clear();
    // The engine's systems run only while playing; editing needs only the transforms propagated.
    if (playing()) {
        app_->engine().update(dt);
        // A game that ends its run (AppControl::quit) ends the play session, not the editor.
        runtime::AppControl& control = registry().context<runtime::AppControl>();
        if (control.quitRequested && !quitting_) {
            const int code = control.exitCode;
            control = runtime::AppControl{};
            stop();
            status_ = "the game ended its run (exit code " + std::to_string(code) + "): stopped";
        }
    } else {
        ecs::updateWorldTransforms(registry());
    }
    drawUi(dt);
    ImGui::Render();
    items_ = itemsDrawing_;

    render::gl::invalidateStateCache();  // ImGui's back end changes GL state behind the cache
    if (options_.headless) uiTarget_.bind();
    else render::gl::bindDefaultFramebuffer();
    glViewport(0, 0, width, height);
    glClearColor(0.08f, 0.08f, 0.09f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    render::gl::invalidateStateCache();
    if (!options_.headless) glfwSetWindowTitle(static_cast<GLFWwindow*>(app_->context().nativeWindow()), title().c_str());

    if (!options_.screenshot.empty() && options_.frames > 0 && app_->frameCount() + 1 == std::uint64_t(options_.frames))
        if (auto ok = content::writeImage(options_.screenshot, readUi()); !ok) screenshotError_ = ok.error().toString();
    return {};
}

core::Expected<bool> EditorApp::frame() {
    makeCurrent();
    return app_->frame();
}

int EditorApp::run() {
    makeCurrent();
    auto ran = app_->run();
    if (!ran) {
        std::fprintf(stderr, "facet-editor: error: %s\n", ran.error().toString().c_str());
        return 1;
    }
    if (!screenshotError_.empty()) {
        std::fprintf(stderr, "facet-editor: error: %s\n", screenshotError_.c_str());
        return 1;
    }
    return *ran;
}

}  // namespace facet::editor
