// Control names and the input map's JSON form (facet/runtime/InputMap.hpp). The file is parsed completely, and
// every name checked, before an InputMap is returned.
#include <array>
#include <charconv>
#include <cmath>

#include <facet/core/File.hpp>
#include <facet/runtime/InputMap.hpp>

#include "InputJson.hpp"

namespace facet::runtime {
namespace {

constexpr std::array<std::string_view, kKeyCount> kKeyNames = {
    "A", "B", "C", "D", "E", "F", "G", "H", "I", "J", "K", "L", "M", "N", "O", "P", "Q", "R", "S", "T", "U", "V", "W",
    "X", "Y", "Z", "0", "1", "2", "3", "4", "5", "6", "7", "8", "9", "Space", "Enter", "Escape", "Tab", "Backspace",
    "Left", "Right", "Up", "Down", "LeftShift", "RightShift", "LeftControl", "RightControl", "LeftAlt", "RightAlt",
    "F1", "F2", "F3", "F4", "F5", "F6", "F7", "F8", "F9", "F10", "F11", "F12"};
constexpr std::array<std::string_view, kMouseButtonCount> kMouseNames = {"Left", "Right", "Middle"};
constexpr std::array<std::string_view, kGamepadButtonCount> kPadButtonNames = {
    "A", "B", "X", "Y", "LeftBumper", "RightBumper", "Back", "Start", "Guide", "LeftThumb", "RightThumb",
    "DpadUp", "DpadRight", "DpadDown", "DpadLeft"};
constexpr std::array<std::string_view, kGamepadAxisCount> kPadAxisNames = {"LeftX", "LeftY", "RightX", "RightY",
                                                                         "LeftTrigger", "RightTrigger"};

template <std::size_t N>
std::optional<std::size_t> indexIn(const std::array<std::string_view, N>& names, std::string_view name) {
    for (std::size_t i = 0; i < N; ++i)
        if (names[i] == name) return i;
    return std::nullopt;
}

// "Gamepad.A" -> (0, "A"), "Gamepad3.A" -> (2, "A"); nullopt when `name` is not a gamepad name.
std::optional<std::pair<int, std::string_view>> splitGamepad(std::string_view name) {
    constexpr std::string_view kPrefix = "Gamepad";
    if (!name.starts_with(kPrefix)) return std::nullopt;
    name.remove_prefix(kPrefix.size());
    const std::size_t dot = name.find('.');
    if (dot == std::string_view::npos) return std::nullopt;
    int pad = 0;
    if (dot > 0) {
        int number = 0;
        const auto [end, ec] = std::from_chars(name.data(), name.data() + dot, number);
        if (ec != std::errc() || end != name.data() + dot || number < 1 || number > kMaxGamepads) return std::nullopt;
        pad = number - 1;
    }
    return std::pair{pad, name.substr(dot + 1)};
}

using Json = nlohmann::json;

core::Expected<float> parseNumber(const Json& j, const std::string& file, const std::string& field, float lo, float hi) {
    if (!j.is_number()) return core::fail(file, field, "expected a number");
    const double v = j.get<double>();
    if (!std::isfinite(v) || v < double(lo) || v > double(hi))
        return core::fail(file, field, "expected a number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return float(v);
}

core::Expected<AxisBinding> parseAxisBinding(const Json& j, const std::string& file, const std::string& field) {
    if (!j.is_object()) return core::fail(file, field, "expected an object with negative/positive or gamepadAxis");
    AxisBinding b;
    for (const auto& [key, value] : j.items()) {
        const std::string at = field + "/" + key;
        if (key == "negative" || key == "positive") {
            auto c = detail::parseControlField(value, file, at);
            if (!c) return std::unexpected(c.error());
            (key == "negative" ? b.negative : b.positive) = *c;
        } else if (key == "gamepadAxis") {
            // "LeftX" is the first pad's; "Gamepad2.LeftX" names another.
            const std::string name = value.is_string() ? value.get<std::string>() : std::string();
            std::string_view axisName = name;
            if (auto split = splitGamepad(name)) {
                b.gamepad = split->first;
                axisName = split->second;
            }
            b.gamepadAxis = gamepadAxisNamed(axisName);
            if (!b.gamepadAxis)
                return core::fail(file, at, "unknown gamepad axis '" + name + "' (LeftX, LeftY, RightX, RightY, LeftTrigger, RightTrigger)");
        } else if (key == "deadZone") {
            auto v = parseNumber(value, file, at, 0.0f, 0.99f);
            if (!v) return std::unexpected(v.error());
            b.deadZone = *v;
        } else if (key == "scale") {
            auto v = parseNumber(value, file, at, -1e3f, 1e3f);
            if (!v) return std::unexpected(v.error());
            b.scale = *v;
        } else {
            return core::fail(file, at, "unknown field (negative, positive, gamepadAxis, deadZone, scale)");
        }
    }
    const bool digital = b.negative.index < kControlCount || b.positive.index < kControlCount;
    if (digital == b.gamepadAxis.has_value())
        return core::fail(file, field, "give either negative/positive controls or a gamepadAxis");
    return b;
}

}  // namespace

std::optional<Control> controlNamed(std::string_view name) {
    if (auto k = indexIn(kKeyNames, name)) return control(Key(*k));
    if (name.starts_with("Mouse.")) {
        if (auto b = indexIn(kMouseNames, name.substr(6))) return control(MouseButton(*b));
        return std::nullopt;
    }
    if (auto pad = splitGamepad(name)) {
        if (auto b = indexIn(kPadButtonNames, pad->second)) return control(GamepadButton(*b), pad->first);
    }
    return std::nullopt;
}

std::string controlName(Control c) {
    std::size_t i = c.index;
    if (i < kKeyCount) return std::string(kKeyNames[i]);
    i -= kKeyCount;
    if (i < kMouseButtonCount) return "Mouse." + std::string(kMouseNames[i]);
    i -= kMouseButtonCount;
    if (i < kGamepadButtonCount * kMaxGamepads) {
        const std::size_t pad = i / kGamepadButtonCount;
        std::string name = pad == 0 ? std::string("Gamepad") : "Gamepad" + std::to_string(pad + 1);
        name += ".";
        name += kPadButtonNames[i % kGamepadButtonCount];
        return name;
    }
    return "(none)";
}

std::optional<GamepadAxis> gamepadAxisNamed(std::string_view name) {
    if (auto a = indexIn(kPadAxisNames, name)) return GamepadAxis(*a);
    return std::nullopt;
}

core::Expected<Json> detail::parseJsonObject(std::string_view text, const std::string& file, const char* what) {
    Json root = Json::parse(text, nullptr, false);
    if (root.is_discarded()) return core::fail(file, "", "not valid JSON");
    if (!root.is_object()) return core::fail(file, "", std::string("expected ") + what);
    return root;
}

core::Expected<Control> detail::parseControlField(const Json& j, const std::string& file, const std::string& field) {
    if (!j.is_string()) return core::fail(file, field, "expected a control name such as \"Space\" or \"Gamepad.A\"");
    const std::string name = j.get<std::string>();
    if (auto c = controlNamed(name)) return *c;
    return core::fail(file, field, "unknown control '" + name + "' (facet/runtime/InputMap.hpp lists the names)");
}

core::Expected<InputMap> parseInputMap(std::string_view text, const std::string& file) {
    auto parsed = detail::parseJsonObject(text, file, "an object with \"actions\" and \"axes\"");
    if (!parsed) return std::unexpected(parsed.error());
    const Json& root = *parsed;
    InputMap map;
    for (const auto& [key, value] : root.items()) {
        if (key != "actions" && key != "axes") return core::fail(file, "/" + key, "unknown field (actions, axes)");
        if (!value.is_object()) return core::fail(file, "/" + key, "expected an object of names");
    }
    if (auto it = root.find("actions"); it != root.end()) {
        for (const auto& [name, bindings] : it->items()) {
            const std::string field = "/actions/" + name;
            if (!bindings.is_array()) return core::fail(file, field, "expected an array of control names");
            InputMap::Action action{name, {}};
            for (std::size_t i = 0; i < bindings.size(); ++i) {
                auto c = detail::parseControlField(bindings[i], file, field + "/" + std::to_string(i));
                if (!c) return std::unexpected(c.error());
                action.bindings.push_back(*c);
            }
            map.actions.push_back(std::move(action));
        }
    }
    if (auto it = root.find("axes"); it != root.end()) {
        for (const auto& [name, bindings] : it->items()) {
            const std::string field = "/axes/" + name;
            if (!bindings.is_array()) return core::fail(file, field, "expected an array of axis bindings");
            InputMap::Axis axis{name, {}};
            for (std::size_t i = 0; i < bindings.size(); ++i) {
                auto b = parseAxisBinding(bindings[i], file, field + "/" + std::to_string(i));
                if (!b) return std::unexpected(b.error());
                axis.bindings.push_back(*b);
            }
            map.axes.push_back(std::move(axis));
        }
    }
    return map;
}

core::Expected<InputMap> loadInputMap(const std::string& path) {
    auto text = core::readFile(path, std::size_t(1) << 20);
    if (!text) return std::unexpected(text.error());
    return parseInputMap(*text, path);
}

}  // namespace facet::runtime
