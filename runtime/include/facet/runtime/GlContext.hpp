#pragma once
// An OpenGL 4.5 core context owned by the runtime: headless through EGL, or a GLFW window. render/ is handed a
// current context and never creates one.
#include <functional>
#include <memory>
#include <string>

#include <facet/core/Error.hpp>
#include <facet/runtime/Input.hpp>

namespace facet::runtime {

enum class ContextKind {
    Auto,      // a window when a display exists ($DISPLAY or $WAYLAND_DISPLAY), else headless
    Headless,  // EGL: the device platform when a hardware GPU driver offers it, else Mesa's surfaceless platform
    Window,    // GLFW
};

struct ContextOptions {
    ContextKind kind = ContextKind::Auto;
    int width = 1280;
    int height = 720;
    std::string title = "Facet";
    bool debug = false;    // request a debug context (KHR_debug output)
    bool visible = true;   // windows only
};

// What a window reports to the App: input events (keys, mouse buttons, cursor in framebuffer pixels, wheel;
// gamepads are polled in pollEvents and their changes reported the same way) and the loss of focus.
struct WindowEvents {
    std::function<void(const InputEvent&)> input;
    std::function<void()> focusLost;
};

class GlContext {
public:
    virtual ~GlContext() = default;
    virtual void makeCurrent() = 0;
    virtual std::string platform() const = 0;  // "egl-device", "egl-surfaceless", "glfw"
    virtual bool isWindow() const = 0;
    virtual bool shouldClose() const { return false; }
    virtual void cancelClose() {}  // a window whose close was refused (App::setCloseGuard) stays open
    virtual void pollEvents() {}
    virtual void swapBuffers() {}
    virtual void framebufferSize(int& width, int& height) const = 0;
    // Windows only; headless contexts ignore these.
    virtual void setWindowEvents(WindowEvents) {}
    virtual void setVsync(bool) {}
    virtual void setCursorCaptured(bool) {}
    virtual void waitEvents(double /*seconds*/) {}  // sleeps until an event or the timeout (minimised windows)
    // The GLFWwindow* of a window context (for UI back ends such as Dear ImGui's); null when headless.
    virtual void* nativeWindow() const { return nullptr; }
};

// Creates the context, makes it current, loads GL and applies Facet's per-context set-up (reversed-Z clip
// control, KHR_debug routing when `debug`). Fails with what was tried and why.
core::Expected<std::unique_ptr<GlContext>> createGlContext(const ContextOptions& options);

core::Expected<std::unique_ptr<GlContext>> createEglHeadlessContext(const ContextOptions& options);
core::Expected<std::unique_ptr<GlContext>> createGlfwWindowContext(const ContextOptions& options);

}  // namespace facet::runtime
