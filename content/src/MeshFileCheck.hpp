#pragma once
// Structural checks of a mesh file before OpenMesh reads it. OpenMesh 9.0's readers trust their input: an OBJ
// face naming a vertex that does not exist writes past a property array, an OFF face of -3 vertices reserves
// 16 GiB, a PLY header that does not parse loops forever (all found by fuzzing, tests/fuzz/). So Facet reads the
// structure itself first, as each format defines it, and refuses what OpenMesh would misread, naming the line
// or the header field:
//   OBJ  (Wavefront)    every face has >= 3 corners whose v, vt and vn indices (1-based, or negative:
//                       relative) name elements defined before the face;
//   OFF  (Geomview)     ASCII only, no comments, the keyword alone on the first line and "nv nf ne" on the
//                       next; the counts fit the file; each face has 3..n corners, all in range;
//   PLY  (Turk 1994)    a header of known keywords and types ending in end_header; element counts fit the
//                       file; the body, ASCII or binary, walked property by property; face vertex indices in
//                       range;
//   STL                 binary: the triangle count matches the file's length; ASCII: no check needed.
// A file that passes may still fail to read (OpenMesh reports that); one that fails is never handed to OpenMesh.
#include <filesystem>
#include <string>
#include <string_view>

#include <facet/core/Error.hpp>

namespace facet::content {

// `bytes` is the whole file, `extension` its lower-case extension (".obj", ...); errors name `file`.
core::Expected<void> checkMeshFile(std::string_view bytes, const std::string& extension, const std::string& file);

}  // namespace facet::content
