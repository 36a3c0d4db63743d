#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <chrono>
#include <cstring>

#include <facet/content/SceneFormat.hpp>
#include <facet/ecs/Hierarchy.hpp>
#include <facet/render/extract/ExtractRenderWorld.hpp>
#include <facet/render/gl/Gl.hpp>

#include "EditorApp.hpp"
#include "Inspector.hpp"

namespace facet::editor {

core::Expected<std::unique_ptr<EditorApp>> EditorApp::create(const EditorOptions& options) {
    std::unique_ptr<EditorApp> app(new EditorApp());
    app->options_ = options;
    app->engine_ = std::make_unique<runtime::Engine>();
    if (auto loaded = app->engine_->loadScene(options.scene); !loaded) return std::unexpected(loaded.error());
    app->sceneName_ = options.scene;
    app->engine_->registry().each<ecs::Name>([&](ecs::Entity e, const ecs::Name& n) {
        if (n.value == options.select) app->selected_ = e;
    });
    std::strncpy(app->pathBuffer_, options.scene.c_str(), sizeof app->pathBuffer_ - 1);

    runtime::ContextOptions ctx;
    ctx.kind = runtime::ContextKind::Window;
    ctx.width = 1280;
    ctx.height = 720;
    ctx.title = "Facet editor";
    auto context = runtime::createGlContext(ctx);
    if (!context) return std::unexpected(context.error());
    app->context_ = std::move(*context);
    int w = 0, h = 0;
    app->context_->framebufferSize(w, h);
    render::RendererSettings settings;
    settings.width = w;
    settings.height = h;
    settings.gpuTimings = render::RendererSettings::GpuTimings::Pipelined;  // never stall the interactive loop
    auto renderer = render::Renderer::create(settings);
    if (!renderer) return std::unexpected(renderer.error());
    app->renderer_ = std::move(*renderer);

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini littering the working directory
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(static_cast<GLFWwindow*>(app->context_->nativeWindow()), true);
    ImGui_ImplOpenGL3_Init("#version 450 core");
    return app;
}

EditorApp::~EditorApp() {
    if (ImGui::GetCurrentContext()) {
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
    }
}

void EditorApp::loadScene(const std::string& path) {
    // Load into a fresh engine first: the current scene is replaced only when the new one loads cleanly.
    auto fresh = std::make_unique<runtime::Engine>();
    if (auto loaded = fresh->loadScene(path); !loaded) {
        status_ = "load failed: " + loaded.error().toString();
        return;
    }
    engine_ = std::move(fresh);
    sceneName_ = path;
    selected_ = ecs::kNullEntity;
    status_ = "loaded " + path;
}

void EditorApp::saveScene(const std::string& path) {
    auto saved = content::saveScene(path, engine_->registry(), engine_->assets());
    status_ = saved ? "saved " + path : "save failed: " + saved.error().toString();
}

void EditorApp::drawUi() {
    ecs::Registry& registry = engine_->registry();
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
        inspectEntity(registry, selected_, engine_->assets());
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

int EditorApp::run() {
    auto last = std::chrono::steady_clock::now();
    for (int frame = 0; !context_->shouldClose(); ++frame) {
        if (options_.frames > 0 && frame >= options_.frames) break;
        context_->pollEvents();
        const auto now = std::chrono::steady_clock::now();
        engine_->update(std::chrono::duration<double>(now - last).count());
        last = now;
        int w = 0, h = 0;
        context_->framebufferSize(w, h);
        if (w > 0 && h > 0) (void)renderer_->resize(w, h);
        render::ExtractSettings extract;
        extract.aspect = float(renderer_->width()) / float(std::max(renderer_->height(), 1));
        extract.warnings = &engine_->frameWarnings();
        auto stats = renderer_->render(render::extractRenderWorld(engine_->registry(), extract), engine_->assets());
        if (stats) {
            lastStats_ = *stats;
            for (const auto& p : stats->passes)
                if (p.gpuMs >= 0.0) lastGpuMs_[p.name] = p.gpuMs;  // pipelined results arrive a few frames late
        }
        render::gl::bindDefaultFramebuffer();
        renderer_->presentToDefaultFramebuffer();
        render::gl::invalidateStateCache();  // ImGui's back end changes GL state behind the cache

        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        drawUi();
        ImGui::Render();
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        render::gl::invalidateStateCache();

        if (!options_.screenshot.empty() && options_.frames > 0 && frame == options_.frames - 1) {
            content::ImageRgba8 shot{w, h, std::vector<std::uint8_t>(std::size_t(w) * std::size_t(h) * 4)};
            std::vector<std::uint8_t> bottomUp(shot.pixels.size());
            render::gl::readDefaultFramebufferRgba8(w, h, bottomUp.data());
            const std::size_t row = std::size_t(w) * 4;
            for (int y = 0; y < h; ++y)
                std::copy_n(&bottomUp[std::size_t(h - 1 - y) * row], row, &shot.pixels[std::size_t(y) * row]);
            if (auto ok = content::writeImage(options_.screenshot, shot); !ok) {
                std::fprintf(stderr, "facet-editor: error: %s\n", ok.error().toString().c_str());
                return 1;
            }
        }
        context_->swapBuffers();
    }
    return render::gl::takeErrorCount() == 0 ? 0 : 1;
}

}  // namespace facet::editor
