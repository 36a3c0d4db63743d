#pragma once
// Type checks of a glTF document's JSON against the glTF 2.0 schema for the properties Facet reads. tinygltf
// silently skips a property of the wrong type (a string where a number belongs, an object where an array does),
// which would load a model that differs from the file without a word; these checks turn each such property into
// a warning naming its JSON path.
#include <string>
#include <string_view>
#include <vector>

namespace facet::content::gltf {

// `text` is the .gltf file or a .glb's JSON chunk. Returns one message per mistyped property, e.g.
// "materials/0/normalTexture/scale: expected a number, found a string; ignored (the default applies)".
// Unparseable JSON returns nothing: tinygltf reports that as an error itself.
std::vector<std::string> checkJsonTypes(std::string_view text);

// The JSON path ("buffers/0/uri") of the first buffer or image whose data URI is longer than `maxBytes`, or empty.
std::string oversizedDataUri(std::string_view text, std::size_t maxBytes);

// The JSON chunk of a binary glTF (empty when the header or chunk is malformed; tinygltf reports that).
std::string_view glbJsonChunk(std::string_view glb);

}  // namespace facet::content::gltf
