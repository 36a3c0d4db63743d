// Shader assembly: prepend "#version 450 core" and the variant's defines, expand includes (each at most once per
// stage, with #line directives so driver messages point at the right line), compile, link, cache.
#include <set>

#include <facet/render/GpuLayouts.hpp>
#include <facet/render/ShaderLibrary.hpp>

namespace facet::render {
namespace {

constexpr std::string_view kLayoutsInclude = "include/layouts.glsl";

core::Expected<void> appendExpanded(std::string_view file, std::string& out, std::set<std::string>& included,
                                    int depth) {
    // layouts.glsl is generated from the C++ layout tables (facet/render/GpuLayouts.hpp), not embedded.
    const core::EmbeddedFile* f = file == kLayoutsInclude ? nullptr : core::findEmbedded(embeddedShaders(), file);
    if (!f && file != kLayoutsInclude) return core::fail(std::string(file), "", "no such embedded shader file");
    if (depth > 16) return core::fail(std::string(file), "", "#include nested too deeply");
    std::string_view text = f ? std::string_view(f->data) : std::string_view(gpuLayoutsGlsl());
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
                if (auto r = appendExpanded(name, out, included, depth + 1); !r) return r;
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

core::Expected<std::string> ShaderLibrary::expand(std::string_view file, std::span<const std::string> defines) {
    std::string out = "#version 450 core\n";
    for (const std::string& d : defines) out += "#define " + d + "\n";
    out += "#line 1\n";
    std::set<std::string> included;
    if (auto r = appendExpanded(file, out, included, 0); !r) return std::unexpected(r.error());
    return out;
}

core::Expected<const gl::Program*> ShaderLibrary::program(std::span<const std::string_view> files,
                                                          std::span<const std::string> defines) {
    std::string key;
    for (auto f : files) key += std::string(f) + ";";
    key += "|";
    for (const auto& d : defines) key += d + ";";
    if (auto it = programs_.find(key); it != programs_.end()) return it->second.get();
    std::vector<gl::ShaderSource> sources;
    for (auto f : files) {
        auto text = expand(f, defines);
        if (!text) return std::unexpected(text.error());
        sources.push_back({stageOf(f), std::string(f), std::move(*text)});
    }
    auto program = gl::Program::create(sources);
    if (!program) return std::unexpected(program.error());
    auto owned = std::make_unique<gl::Program>(std::move(*program));
    const gl::Program* raw = owned.get();
    programs_.emplace(key, std::move(owned));
    return raw;
}

}  // namespace facet::render
