// The GLSL side of facet/render/GpuLayouts.hpp, generated from the same X-macro tables: what the shaders get
// from `#include "layouts.glsl"`.
#include <cctype>

#include <facet/render/GpuLayouts.hpp>

namespace facet::render {
namespace {

// CamelCase -> UPPER_SNAKE, a word starting at each capital that follows a lower-case letter or digit
// (GBufferNormal -> GBUFFER_NORMAL, SdfIds -> SDF_IDS).
std::string upperSnake(std::string_view name) {
    std::string out;
    for (std::size_t i = 0; i < name.size(); ++i) {
        const auto c = static_cast<unsigned char>(name[i]);
        if (i > 0 && std::isupper(c) && !std::isupper(static_cast<unsigned char>(name[i - 1]))) out += '_';
        out += static_cast<char>(std::toupper(c));
    }
    return out;
}

std::string generate() {
    std::string g = "// Generated from facet/render/GpuLayouts.hpp (render/src/GpuLayouts.cpp): edit that file, not this.\n";
    auto binding = [&](const char* prefix, std::string_view name, std::uint32_t index) {
        g += "#define " + std::string(prefix) + upperSnake(name) + " " + std::to_string(index) + "\n";
    };
#define FACET_EMIT_UBO(name, index) binding("UBO_", #name, index);
#define FACET_EMIT_SSBO(name, index) binding("SSBO_", #name, index);
#define FACET_EMIT_UNIT(name, index) binding("UNIT_", #name, index);
    FACET_UNIFORM_BLOCKS(FACET_EMIT_UBO)
    FACET_STORAGE_BUFFERS(FACET_EMIT_SSBO)
    FACET_TEXTURE_UNITS(FACET_EMIT_UNIT)
#undef FACET_EMIT_UBO
#undef FACET_EMIT_SSBO
#undef FACET_EMIT_UNIT
#define FACET_EMIT_CONSTANT(name, value) g += "const uint " + upperSnake(#name) + " = " #value "u;\n";
    FACET_GPU_CONSTANTS(FACET_EMIT_CONSTANT)
#undef FACET_EMIT_CONSTANT
#define FACET_EMIT_FIELD(type, name, extent, init) g += "    " #type " " #name #extent ";\n";
#define FACET_EMIT_STRUCT(Name, FIELDS) \
    g += "struct " #Name " {\n";        \
    FIELDS(FACET_EMIT_FIELD)            \
    g += "};\n";
    FACET_EMIT_STRUCT(GpuLight, FACET_GPU_LIGHT)
    FACET_EMIT_STRUCT(GpuDraw, FACET_GPU_DRAW)
    FACET_EMIT_STRUCT(GpuMaterial, FACET_GPU_MATERIAL)
    FACET_EMIT_STRUCT(GpuSdfNode, FACET_GPU_SDF_NODE)
    FACET_EMIT_STRUCT(GpuSdfRoot, FACET_GPU_SDF_ROOT)
    FACET_EMIT_STRUCT(GpuSdfMaterial, FACET_GPU_SDF_MATERIAL)
#undef FACET_EMIT_STRUCT
#undef FACET_EMIT_FIELD
    // Block members are u + the field's name capitalised.
    auto member = [&](std::string_view type, std::string_view name, std::string_view extent) {
        g += "    " + std::string(type) + " u" + char(std::toupper(static_cast<unsigned char>(name[0]))) +
             std::string(name.substr(1)) + std::string(extent) + ";\n";
    };
#define FACET_EMIT_MEMBER(type, name, extent, init) member(#type, #name, #extent);
#define FACET_EMIT_BLOCK(Block, binding, FIELDS)                                        \
    g += "layout(std140, binding = " binding ") uniform " #Block " {\n";               \
    FIELDS(FACET_EMIT_MEMBER)                                                          \
    g += "};\n";
    FACET_EMIT_BLOCK(FrameData, "UBO_FRAME", FACET_FRAME_UNIFORMS)
    FACET_EMIT_BLOCK(EnvironmentData, "UBO_ENVIRONMENT", FACET_ENVIRONMENT_UNIFORMS)
    FACET_EMIT_BLOCK(ClusterData, "UBO_CLUSTERS", FACET_CLUSTER_UNIFORMS)
#undef FACET_EMIT_BLOCK
#undef FACET_EMIT_MEMBER
    return g;
}

}  // namespace

const std::string& gpuLayoutsGlsl() {
    static const std::string text = generate();
    return text;
}

}  // namespace facet::render
