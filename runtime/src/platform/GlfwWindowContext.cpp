// A GLFW window with an OpenGL 4.5 core context, and its input: GLFW's key, button, cursor, scroll and focus
// callbacks become InputEvents, and gamepads (GLFW's SDL_GameControllerDB mapping) are polled once per
// pollEvents, their changes reported as events too.
#include <GLFW/glfw3.h>

#include <array>
#include <string>

#include <facet/runtime/GlContext.hpp>

namespace facet::runtime {
namespace {

std::string gLastGlfwError;
void onGlfwError(int code, const char* description) {
    gLastGlfwError = "GLFW error " + std::to_string(code) + ": " + (description ? description : "");
}

std::optional<Key> keyFromGlfw(int key) {
    if (key >= GLFW_KEY_A && key <= GLFW_KEY_Z) return Key(int(Key::A) + (key - GLFW_KEY_A));
    if (key >= GLFW_KEY_0 && key <= GLFW_KEY_9) return Key(int(Key::Num0) + (key - GLFW_KEY_0));
    if (key >= GLFW_KEY_F1 && key <= GLFW_KEY_F12) return Key(int(Key::F1) + (key - GLFW_KEY_F1));
    switch (key) {
    case GLFW_KEY_SPACE: return Key::Space;
    case GLFW_KEY_ENTER: return Key::Enter;
    case GLFW_KEY_KP_ENTER: return Key::Enter;
    case GLFW_KEY_ESCAPE: return Key::Escape;
    case GLFW_KEY_TAB: return Key::Tab;
    case GLFW_KEY_BACKSPACE: return Key::Backspace;
    case GLFW_KEY_LEFT: return Key::Left;
    case GLFW_KEY_RIGHT: return Key::Right;
    case GLFW_KEY_UP: return Key::Up;
    case GLFW_KEY_DOWN: return Key::Down;
    case GLFW_KEY_LEFT_SHIFT: return Key::LeftShift;
    case GLFW_KEY_RIGHT_SHIFT: return Key::RightShift;
    case GLFW_KEY_LEFT_CONTROL: return Key::LeftControl;
    case GLFW_KEY_RIGHT_CONTROL: return Key::RightControl;
    case GLFW_KEY_LEFT_ALT: return Key::LeftAlt;
    case GLFW_KEY_RIGHT_ALT: return Key::RightAlt;
    default: return std::nullopt;
    }
}

class GlfwWindowContext final : public GlContext {
public:
    explicit GlfwWindowContext(GLFWwindow* window) : window_(window) {
        glfwSetWindowUserPointer(window_, this);
        glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int) {
            if (action == GLFW_REPEAT) return;
            if (auto k = keyFromGlfw(key)) self(w)->send(action == GLFW_PRESS ? InputEvent::press(control(*k)) : InputEvent::release(control(*k)));
        });
        glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int button, int action, int) {
            if (button < 0 || button >= int(kMouseButtonCount)) return;
            const Control c = control(MouseButton(button));
            self(w)->send(action == GLFW_PRESS ? InputEvent::press(c) : InputEvent::release(c));
        });
        glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double x, double y) {
            // GLFW reports window coordinates; Input speaks framebuffer pixels (they differ on HiDPI screens).
            int ww = 1, wh = 1, fw = 1, fh = 1;
            glfwGetWindowSize(w, &ww, &wh);
            glfwGetFramebufferSize(w, &fw, &fh);
            const double sx = ww > 0 ? double(fw) / ww : 1.0, sy = wh > 0 ? double(fh) / wh : 1.0;
            self(w)->send(InputEvent::mouseMove(vec2(float(x * sx), float(y * sy))));
        });
        glfwSetScrollCallback(window_, [](GLFWwindow* w, double x, double y) {
            self(w)->send(InputEvent::scroll(vec2(float(x), float(y))));
        });
        glfwSetWindowFocusCallback(window_, [](GLFWwindow* w, int focused) {
            if (!focused && self(w)->events_.focusLost) self(w)->events_.focusLost();
        });
    }
    ~GlfwWindowContext() override {
        glfwDestroyWindow(window_);
        glfwTerminate();
    }
    void makeCurrent() override { glfwMakeContextCurrent(window_); }
    std::string platform() const override { return "glfw"; }
    bool isWindow() const override { return true; }
    bool shouldClose() const override { return glfwWindowShouldClose(window_); }
    void cancelClose() override { glfwSetWindowShouldClose(window_, GLFW_FALSE); }
    void pollEvents() override {
        glfwPollEvents();
        pollGamepads();
    }
    void waitEvents(double seconds) override {
        glfwWaitEventsTimeout(seconds);
        pollGamepads();
    }
    void swapBuffers() override { glfwSwapBuffers(window_); }
    void framebufferSize(int& w, int& h) const override { glfwGetFramebufferSize(window_, &w, &h); }
    void* nativeWindow() const override { return window_; }
    void setWindowEvents(WindowEvents events) override { events_ = std::move(events); }
    void setVsync(bool on) override { glfwSwapInterval(on ? 1 : 0); }
    void setCursorCaptured(bool captured) override {
        glfwSetInputMode(window_, GLFW_CURSOR, captured ? GLFW_CURSOR_DISABLED : GLFW_CURSOR_NORMAL);
        if (captured && glfwRawMouseMotionSupported()) glfwSetInputMode(window_, GLFW_RAW_MOUSE_MOTION, GLFW_TRUE);
    }

private:
    static GlfwWindowContext* self(GLFWwindow* w) { return static_cast<GlfwWindowContext*>(glfwGetWindowUserPointer(w)); }
    void send(const InputEvent& e) {
        if (events_.input) events_.input(e);
    }
    // Pads are GLFW joysticks 0..kMaxGamepads-1 with a gamepad mapping; a pad that disconnects reads as
    // released and centred.
    void pollGamepads() {
        for (int pad = 0; pad < kMaxGamepads; ++pad) {
            GLFWgamepadstate state{};
            if (!glfwJoystickIsGamepad(GLFW_JOYSTICK_1 + pad) || !glfwGetGamepadState(GLFW_JOYSTICK_1 + pad, &state)) {
                state = {};
                state.axes[GLFW_GAMEPAD_AXIS_LEFT_TRIGGER] = state.axes[GLFW_GAMEPAD_AXIS_RIGHT_TRIGGER] = -1.0f;
            }
            GLFWgamepadstate& last = pads_[std::size_t(pad)];
            for (std::size_t b = 0; b < kGamepadButtonCount; ++b) {
                if (state.buttons[b] == last.buttons[b]) continue;
                const Control c = control(GamepadButton(b), pad);
                send(state.buttons[b] == GLFW_PRESS ? InputEvent::press(c) : InputEvent::release(c));
            }
            for (std::size_t a = 0; a < kGamepadAxisCount; ++a)
                if (state.axes[a] != last.axes[a]) send(InputEvent::gamepadAxisMove(pad, GamepadAxis(a), state.axes[a]));
            last = state;
        }
    }

    GLFWwindow* window_;
    WindowEvents events_;
    std::array<GLFWgamepadstate, kMaxGamepads> pads_ = [] {
        std::array<GLFWgamepadstate, kMaxGamepads> rest{};
        for (auto& p : rest) p.axes[GLFW_GAMEPAD_AXIS_LEFT_TRIGGER] = p.axes[GLFW_GAMEPAD_AXIS_RIGHT_TRIGGER] = -1.0f;
        return rest;
    }();
};

}  // namespace

core::Expected<std::unique_ptr<GlContext>> createGlfwWindowContext(const ContextOptions& options) {
    glfwSetErrorCallback(onGlfwError);
    if (!glfwInit()) return core::fail("", "window", "cannot initialise GLFW: " + gLastGlfwError);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, options.debug ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_VISIBLE, options.visible ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_SRGB_CAPABLE, GLFW_FALSE);  // the tonemap pass writes sRGB-encoded values itself
    GLFWwindow* window = glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
    if (!window) {
        const std::string reason = gLastGlfwError;
        glfwTerminate();
        return core::fail("", "window", "cannot create an OpenGL 4.5 core window: " + reason);
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(1);
    return std::make_unique<GlfwWindowContext>(window);
}

}  // namespace facet::runtime
