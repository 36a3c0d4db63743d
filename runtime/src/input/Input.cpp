// Input state and its two edge sets (facet/runtime/Input.hpp says why there are two).
#include <algorithm>
#include <cmath>

#include <facet/runtime/Input.hpp>

namespace facet::runtime {
namespace {

std::uint8_t saturatingIncrement(std::uint8_t v) { return v == 255 ? v : std::uint8_t(v + 1); }

bool isTrigger(GamepadAxis a) { return a == GamepadAxis::LeftTrigger || a == GamepadAxis::RightTrigger; }

}  // namespace

void Input::apply(const InputEvent& e) {
    switch (e.kind) {
    case InputEvent::Kind::Press:
    case InputEvent::Kind::Release: {
        if (!valid(e.control)) return;
        const bool press = e.kind == InputEvent::Kind::Press;
        // Key repeat and a second press of a held control are not new edges.
        if (down_[e.control.index] == press) return;
        down_[e.control.index] = press;
        auto& frameCount = press ? frame_.pressed : frame_.released;
        auto& fixedCount = press ? pendingFixed_.pressed : pendingFixed_.released;
        frameCount[e.control.index] = saturatingIncrement(frameCount[e.control.index]);
        fixedCount[e.control.index] = saturatingIncrement(fixedCount[e.control.index]);
        return;
    }
    case InputEvent::Kind::MouseMove: {
        if (!std::isfinite(e.value.x) || !std::isfinite(e.value.y)) return;
        // The first position gives no motion: the cursor did not move from (0, 0) to where it was found.
        if (mouseKnown_) {
            frame_.mouseDelta += e.value - mouse_;
            pendingFixed_.mouseDelta += e.value - mouse_;
        }
        mouse_ = e.value;
        mouseKnown_ = true;
        return;
    }
    case InputEvent::Kind::Wheel:
        if (!std::isfinite(e.value.x) || !std::isfinite(e.value.y)) return;
        frame_.wheel += e.value;
        pendingFixed_.wheel += e.value;
        return;
    case InputEvent::Kind::GamepadAxis:
        if (e.gamepad < 0 || e.gamepad >= kMaxGamepads || std::size_t(e.axis) >= kGamepadAxisCount ||
            !std::isfinite(e.value.x))
            return;
        axes_[std::size_t(e.gamepad)][std::size_t(e.axis)] = std::clamp(e.value.x, -1.0f, 1.0f);
        return;
    }
}

void Input::beginFrame() { frame_.clear(); }

void Input::beginFixedStep() {
    fixedStep_ = pendingFixed_;
    pendingFixed_.clear();
    inFixedStep_ = true;
}

void Input::endFixedStep() {
    fixedStep_.clear();
    inFixedStep_ = false;
}

void Input::releaseAll() {
    for (std::uint16_t i = 0; i < kControlCount; ++i)
        if (down_[i]) apply(InputEvent::release(Control{i}));
    restAxes();
    mouseCaptured_ = false;
}

void Input::restAxes() {
    for (auto& pad : axes_) {
        pad.fill(0.0f);
        pad[std::size_t(GamepadAxis::LeftTrigger)] = pad[std::size_t(GamepadAxis::RightTrigger)] = -1.0f;
    }
}

float Input::gamepadAxis(int pad, GamepadAxis a) const {
    if (pad < 0 || pad >= kMaxGamepads || std::size_t(a) >= kGamepadAxisCount) return 0.0f;
    return axes_[std::size_t(pad)][std::size_t(a)];
}

void Input::setMap(InputMap map) { map_ = std::move(map); }

std::optional<std::size_t> Input::actionId(std::string_view name) const {
    for (std::size_t i = 0; i < map_.actions.size(); ++i)
        if (map_.actions[i].name == name) return i;
    return std::nullopt;
}

std::optional<std::size_t> Input::axisId(std::string_view name) const {
    for (std::size_t i = 0; i < map_.axes.size(); ++i)
        if (map_.axes[i].name == name) return i;
    return std::nullopt;
}

bool Input::actionDown(std::size_t id) const {
    if (id >= map_.actions.size()) return false;
    return std::ranges::any_of(map_.actions[id].bindings, [&](Control c) { return down(c); });
}
bool Input::actionPressed(std::size_t id) const {
    if (id >= map_.actions.size()) return false;
    return std::ranges::any_of(map_.actions[id].bindings, [&](Control c) { return pressed(c); });
}
bool Input::actionReleased(std::size_t id) const {
    if (id >= map_.actions.size()) return false;
    return std::ranges::any_of(map_.actions[id].bindings, [&](Control c) { return released(c); });
}
bool Input::actionDown(std::string_view name) const { return actionDown(actionId(name).value_or(SIZE_MAX)); }
bool Input::actionPressed(std::string_view name) const { return actionPressed(actionId(name).value_or(SIZE_MAX)); }
bool Input::actionReleased(std::string_view name) const { return actionReleased(actionId(name).value_or(SIZE_MAX)); }

float Input::bindingValue(const AxisBinding& b) const {
    if (!b.gamepadAxis) return float(down(b.positive)) - float(down(b.negative));
    float v = gamepadAxis(b.gamepad, *b.gamepadAxis);
    // Triggers rest at -1 in GLFW's mapping; as an axis they read 0 (released) to 1 (pulled).
    if (isTrigger(*b.gamepadAxis)) v = (v + 1.0f) * 0.5f;
    // Dead zone: travel inside it reads 0, the rest is rescaled so full travel still reads 1.
    const float magnitude = std::abs(v);
    if (magnitude <= b.deadZone) return 0.0f;
    return std::copysign((magnitude - b.deadZone) / (1.0f - b.deadZone), v) * b.scale;
}

float Input::axis(std::size_t id) const {
    if (id >= map_.axes.size()) return 0.0f;
    float sum = 0.0f;
    for (const AxisBinding& b : map_.axes[id].bindings) sum += bindingValue(b);
    return std::clamp(sum, -1.0f, 1.0f);
}
float Input::axis(std::string_view name) const { return axis(axisId(name).value_or(SIZE_MAX)); }

}  // namespace facet::runtime
