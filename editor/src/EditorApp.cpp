#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <cstring>

#include <facet/content/SceneFormat.hpp>
#include <facet/ecs/Hierarchy.hpp>
#include <facet/render/extract/ExtractRenderWorld.hpp>
#include <facet/render/gl/Gl.hpp>

#include "EditorApp.hpp"
#include "Inspector.hpp"

namespace facet::editor {

core::Expected<std::unique_ptr<EditorApp>> EditorApp::create(const EditorOptions& options) {
    std::unique_ptr<EditorApp> editor(new EditorApp());
    editor->options_ = options;
    runtime::AppSettings settings;
    settings.context.kind = runtime::ContextKind::Window;
    settings.context.width = 1280;
    settings.context.height = 720;
    settings.context.title = "Facet editor";
    settings.scene = options.scene;
    settings.frames = options.frames;
    settings.hotReload = false;  // the editor saves the file it shows: reloading it would drop the selection
    settings.renderer.gpuTimings = render::RendererSettings::GpuTimings::Pipelined;  // never stall the interactive loop
    auto app = runtime::App::create(settings);
    if (!app) return std::unexpected(app.error());
    editor->app_ = std::move(*app);
    editor->sceneName_ = options.scene;
    editor->app_->engine().registry().each<ecs::Name>([&](ecs::Entity e, const ecs::Name& n) {
        if (n.value == options.select) editor->selected_ = e;
    });
    std::strncpy(editor->pathBuffer_, options.scene.c_str(), sizeof editor->pathBuffer_ - 1);

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini littering the working directory
    ImGui::StyleColorsDark();
    // After the App's own GLFW callbacks: ImGui's back end chains to them, so the engine's Input still sees input.
    ImGui_ImplGlfw_InitForOpenGL(static_cast<GLFWwindow*>(editor->app_->context().nativeWindow()), true);
    ImGui_ImplOpenGL3_Init("#version 450 core");
    EditorApp* self = editor.get();
    editor->app_->setOverlay([self] { self->drawOverlay(); });
    return editor;
}

EditorApp::~EditorApp() {
    if (ImGui::GetCurrentContext()) {
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
    }
}

void EditorApp::loadScene(const std::string& path) {
    // replaceScene loads into a scratch engine first: the current scene is replaced only when the new one loads.
    if (auto loaded = app_->engine().replaceScene(path); !loaded) {
        status_ = "load failed: " + loaded.error().toString();
        return;
    }
    sceneName_ = path;
    selected_ = ecs::kNullEntity;
    status_ = "loaded " + path;
}

void EditorApp::saveScene(const std::string& path) {
    auto saved = content::saveScene(path, app_->engine().registry(), app_->engine().assets());
    status_ = saved ? "saved " + path : "save failed: " + saved.error().toString();
}

void EditorApp::drawUi() {
    ecs::Registry& registry = app_->engine().registry();
    ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(300, 420), ImGuiCond_FirstUseEver);
    ImGui::Begin("Scene");
    ImGui::InputText("file", pathBuffer_, sizeof pathBuffer_);
    if (ImGui::Button("Load")) loadScene(pathBuffer_);
    ImGui::SameLine();
    if (ImGui::Button("Save")) saveScene(pathBuffer_);
    if (!status_.empty()) ImGui::TextWrapped("%s", status_.c_str());
    ImGui::Separator();
    if (ImGui::Button("New entity")) {
        selected_ = registry.create();
        registry.emplace<ecs::Name>(selected_, ecs::Name{"Entity"});
        registry.emplace<ecs::Transform>(selected_);
    }
    ImGui::SameLine();
    if (ImGui::Button("Delete") && registry.valid(selected_)) {
        ecs::destroyRecursive(registry, selected_);
        selected_ = ecs::kNullEntity;
    }
    ImGui::BeginChild("entities");
    registry.eachEntity([&](ecs::Entity e) {
        const ecs::Name* n = registry.tryGet<ecs::Name>(e);
        const std::string label = (n ? n->value : "entity") + "##" + std::to_string(e.packed());
        if (ImGui::Selectable(label.c_str(), e == selected_)) selected_ = e;
    });
    ImGui::EndChild();
    ImGui::End();

    ImGui::SetNextWindowPos(ImVec2(970, 10), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(300, 600), ImGuiCond_FirstUseEver);
    ImGui::Begin("Inspector");
    if (registry.valid(selected_)) {
        inspectEntity(registry, selected_, app_->engine().assets());
    } else {
        ImGui::TextUnformatted("Select an entity in the Scene panel.");
    }
    ImGui::End();

    ImGui::SetNextWindowPos(ImVec2(10, 640), ImGuiCond_FirstUseEver);
    ImGui::Begin("Frame", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
    ImGui::Text("%s | %zu draws | %zu lights | %zu shader variants", sceneName_.c_str(), lastStats_.drawCount,
                lastStats_.lightCount, lastStats_.shaderVariants);
    ImGui::Text("cpu %.2f ms", lastStats_.cpuMs);
    for (const auto& p : lastStats_.passes) {
        ImGui::SameLine();
        auto it = lastGpuMs_.find(p.name);
        ImGui::Text("| %s %.2f ms", p.name.c_str(), it == lastGpuMs_.end() ? 0.0 : it->second);
    }
    ImGui::End();
}

void EditorApp::drawOverlay() {
    const render::FrameStats& stats = app_->lastFrame().stats;
    lastStats_ = stats;
    for (const auto& p : stats.passes)
        if (p.gpuMs >= 0.0) lastGpuMs_[p.name] = p.gpuMs;  // pipelined results arrive a few frames late
    render::gl::bindDefaultFramebuffer();  // the UI draws over the presented frame
    render::gl::invalidateStateCache();    // ImGui's back end changes GL state behind the cache
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    drawUi();
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    render::gl::invalidateStateCache();

    if (!options_.screenshot.empty() && options_.frames > 0 && app_->frameCount() == std::uint64_t(options_.frames)) {
        int w = 0, h = 0;
        app_->context().framebufferSize(w, h);
        content::ImageRgba8 shot{w, h, std::vector<std::uint8_t>(std::size_t(w) * std::size_t(h) * 4)};
        std::vector<std::uint8_t> bottomUp(shot.pixels.size());
        render::gl::readDefaultFramebufferRgba8(w, h, bottomUp.data());
        const std::size_t row = std::size_t(w) * 4;
        for (int y = 0; y < h; ++y)
            std::copy_n(&bottomUp[std::size_t(h - 1 - y) * row], row, &shot.pixels[std::size_t(y) * row]);
        if (auto ok = content::writeImage(options_.screenshot, shot); !ok) screenshotError_ = ok.error().toString();
    }
}

int EditorApp::run() {
    auto ran = app_->run();
    if (!ran) {
        std::fprintf(stderr, "facet-editor: error: %s\n", ran.error().toString().c_str());
        return 1;
    }
    if (!screenshotError_.empty()) {
        std::fprintf(stderr, "facet-editor: error: %s\n", screenshotError_.c_str());
        return 1;
    }
    return render::gl::takeErrorCount() == 0 ? 0 : 1;
}

}  // namespace facet::editor
