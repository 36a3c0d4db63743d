// The application loop (facet/runtime/App.hpp).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <system_error>

#include <facet/content/BuiltinScenes.hpp>
#include <facet/render/gl/Gl.hpp>
#include <facet/runtime/App.hpp>
#include <facet/runtime/InputScript.hpp>
#include <facet/runtime/SceneRenderer.hpp>

namespace facet::runtime {
namespace {

double clockSeconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::optional<std::filesystem::file_time_type> modified(const std::filesystem::path& p) {
    std::error_code ec;
    const auto t = std::filesystem::last_write_time(p, ec);
    if (ec) return std::nullopt;
    return t;
}

bool isShaderFile(const std::filesystem::path& p) {
    const auto ext = p.extension();
    return ext == ".glsl" || ext == ".vert" || ext == ".frag" || ext == ".comp";
}

}  // namespace

// The files hot reload watches and the modification times last seen.
struct App::Watched {
    std::filesystem::path scene, inputMap, shaders;
    std::optional<std::filesystem::file_time_type> sceneTime, inputMapTime;
    std::map<std::filesystem::path, std::filesystem::file_time_type> shaderTimes;

    std::map<std::filesystem::path, std::filesystem::file_time_type> scanShaders() const {
        std::map<std::filesystem::path, std::filesystem::file_time_type> times;
        if (shaders.empty()) return times;
        std::error_code ec;
        for (auto it = std::filesystem::recursive_directory_iterator(shaders, ec);
             !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
            if (it->is_regular_file(ec) && isShaderFile(it->path()))
                if (auto t = modified(it->path())) times[it->path()] = *t;
        }
        return times;
    }
};

core::Expected<std::unique_ptr<App>> App::create(AppSettings settings) {
    std::unique_ptr<App> app(new App());
#if defined(FACET_GL_DEBUG)
    settings.context.debug = true;  // GL-debug builds: KHR_debug output, and run() fails on any GL error
#endif
    app->settings_ = settings;
    auto context = createGlContext(settings.context);
    if (!context) return std::unexpected(context.error());
    app->context_ = std::move(*context);
    app->engine_ = std::make_unique<Engine>(settings.engine);
    if (settings.configureEngine) settings.configureEngine(*app->engine_);

    int width = 0, height = 0;
    app->context_->framebufferSize(width, height);
    render::RendererSettings rendererSettings = settings.renderer;
    rendererSettings.width = std::max(width, 1);
    rendererSettings.height = std::max(height, 1);
    if (auto made = app->replaceRenderer(rendererSettings); !made) return std::unexpected(made.error());

    if (!settings.inputMap.empty()) {
        auto map = loadInputMap(settings.inputMap);
        if (!map) return std::unexpected(map.error());
        app->input().setMap(std::move(*map));
    }
    if (!settings.inputScript.empty()) {
        auto script = loadInputScript(settings.inputScript);
        if (!script) return std::unexpected(script.error());
        app->script_ = std::make_unique<InputScriptPlayer>(std::move(*script));
    }
    if (!settings.scene.empty()) {
        if (auto loaded = app->engine_->loadScene(settings.scene); !loaded) return std::unexpected(loaded.error());
    }

    App* self = app.get();  // the App owns the context, so the callbacks never outlive it
    app->context_->setWindowEvents({[self](const InputEvent& e) { self->input().apply(e); },
                                    [self] { self->input().releaseAll(); }});
    app->context_->setVsync(settings.vsync);
    app->hotReload_ = settings.hotReload.value_or(app->context_->isWindow());
    app->watched_ = std::make_unique<Watched>();
    app->watch();
    return app;
}

App::~App() {
    // GL objects go while the context is still current: the renderer first, the context last.
    renderer_.reset();
    engine_.reset();
    context_.reset();
}

void App::onSceneLoaded(std::function<void(Engine&)> callback) { onSceneLoaded_ = std::move(callback); }

void App::watch() {
    Watched& w = *watched_;
    if (!settings_.scene.empty() && !content::isBuiltinScene(settings_.scene)) w.scene = settings_.scene;
    if (!settings_.inputMap.empty()) w.inputMap = settings_.inputMap;
    w.shaders = settings_.renderer.shaderDirectory;
    if (!w.scene.empty()) w.sceneTime = modified(w.scene);
    if (!w.inputMap.empty()) w.inputMapTime = modified(w.inputMap);
    w.shaderTimes = w.scanShaders();
}

void App::checkForChanges() {
    Watched& w = *watched_;
    // Each watched file reloads on its own; a failure keeps that file's last good state.
    auto settle = [&](const core::Expected<void>& result, const std::string& done) {
        if (!result) {
            lastReloadError_ = result.error().toString();
            std::fprintf(stderr, "facet: reload failed, keeping the last good state: %s\n", lastReloadError_.c_str());
            return;
        }
        lastReloadError_.clear();
        ++reloads_;
        std::fprintf(stderr, "facet: %s\n", done.c_str());
    };
    auto changed = [](const std::filesystem::path& file, std::optional<std::filesystem::file_time_type>& seen) {
        if (file.empty()) return false;
        const auto t = modified(file);
        if (!t || t == seen) return false;
        seen = t;
        return true;
    };
    if (changed(w.scene, w.sceneTime)) {
        auto replaced = engine_->replaceScene(w.scene.string());
        settle(replaced, "reloaded " + w.scene.string());
        if (replaced && onSceneLoaded_) onSceneLoaded_(*engine_);
    }
    if (changed(w.inputMap, w.inputMapTime)) {
        auto map = loadInputMap(w.inputMap.string());
        if (map) input().setMap(std::move(*map));
        settle(map ? core::Expected<void>{} : std::unexpected(map.error()), "reloaded " + w.inputMap.string());
    }
    if (!w.shaders.empty()) {
        auto times = w.scanShaders();
        if (times != w.shaderTimes) {
            w.shaderTimes = std::move(times);
            auto rebuilt = renderer_->reloadShaders();
            settle(rebuilt ? core::Expected<void>{} : std::unexpected(rebuilt.error()),
                   "rebuilt " + std::to_string(rebuilt.value_or(0)) + " shader variants from " + w.shaders.string());
        }
    }
}

double App::nextFrameSeconds() {
    const bool fixedTime = script_ || !context_->isWindow();
    if (fixedTime) return settings_.frameSeconds;
    const double now = clockSeconds();
    const double dt = lastFrameClock_ < 0.0 ? settings_.frameSeconds : now - lastFrameClock_;
    lastFrameClock_ = now;
    return std::clamp(dt, 0.0, settings_.maxFrameSeconds);
}

core::Expected<void> App::replaceRenderer(render::RendererSettings settings) {
    if (!settings.jobs) settings.jobs = &engine_->jobs();  // the engine outlives the renderer
    auto renderer = render::Renderer::create(settings);
    if (!renderer) return std::unexpected(renderer.error());
    renderer_ = std::move(*renderer);
    settings_.renderer = settings;
    return {};
}

core::Expected<void> App::updateAndRender(double dt) {
    int width = 0, height = 0;
    context_->framebufferSize(width, height);
    const bool minimised = width <= 0 || height <= 0;
    if (!minimised && (width != renderer_->width() || height != renderer_->height())) {
        if (auto r = renderer_->resize(width, height); !r) return std::unexpected(r.error());
    }
    using Clock = std::chrono::steady_clock;
    const auto updateStart = Clock::now();
    engine_->update(dt);
    lastFrame_ = AppFrame{};
    lastFrame_.updateMs = std::chrono::duration<double, std::milli>(Clock::now() - updateStart).count();
    elapsed_ += dt;
    ++frames_;
    if (minimised) {
        context_->waitEvents(0.1);  // nothing to show: do not spin
    } else {
        auto rendered = renderScene(*engine_, *renderer_, dt, settings_.ev100Override);
        if (!rendered) return std::unexpected(rendered.error());
        lastFrame_.stats = rendered->stats;
        lastFrame_.extractMs = rendered->extractMs;
        lastFrame_.rendered = true;
        if (context_->isWindow()) {
            renderer_->presentToDefaultFramebuffer();
            if (overlay_) overlay_();
            context_->swapBuffers();
        }
    }
    return {};
}

core::Expected<bool> App::frame() {
    AppControl& control = engine_->registry().context<AppControl>();
    if (control.quitRequested) return false;
    if (!sceneAnnounced_) {
        sceneAnnounced_ = true;
        if (onSceneLoaded_) onSceneLoaded_(*engine_);
    }
    Input& in = input();
    in.beginFrame();
    context_->pollEvents();
    if (context_->shouldClose()) {
        if (!closeGuard_ || closeGuard_()) return false;
        context_->cancelClose();
    }
    const double dt = nextFrameSeconds();
    // Frame i covers [elapsed, elapsed + dt): its scripted events arrive before its update.
    if (script_) script_->playUntil(elapsed_ + dt, in);
    if (hotReload_) {
        const double now = clockSeconds();
        if (now - lastCheck_ >= 0.25) {
            lastCheck_ = now;
            checkForChanges();
        }
    }

    if (frameBody_) {
        auto body = frameBody_(dt);
        elapsed_ += dt;
        ++frames_;
        if (!body) return std::unexpected(body.error());
        if (context_->isWindow()) context_->swapBuffers();
    } else if (auto done = updateAndRender(dt); !done) {
        return std::unexpected(done.error());
    }
    if (in.mouseCaptured() != mouseCaptured_) {
        mouseCaptured_ = in.mouseCaptured();
        context_->setCursorCaptured(mouseCaptured_);
    }
    if (control.quitRequested) return false;
    if (settings_.frames > 0 && frames_ >= std::uint64_t(settings_.frames)) return false;
    if (script_ && script_->finished(elapsed_)) return false;
    return true;
}

core::Expected<int> App::run() {
    for (;;) {
        auto more = frame();
        if (!more) return std::unexpected(more.error());
        if (!*more) break;
    }
#if defined(FACET_GL_DEBUG)
    if (const int errors = render::gl::takeErrorCount(); errors > 0)
        return core::fail("", "", std::to_string(errors) + " OpenGL errors during the run (GL-debug build; see the log)");
#endif
    return engine_->registry().context<AppControl>().exitCode;
}

}  // namespace facet::runtime
