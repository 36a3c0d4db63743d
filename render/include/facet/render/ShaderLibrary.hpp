#pragma once
// Shader programs built from the GLSL files embedded from render/shaders/ at build time.
// A program is named by its stage files (stage from the extension: .vert, .frag, .comp) plus a set of defines;
// each distinct (files, defines) variant is compiled on first request and cached, so only the variants a scene
// actually uses are ever compiled. `#include "name.glsl"` is resolved against render/shaders/include/.
//
// Hot reload: with a source directory set (a checkout's render/shaders/), files are read from it (falling back
// to the embedded copy for a file it lacks), and reload() rebuilds every cached variant from disk. A variant
// that fails to compile keeps its last good program, so a typo in a shader never takes the frame down; the
// programs are replaced in place, so pointers handed out earlier stay valid.
#include <filesystem>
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
        for (const auto& [key, variant] : programs_) keys.push_back(key);
        return keys;
    }

    // The full source text for one stage file: #version, defines, then the file with includes expanded (from
    // the embedded files, or from `sourceDirectory` when it is not empty).
    static core::Expected<std::string> expand(std::string_view file, std::span<const std::string> defines,
                                              const std::filesystem::path& sourceDirectory = {});

    void setSourceDirectory(std::filesystem::path directory) { sourceDirectory_ = std::move(directory); }
    const std::filesystem::path& sourceDirectory() const { return sourceDirectory_; }
    // Rebuilds every cached variant from the source directory. Returns how many were rebuilt; the first failure
    // (file, line and the driver's log) when any failed, those keeping their previous program.
    core::Expected<std::size_t> reload();

private:
    struct Variant {
        std::vector<std::string> files, defines;
        std::unique_ptr<gl::Program> program;
    };
    static core::Expected<gl::Program> build(const Variant& v, const std::filesystem::path& sourceDirectory);
    std::map<std::string, Variant> programs_;
    std::filesystem::path sourceDirectory_;
};

}  // namespace facet::render
