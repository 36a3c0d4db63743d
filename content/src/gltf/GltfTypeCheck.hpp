#pragma once
// Type checks of a glTF document's JSON against the glTF 2.0 schema for the properties Facet reads. tinygltf
// silently skips a property of the wrong type (a string where a number belongs, an object where an array does),
// which would load a model that differs from the file without a word; these checks turn each such property into
// a warning (rule schema-type) naming its JSON pointer.
#include <string>

#include <nlohmann/json.hpp>

#include "GltfFindings.hpp"

namespace facet::content::gltf {

// One warning per mistyped property, e.g. "/materials/0/normalTexture/scale: expected a number, found a string;
// ignored (the default applies)".
void checkJsonTypes(const nlohmann::json& doc, Findings& findings);

// The JSON pointer ("/buffers/0/uri") of the first buffer or image whose data URI is longer than `maxBytes`,
// or empty.
std::string oversizedDataUri(const nlohmann::json& doc, std::size_t maxBytes);

}  // namespace facet::content::gltf
