// The input script's JSON form and its playback (facet/runtime/InputScript.hpp).
#include <cmath>

#include <facet/core/File.hpp>
#include <facet/runtime/InputScript.hpp>

#include "InputJson.hpp"

namespace facet::runtime {
namespace {

using Json = nlohmann::json;

core::Expected<vec2> parsePair(const Json& j, const std::string& file, const std::string& field) {
    if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number())
        return core::fail(file, field, "expected [x, y]");
    const vec2 v(j[0].get<float>(), j[1].get<float>());
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || std::abs(v.x) > 1e6f || std::abs(v.y) > 1e6f)
        return core::fail(file, field, "expected finite numbers within +-1e6");
    return v;
}

// One event object; a tap becomes two events.
core::Expected<void> parseEvent(const Json& j, const std::string& file, const std::string& field, double time,
                                std::vector<InputScript::Timed>& out) {
    int kinds = 0;
    for (const auto& [key, value] : j.items()) {
        const std::string at = field + "/" + key;
        if (key == "time" || key == "value") continue;
        ++kinds;
        if (key == "press" || key == "release" || key == "tap") {
            auto c = detail::parseControlField(value, file, at);
            if (!c) return std::unexpected(c.error());
            if (key != "release") out.push_back({time, InputEvent::press(*c)});
            if (key != "press") out.push_back({time, InputEvent::release(*c)});
        } else if (key == "mouse" || key == "wheel") {
            auto v = parsePair(value, file, at);
            if (!v) return std::unexpected(v.error());
            out.push_back({time, key == "mouse" ? InputEvent::mouseMove(*v) : InputEvent::scroll(*v)});
        } else if (key == "gamepadAxis") {
            const std::string name = value.is_string() ? value.get<std::string>() : std::string();
            const auto axis = gamepadAxisNamed(name);
            if (!axis) return core::fail(file, at, "unknown gamepad axis '" + name + "'");
            const auto v = j.find("value");
            if (v == j.end() || !v->is_number() || !std::isfinite(v->get<double>()) || std::abs(v->get<double>()) > 1.0)
                return core::fail(file, field + "/value", "expected the axis value, a number in [-1, 1]");
            out.push_back({time, InputEvent::gamepadAxisMove(0, *axis, v->get<float>())});
        } else {
            return core::fail(file, at, "unknown field (time, press, release, tap, mouse, wheel, gamepadAxis, value)");
        }
    }
    if (kinds != 1) return core::fail(file, field, "expected exactly one of press, release, tap, mouse, wheel, gamepadAxis");
    return {};
}

}  // namespace

core::Expected<InputScript> parseInputScript(std::string_view text, const std::string& file) {
    auto parsed = detail::parseJsonObject(text, file, "an object with \"events\"");
    if (!parsed) return std::unexpected(parsed.error());
    const Json& root = *parsed;
    InputScript script;
    for (const auto& [key, value] : root.items()) {
        if (key == "quitAt") {
            if (!value.is_number() || !std::isfinite(value.get<double>()) || value.get<double>() < 0.0)
                return core::fail(file, "/quitAt", "expected a time in seconds, >= 0");
            script.quitAt = value.get<double>();
        } else if (key != "events") {
            return core::fail(file, "/" + key, "unknown field (events, quitAt)");
        }
    }
    const auto events = root.find("events");
    if (events == root.end() || !events->is_array()) return core::fail(file, "/events", "expected an array of events");
    double last = 0.0;
    for (std::size_t i = 0; i < events->size(); ++i) {
        const std::string field = "/events/" + std::to_string(i);
        const Json& e = (*events)[i];
        if (!e.is_object()) return core::fail(file, field, "expected an object");
        const auto t = e.find("time");
        if (t == e.end() || !t->is_number() || !std::isfinite(t->get<double>()) || t->get<double>() < 0.0)
            return core::fail(file, field + "/time", "expected a time in seconds, >= 0");
        const double time = t->get<double>();
        if (time < last) return core::fail(file, field + "/time", "times must not decrease");
        last = time;
        if (auto r = parseEvent(e, file, field, time, script.events); !r) return std::unexpected(r.error());
    }
    return script;
}

core::Expected<InputScript> loadInputScript(const std::string& path) {
    auto text = core::readFile(path, std::size_t(16) << 20);
    if (!text) return std::unexpected(text.error());
    return parseInputScript(*text, path);
}

void InputScriptPlayer::playUntil(double until, Input& input) {
    while (next_ < script_.events.size() && script_.events[next_].time < until) input.apply(script_.events[next_++].event);
}

}  // namespace facet::runtime
