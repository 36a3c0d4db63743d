#pragma once
// The controls Facet knows (keyboard keys, mouse buttons, gamepad buttons and axes) and a game's input map:
// named actions (digital: "jump" is Space or gamepad A) and axes (analogue: "moveX" is D minus A, plus the
// left stick's X beyond a dead zone), read from a JSON file so players and designers rebind without a build.
//
//   {
//     "actions": { "jump": ["Space", "Gamepad.A"], "fire": ["Mouse.Left"] },
//     "axes": {
//       "moveX": [ { "negative": "A", "positive": "D" },
//                  { "gamepadAxis": "LeftX", "deadZone": 0.2 } ],
//       "throttle": [ { "gamepadAxis": "RightTrigger", "scale": 1.0 } ]
//     }
//   }
//
// Control names: keys by their label ("A".."Z", "0".."9", "Space", "Enter", "Escape", "Tab", "Backspace",
// "Left", "Right", "Up", "Down", "LeftShift", "RightShift", "LeftControl", "RightControl", "LeftAlt",
// "RightAlt", "F1".."F12"), "Mouse.Left|Right|Middle", "Gamepad.<button>" (A, B, X, Y, LeftBumper,
// RightBumper, Back, Start, Guide, LeftThumb, RightThumb, DpadUp, DpadRight, DpadDown, DpadLeft; the first
// connected pad, or "Gamepad2.A" for the second). Gamepad axes: LeftX, LeftY, RightX, RightY (-1..1, +Y down as
// GLFW reports it) and LeftTrigger, RightTrigger (mapped from GLFW's -1..1 to 0..1 here).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <facet/core/Error.hpp>

namespace facet::runtime {

enum class Key : std::uint8_t {
    A, B, C, D, E, F, G, H, I, J, K, L, M, N, O, P, Q, R, S, T, U, V, W, X, Y, Z,
    Num0, Num1, Num2, Num3, Num4, Num5, Num6, Num7, Num8, Num9,
    Space, Enter, Escape, Tab, Backspace, Left, Right, Up, Down,
    LeftShift, RightShift, LeftControl, RightControl, LeftAlt, RightAlt,
    F1, F2, F3, F4, F5, F6, F7, F8, F9, F10, F11, F12,
    Count
};
enum class MouseButton : std::uint8_t { Left, Right, Middle, Count };
// GLFW's gamepad button order (GLFW_GAMEPAD_BUTTON_*), so the App copies a pad's state without a table.
enum class GamepadButton : std::uint8_t {
    A, B, X, Y, LeftBumper, RightBumper, Back, Start, Guide, LeftThumb, RightThumb,
    DpadUp, DpadRight, DpadDown, DpadLeft, Count
};
// GLFW's gamepad axis order (GLFW_GAMEPAD_AXIS_*).
enum class GamepadAxis : std::uint8_t { LeftX, LeftY, RightX, RightY, LeftTrigger, RightTrigger, Count };

inline constexpr int kMaxGamepads = 4;
inline constexpr std::size_t kKeyCount = std::size_t(Key::Count);
inline constexpr std::size_t kMouseButtonCount = std::size_t(MouseButton::Count);
inline constexpr std::size_t kGamepadButtonCount = std::size_t(GamepadButton::Count);
inline constexpr std::size_t kGamepadAxisCount = std::size_t(GamepadAxis::Count);
inline constexpr std::size_t kControlCount = kKeyCount + kMouseButtonCount + kGamepadButtonCount * kMaxGamepads;

// Any digital control, as one index: keys, then mouse buttons, then each pad's buttons.
struct Control {
    std::uint16_t index = std::uint16_t(kControlCount);  // default: no control
    friend bool operator==(Control, Control) = default;
};
constexpr Control control(Key k) { return {std::uint16_t(k)}; }
constexpr Control control(MouseButton b) { return {std::uint16_t(kKeyCount + std::size_t(b))}; }
constexpr Control control(GamepadButton b, int pad = 0) {
    return {std::uint16_t(kKeyCount + kMouseButtonCount + std::size_t(pad) * kGamepadButtonCount + std::size_t(b))};
}

// "Space", "Mouse.Left", "Gamepad.A", "Gamepad2.DpadUp"; nullopt for an unknown name.
std::optional<Control> controlNamed(std::string_view name);
std::string controlName(Control c);
std::optional<GamepadAxis> gamepadAxisNamed(std::string_view name);

// One contribution to an axis: a pair of digital controls (positive minus negative, each 1 when down) or a
// gamepad axis (dead zone removed and the rest rescaled to 0..1, then times scale).
struct AxisBinding {
    Control negative, positive;
    std::optional<GamepadAxis> gamepadAxis;
    int gamepad = 0;
    float deadZone = 0.15f;  // of the axis's travel, 0..1
    float scale = 1.0f;
};

struct InputMap {
    struct Action {
        std::string name;
        std::vector<Control> bindings;
    };
    struct Axis {
        std::string name;
        std::vector<AxisBinding> bindings;
    };
    std::vector<Action> actions;
    std::vector<Axis> axes;
};

// Parses an input map. Errors name the file and the JSON pointer of the field ("/actions/jump/1: unknown control
// 'Spcae'"); nothing is half-applied.
core::Expected<InputMap> parseInputMap(std::string_view json, const std::string& fileName);
core::Expected<InputMap> loadInputMap(const std::string& path);

}  // namespace facet::runtime
