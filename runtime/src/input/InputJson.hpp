#pragma once
// What the input map and input script readers share: the JSON document as an object, and control names read
// from a field. Errors name the file and the field (a JSON pointer).
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include <facet/core/Error.hpp>
#include <facet/runtime/InputMap.hpp>

namespace facet::runtime::detail {

// `text` parsed; fails unless it is a JSON object ("expected " + what, e.g. "an object with \"events\"").
core::Expected<nlohmann::json> parseJsonObject(std::string_view text, const std::string& file, const char* what);
// A control name ("Space", "Gamepad.A") at `field`.
core::Expected<Control> parseControlField(const nlohmann::json& j, const std::string& file, const std::string& field);

}  // namespace facet::runtime::detail
