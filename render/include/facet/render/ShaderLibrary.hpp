#pragma once
// Shader programs built from the GLSL files embedded from render/shaders/ at build time.
// A program is named by its stage files (stage from the extension: .vert, .frag, .comp) plus a set of defines;
// each distinct (files, defines) variant is compiled on first request and cached, so only the variants a scene
// actually uses are ever compiled. `#include "name.glsl"` is resolved against render/shaders/include/.
#include <map>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <facet/core/EmbeddedFile.hpp>
#include <facet/core/Error.hpp>
#include <facet/render/gl/Gl.hpp>

namespace facet::render {

std::span<const core::EmbeddedFile> embeddedShaders();

class ShaderLibrary {
public:
    // Requires a current GL context. Compilation errors carry the file name and the driver log.
    core::Expected<const gl::Program*> program(std::span<const std::string_view> files,
                                               std::span<const std::string> defines = {});
    std::size_t variantCount() const { return programs_.size(); }
    // Every variant built so far as "file;file;|DEFINE;DEFINE;" (tests: which features a scene compiled).
    std::vector<std::string> variantKeys() const {
        std::vector<std::string> keys;
        for (const auto& [key, program] : programs_) keys.push_back(key);
        return keys;
    }

    // The full source text for one stage file: #version, defines, then the file with includes expanded.
    static core::Expected<std::string> expand(std::string_view file, std::span<const std::string> defines);

private:
    std::map<std::string, std::unique_ptr<gl::Program>> programs_;
};

}  // namespace facet::render
