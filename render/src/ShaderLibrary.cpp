// Shader assembly: prepend "#version 450 core" and the variant's defines, expand includes (each at most once per
// stage, with #line directives so driver messages point at the right line), compile, link, cache.
#include <optional>
#include <set>

#include <facet/core/File.hpp>

#include <facet/render/GpuLayouts.hpp>
#include <facet/render/ShaderLibrary.hpp>

namespace facet::render {
namespace {

constexpr std::string_view kLayoutsInclude = "include/layouts.glsl";

// A shader file's text: from the source directory when it has the file, else the embedded copy.
core::Expected<std::string> shaderText(std::string_view file, const std::filesystem::path& sourceDirectory) {
    // layouts.glsl is generated from the C++ layout tables (facet/render/GpuLayouts.hpp), not embedded.
    if (file == kLayoutsInclude) return std::string(gpuLayoutsGlsl());
    if (!sourceDirectory.empty()) {
        const std::filesystem::path onDisk = sourceDirectory / std::filesystem::path(file);
        std::error_code ec;
        if (std::filesystem::is_regular_file(onDisk, ec)) {
            auto text = core::readFile(onDisk, std::size_t(4) << 20);
            if (!text) return std::unexpected(text.error());
            return std::move(*text);
        }
    }
    const core::EmbeddedFile* f = core::findEmbedded(embeddedShaders(), file);
    if (!f) return core::fail(std::string(file), "", "no such embedded shader file");
    return std::string(f->data);
}

core::Expected<void> appendExpanded(std::string_view file, std::string& out, std::set<std::string>& included,
                                    int depth, const std::filesystem::path& sourceDirectory) {
    if (depth > 16) return core::fail(std::string(file), "", "#include nested too deeply");
    auto source = shaderText(file, sourceDirectory);
    if (!source) return std::unexpected(source.error());
    std::string_view text = *source;
    int line = 1;
    while (!text.empty()) {
        const std::size_t end = text.find('\n');
        const std::string_view l = text.substr(0, end);
        text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
        if (l.starts_with("#include")) {
            const std::size_t a = l.find('"'), b = l.rfind('"');
            if (a == std::string_view::npos || b <= a)
                return core::fail(std::string(file), "line " + std::to_string(line), "malformed #include");
            const std::string name = "include/" + std::string(l.substr(a + 1, b - a - 1));
            if (included.insert(name).second) {
                if (auto r = appendExpanded(name, out, included, depth + 1, sourceDirectory); !r) return r;
                out += "#line " + std::to_string(line + 1) + "\n";
            }
        } else {
            out.append(l);
            out += '\n';
        }
        ++line;
    }
    return {};
}

gl::ShaderStage stageOf(std::string_view file) {
    if (file.ends_with(".frag")) return gl::ShaderStage::Fragment;
    if (file.ends_with(".comp")) return gl::ShaderStage::Compute;
    return gl::ShaderStage::Vertex;
}

}  // namespace

core::Expected<std::string> ShaderLibrary::expand(std::string_view file, std::span<const std::string> defines,
                                                  const std::filesystem::path& sourceDirectory) {
    std::string out = "#version 450 core\n";
    for (const std::string& d : defines) out += "#define " + d + "\n";
    out += "#line 1\n";
    std::set<std::string> included;
    if (auto r = appendExpanded(file, out, included, 0, sourceDirectory); !r) return std::unexpected(r.error());
    return out;
}

core::Expected<gl::Program> ShaderLibrary::build(const Variant& v, const std::filesystem::path& sourceDirectory) {
    std::vector<gl::ShaderSource> sources;
    for (const std::string& f : v.files) {
        auto text = expand(f, v.defines, sourceDirectory);
        if (!text) return std::unexpected(text.error());
        sources.push_back({stageOf(f), f, std::move(*text)});
    }
    return gl::Program::create(sources);
}

core::Expected<const gl::Program*> ShaderLibrary::program(std::span<const std::string_view> files,
                                                          std::span<const std::string> defines) {
    std::string key;
    for (auto f : files) key += std::string(f) + ";";
    key += "|";
    for (const auto& d : defines) key += d + ";";
    if (auto it = programs_.find(key); it != programs_.end()) return it->second.program.get();
    Variant v{{files.begin(), files.end()}, {defines.begin(), defines.end()}, nullptr};
    auto program = build(v, sourceDirectory_);
    if (!program) return std::unexpected(program.error());
    v.program = std::make_unique<gl::Program>(std::move(*program));
    const gl::Program* raw = v.program.get();
    programs_.emplace(key, std::move(v));
    return raw;
}

core::Expected<std::size_t> ShaderLibrary::reload() {
    std::size_t rebuilt = 0;
    std::optional<core::Error> firstFailure;
    for (auto& [key, v] : programs_) {
        auto program = build(v, sourceDirectory_);
        if (!program) {
            if (!firstFailure) firstFailure = program.error();
            continue;
        }
        *v.program = std::move(*program);  // in place: pointers handed out stay valid
        ++rebuilt;
    }
    if (firstFailure) return std::unexpected(*firstFailure);
    return rebuilt;
}

}  // namespace facet::render
