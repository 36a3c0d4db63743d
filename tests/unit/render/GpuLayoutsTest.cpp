// The GPU layouts (facet/render/GpuLayouts.hpp) as the driver sees them: for each struct, a compute shader built
// from the generated GLSL reads the second record of an array the CPU filled (so the array stride counts too)
// and writes its fields back in declaration order; the words must be the C++ record's own. A field whose GLSL
// offset differs from its C++ offset (a vec3 slipped in, a reordered field) shifts the words and fails. Uniform
// blocks are read the same way from a bound std140 block.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include <facet/render/GpuLayouts.hpp>
#include <facet/render/RenderWorld.hpp>
#include <facet/render/gl/Gl.hpp>

#include "GlTestContext.hpp"

using namespace facet;

namespace {

class GpuLayoutsTest : public test::GlTest {};

// GLSL that appends `expr`'s words to the output, as floats.
std::string emitField(std::string_view type, const std::string& expr, std::string_view extent) {
    int count = 1;
    if (!extent.empty()) count = std::stoi(std::string(extent.substr(1, extent.size() - 2)));
    std::string out;
    for (int e = 0; e < count; ++e) {
        const std::string x = expr + (extent.empty() ? "" : "[" + std::to_string(e) + "]");
        if (type == "mat4")
            for (int c = 0; c < 4; ++c) out += "    o[k++] = " + x + "[" + std::to_string(c) + "];\n";
        else if (type == "uvec4")
            out += "    o[k++] = uintBitsToFloat(" + x + ");\n";
        else
            out += "    o[k++] = " + x + ";\n";
    }
    return out;
}

std::string capitalised(std::string_view name) { return std::string(1, char(std::toupper(name[0]))) + std::string(name.substr(1)); }

// Runs `body` (which writes o[]) in a one-invocation compute shader and returns the vec4s it wrote.
std::vector<vec4> runProbe(const std::string& declarations, const std::string& body, std::size_t words, const render::gl::Buffer* input,
                           const render::gl::Buffer* block, std::uint32_t blockBinding) {
    const std::string text = "#version 450 core\n" + render::gpuLayoutsGlsl() + "layout(local_size_x = 1) in;\n" + declarations +
                             "layout(std430, binding = SSBO_COMPUTE_OUTPUT) writeonly buffer Out { vec4 o[]; };\n"
                             "void main() {\n    int k = 0;\n" + body + "}\n";
    const render::gl::ShaderSource source{render::gl::ShaderStage::Compute, "layout probe", text};
    auto program = render::gl::Program::create(std::span(&source, 1));
    EXPECT_TRUE(program) << program.error().toString() << "\n" << text;
    if (!program) return {};
    auto out = render::gl::Buffer::create(words * 16, nullptr, false);
    if (input) render::gl::bindStorageBuffer(render::ssbo::ComputeInput, *input);
    if (block) render::gl::bindUniformBuffer(blockBinding, *block);
    render::gl::bindStorageBuffer(render::ssbo::ComputeOutput, out);
    program->use();
    render::gl::dispatchCompute(1, 1, 1);
    render::gl::storageBarrier();
    std::vector<vec4> result(words);
    out.read(0, words * 16, result.data());
    return result;
}

// Two records whose every 32-bit word is distinct (floats, so uvec4 fields carry float bit patterns).
template <class T>
std::vector<T> distinctRecords() {
    static_assert(sizeof(T) % 16 == 0);
    std::vector<float> words(2 * sizeof(T) / 4);
    for (std::size_t i = 0; i < words.size(); ++i) words[i] = 0.5f + float(i);
    std::vector<T> records(2);
    std::memcpy(static_cast<void*>(records.data()), words.data(), words.size() * 4);
    return records;
}

template <class T>
void expectWords(const std::vector<vec4>& got, const T& record) {
    ASSERT_EQ(got.size() * 16, sizeof(T));
    std::vector<vec4> expected(sizeof(T) / 16);
    std::memcpy(expected.data(), &record, sizeof(T));
    for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(got[i], expected[i]) << "vec4 " << i;
}

#define FACET_PROBE_FIELD(type, name, extent, init) body += emitField(#type, "r." #name, #extent);
#define FACET_PROBE_STRUCT(Name, FIELDS)                                                                                    \
    TEST_F(GpuLayoutsTest, Name##ReadsInGlslAsWrittenInCpp) {                                                              \
        const std::vector<render::Name> records = distinctRecords<render::Name>();                                         \
        auto input = render::gl::Buffer::create(records.size() * sizeof(render::Name), records.data(), false);            \
        std::string body = "    " #Name " r = records[1];\n";                                                               \
        FIELDS(FACET_PROBE_FIELD)                                                                                           \
        const std::string decl = "layout(std430, binding = SSBO_COMPUTE_INPUT) readonly buffer In { " #Name " records[]; };\n"; \
        expectWords(runProbe(decl, body, sizeof(render::Name) / 16, &input, nullptr, 0), records[1]);                     \
    }
FACET_PROBE_STRUCT(GpuLight, FACET_GPU_LIGHT)
FACET_PROBE_STRUCT(GpuDraw, FACET_GPU_DRAW)
FACET_PROBE_STRUCT(GpuMaterial, FACET_GPU_MATERIAL)
FACET_PROBE_STRUCT(GpuSdfNode, FACET_GPU_SDF_NODE)
FACET_PROBE_STRUCT(GpuSdfRoot, FACET_GPU_SDF_ROOT)
FACET_PROBE_STRUCT(GpuSdfMaterial, FACET_GPU_SDF_MATERIAL)

#define FACET_PROBE_MEMBER(type, name, extent, init) body += emitField(#type, "u" + capitalised(#name), #extent);
#define FACET_PROBE_BLOCK(Name, FIELDS, binding)                                                             \
    TEST_F(GpuLayoutsTest, Name##BlockReadsInGlslAsWrittenInCpp) {                                           \
        const render::Name record = distinctRecords<render::Name>()[1];                                      \
        auto block = render::gl::Buffer::create(sizeof record, &record, false);                              \
        std::string body;                                                                                    \
        FIELDS(FACET_PROBE_MEMBER)                                                                           \
        expectWords(runProbe("", body, sizeof(render::Name) / 16, nullptr, &block, binding), record);       \
    }
FACET_PROBE_BLOCK(FrameUniforms, FACET_FRAME_UNIFORMS, render::ubo::Frame)
FACET_PROBE_BLOCK(EnvironmentUniforms, FACET_ENVIRONMENT_UNIFORMS, render::ubo::Environment)
FACET_PROBE_BLOCK(ClusterUniforms, FACET_CLUSTER_UNIFORMS, render::ubo::Clusters)

TEST_F(GpuLayoutsTest, EveryBindingAndConstantIsAMacroWithItsValue) {
    const std::string& glsl = render::gpuLayoutsGlsl();
    EXPECT_NE(glsl.find("#define SSBO_DRAW_ORDER 14\n"), std::string::npos);
    EXPECT_NE(glsl.find("#define UNIT_GBUFFER_NORMAL 9\n"), std::string::npos);  // a capital run stays one word
    EXPECT_NE(glsl.find("#define UNIT_SDF_IDS 13\n"), std::string::npos);
    EXPECT_NE(glsl.find("#define UBO_CLUSTERS 2\n"), std::string::npos);
    EXPECT_NE(glsl.find("const uint FALLOFF_CLQ = 1u;\n"), std::string::npos);
    EXPECT_NE(glsl.find("const uint LIGHT_DIRECTIONAL = 2u;\n"), std::string::npos);
    EXPECT_EQ(std::uint32_t(render::LightKind::Directional), render::gpu::LightDirectional);
}

TEST(GpuLayoutsDefaults, RecordsStartZeroedExceptWhereTheyDocumentADefault) {
    const render::GpuLight light;
    const render::GpuDraw draw;
    std::vector<float> zeros(sizeof(render::GpuDraw) / 4, 0.0f);
    EXPECT_EQ(std::memcmp(&light, zeros.data(), sizeof light), 0);
    EXPECT_EQ(std::memcmp(&draw, zeros.data(), sizeof draw), 0);
    const render::GpuSdfNode node;
    EXPECT_EQ(node.toLocal, mat4(1.0f));
    EXPECT_EQ(node.repeat, vec4(1.0f));
    const render::GpuSdfMaterial material;
    EXPECT_EQ(material.params, vec4(1.0f, 1.0f, 0.0f, 0.0f));
}

}  // namespace
