#pragma once
// A file compiled into the binary by cmake/FacetEmbed.cmake (shaders, built-in scenes).
#include <span>
#include <string_view>

namespace facet::core {

struct EmbeddedFile {
    std::string_view name;  // path relative to the embedding module's base directory, '/' separated
    std::string_view data;  // the file's bytes; a NUL follows them, not counted in size()
};

// Returns the file called `name` in `files`, or nullptr.
const EmbeddedFile* findEmbedded(std::span<const EmbeddedFile> files, std::string_view name);

}  // namespace facet::core
