#pragma once
// Input as an ECS resource: `registry.context<runtime::Input>()` holds the keyboard, mouse and gamepads as the
// App saw them, the named actions and axes of the game's input map (InputMap.hpp), and the edges (pressed,
// released) of every digital control.
//
// Edges and fixed steps. A frame runs 0, 1 or several fixed steps (Engine.hpp), so edges kept per frame are
// wrong for fixed-step systems: a press in a frame that runs no step is lost, and one in a frame that runs
// three is seen three times (Bevy issue #6183). Input keeps two sets of edge counts: the frame's, cleared by
// beginFrame() and read by frame systems, and the fixed steps', collected since the last step and handed to
// exactly the next one. The Engine brackets each step with beginFixedStep()/endFixedStep(), and pressed() and
// released() answer from the set that matches where they are called, so a system reads input the same way in
// either place and a fixed-step system sees every press exactly once. A press and release inside one frame (a
// tap shorter than a frame) reports both edges while down() is already false again.
//
// Events come from the window (GLFW callbacks and gamepad polling, in the App) or from an input script
// (InputScript.hpp), both through apply(). Mouse positions are framebuffer pixels from the top-left corner; the
// wheel is in GLFW's scroll units (one notch of a common wheel = 1); gamepad axes are in [-1, 1] (triggers rest
// at -1, as GLFW's gamepad mapping reports them).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <facet/core/Math.hpp>
#include <facet/runtime/InputMap.hpp>

namespace facet::runtime {

// One press/release event or an analogue change, as the App delivers it.
struct InputEvent {
    enum class Kind : std::uint8_t { Press, Release, MouseMove, Wheel, GamepadAxis };
    Kind kind = Kind::Press;
    Control control;     // Press, Release: the digital control
    int gamepad = 0;     // GamepadAxis (and gamepad controls): which pad, 0..kMaxGamepads-1
    GamepadAxis axis = GamepadAxis::LeftX;
    vec2 value{0.0f};    // MouseMove: position in pixels; Wheel: (x, y) scroll; GamepadAxis: value in .x

    static InputEvent press(Control c) { return make(Kind::Press, c, {}); }
    static InputEvent release(Control c) { return make(Kind::Release, c, {}); }
    static InputEvent mouseMove(vec2 pixels) { return make(Kind::MouseMove, {}, pixels); }
    static InputEvent scroll(vec2 notches) { return make(Kind::Wheel, {}, notches); }
    static InputEvent gamepadAxisMove(int pad, GamepadAxis a, float v) {
        InputEvent e = make(Kind::GamepadAxis, {}, vec2(v, 0.0f));
        e.gamepad = pad;
        e.axis = a;
        return e;
    }

private:
    static InputEvent make(Kind k, Control c, vec2 v) {
        InputEvent e;
        e.kind = k;
        e.control = c;
        e.value = v;
        return e;
    }
};

class Input {
public:
    Input() { restAxes(); }
    // The App (or a test) delivers events in order; out-of-range controls and non-finite values are ignored.
    void apply(const InputEvent& event);
    // Starts a frame: the frame's edges and mouse motion restart from zero. Fixed-step edges are not touched.
    void beginFrame();
    // Bracket one fixed step: it sees the edges collected since the previous step, then they are gone.
    void beginFixedStep();
    void endFixedStep();
    bool inFixedStep() const { return inFixedStep_; }
    // Releases everything held (focus lost, scene reloaded), producing release edges.
    void releaseAll();

    // Digital controls. pressed()/released(): at least one such edge this frame (frame systems) or since the
    // previous fixed step (fixed systems); presses() counts them.
    bool down(Control c) const { return valid(c) && down_[c.index]; }
    bool pressed(Control c) const { return presses(c) > 0; }
    bool released(Control c) const { return valid(c) && edges().released[c.index] > 0; }
    int presses(Control c) const { return valid(c) ? edges().pressed[c.index] : 0; }
    bool down(Key k) const { return down(control(k)); }
    bool pressed(Key k) const { return pressed(control(k)); }
    bool released(Key k) const { return released(control(k)); }
    bool down(MouseButton b) const { return down(control(b)); }
    bool pressed(MouseButton b) const { return pressed(control(b)); }

    // Mouse: position in pixels, motion and wheel over the frame (or since the previous fixed step).
    vec2 mousePosition() const { return mouse_; }
    vec2 mouseDelta() const { return edges().mouseDelta; }
    vec2 wheel() const { return edges().wheel; }
    // Asks the App to hide and lock the cursor (relative motion for mouse-look); released on focus loss.
    void setMouseCaptured(bool captured) { mouseCaptured_ = captured; }
    bool mouseCaptured() const { return mouseCaptured_; }

    float gamepadAxis(int pad, GamepadAxis a) const;

    // The game's named actions and axes (InputMap.hpp). Unknown names are not an error at run time: they
    // read as not pressed / 0, and actionId() returns nullopt so a game can check its names once at start-up.
    void setMap(InputMap map);
    const InputMap& map() const { return map_; }
    std::optional<std::size_t> actionId(std::string_view name) const;
    std::optional<std::size_t> axisId(std::string_view name) const;
    bool actionDown(std::string_view name) const;
    bool actionPressed(std::string_view name) const;
    bool actionReleased(std::string_view name) const;
    bool actionDown(std::size_t id) const;
    bool actionPressed(std::size_t id) const;
    bool actionReleased(std::size_t id) const;
    // Sum of the axis's bindings, clamped to [-1, 1].
    float axis(std::string_view name) const;
    float axis(std::size_t id) const;

private:
    struct Edges {
        std::array<std::uint8_t, kControlCount> pressed{}, released{};
        vec2 mouseDelta{0.0f}, wheel{0.0f};
        void clear() { *this = Edges{}; }
    };
    static bool valid(Control c) { return c.index < kControlCount; }
    const Edges& edges() const { return inFixedStep_ ? fixedStep_ : frame_; }
    float bindingValue(const AxisBinding& b) const;
    void restAxes();  // sticks centred, triggers released (-1)

    std::array<bool, kControlCount> down_{};
    Edges frame_, pendingFixed_, fixedStep_;
    vec2 mouse_{0.0f};
    bool mouseKnown_ = false;
    bool mouseCaptured_ = false;
    bool inFixedStep_ = false;
    std::array<std::array<float, kGamepadAxisCount>, kMaxGamepads> axes_{};
    InputMap map_;
};

}  // namespace facet::runtime
