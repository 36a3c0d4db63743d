#pragma once
// glTF 2.0 validation of our own, run on the parsed JSON before tinygltf and before anything is created: the
// rules of the glTF 2.0 specification (sections 3 and 5, and the KHR extensions Facet reads) that decide
// whether a file can be loaded correctly, each a finding with a severity (GltfFindings.hpp). docs/gltf.md lists
// every rule, its severity and what the importer does instead of a warned property.
//
// Two phases: validateDocument sees only the JSON (references, required and dependent properties, ranges,
// enumerations, buffer and accessor layout, extension declarations, unsupported features); validateData runs
// after the buffers are loaded and compares what accessors declare (min, max) with what they hold.
#include <cstddef>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "GltfFindings.hpp"

namespace tinygltf {
class Model;
}

namespace facet::content::gltf {

struct DocumentContext {
    bool binary = false;        // a .glb: buffer 0 without a uri is the BIN chunk
    std::size_t binBytes = 0;   // the BIN chunk's length (0: none)
    const std::set<std::string>* supportedExtensions = nullptr;
};

void validateDocument(const nlohmann::json& doc, const DocumentContext& context, Findings& findings);

// After tinygltf loaded the buffers: declared accessor bounds against the data of every accessor a mesh reads.
void validateData(const tinygltf::Model& model, Findings& findings);

// Number of components of an accessor type name ("VEC3" -> 3), 0 for an unknown name.
int componentsOf(const std::string& type);

}  // namespace facet::content::gltf
