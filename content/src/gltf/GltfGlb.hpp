#pragma once
// The binary glTF container (glTF 2.0 specification, section 4.4 "GLB File Format Specification"): a 12-byte
// header (magic "glTF", version 2, total length), then chunks of (uint32 length, uint32 type, data): the JSON
// chunk first, at most one BIN chunk, which must be the second, and chunks of unknown types, which readers
// ignore. Every length is little-endian and a multiple of 4.
//
// readGlb checks the structure and reports what is wrong as findings (rules glb-*). tinygltf 2.7.0 rejects
// valid files (an unknown chunk after the JSON chunk) and accepts invalid ones (trailing bytes, a JSON chunk
// whose length is not a multiple of 4), so the importer hands it a canonical container written by writeGlb
// whenever the file is not one already.
#include <string_view>
#include <vector>

#include "GltfFindings.hpp"

namespace facet::content::gltf {

struct GlbLayout {
    bool valid = false;      // no refusal: json holds the JSON chunk
    std::string_view json;   // the JSON chunk (its padding spaces are JSON whitespace)
    std::string_view bin;    // the BIN chunk, empty when the file has none
    bool canonical = false;  // header length = file size, JSON then at most BIN, nothing else, all aligned
};

GlbLayout readGlb(std::string_view bytes, Findings& findings);

// A canonical GLB holding `json` (padded with spaces) and, when not empty, `bin` (padded with zeros).
std::vector<unsigned char> writeGlb(std::string_view json, std::string_view bin);

}  // namespace facet::content::gltf
