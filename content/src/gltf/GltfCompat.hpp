#pragma once
// Rewrites of a valid glTF document that the packaged tinygltf (2.7.0) would refuse, applied to the parsed JSON
// after validation and before tinygltf reads it:
//   - a buffer without a uri that nothing reads (allowed: extensions use such buffers; tinygltf wants data for
//     every buffer, and in a .glb copies the BIN chunk into each): given one byte of data;
//   - a data URI that tinygltf's fixed list of base64 headers does not match (RFC 2397 allows any media type
//     and percent-encoded data): decoded here and re-encoded as base64 under a header tinygltf knows.
//   - an image with both a uri and a bufferView (the validation warned: the uri is used), or with neither or a
//     bufferView that does not exist (warned: the placeholder is used): tinygltf refuses the whole file for
//     either, so the first loses its bufferView and the others get a stand-in that decodes to nothing.
// The data URI rewrites are info findings (rule data-uri); the others were warned by the validation. Nothing
// changes what the file means.
#include <set>

#include <nlohmann/json.hpp>

#include "GltfFindings.hpp"

namespace facet::content::gltf {

struct Rewrite {
    bool changed = false;
    std::set<int> placeholderImages;  // images given a stand-in: their failure to decode is expected, not news
};

// `binary`: a .glb (buffer 0 without a uri is its BIN chunk and stays as it is).
Rewrite makeReadableByTinygltf(nlohmann::json& doc, bool binary, Findings& findings);

}  // namespace facet::content::gltf
