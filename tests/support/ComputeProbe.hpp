#pragma once
// Runs a debug compute shader over a list of inputs (render/shaders/debug/*_probe.comp convention: inputs in
// storage buffer 0, `outputsPerInput` vec4 results per input in storage buffer 1, the count at uniform location
// 0, 64 invocations per group) and reads the results back. Fails the calling test if the shader does not build.
#include <gtest/gtest.h>

#include <string_view>
#include <vector>

#include <facet/render/GpuLayouts.hpp>
#include <facet/render/ShaderLibrary.hpp>
#include <facet/render/gl/Gl.hpp>

namespace facet::test {

template <class Input>
std::vector<vec4> runComputeProbe(std::string_view file, const std::vector<Input>& inputs, std::size_t outputsPerInput) {
    render::ShaderLibrary shaders;
    const std::string_view files[] = {file};
    auto program = shaders.program(files);
    EXPECT_TRUE(program) << program.error().toString();
    if (!program) return {};
    auto in = render::gl::Buffer::create(inputs.size() * sizeof(Input), inputs.data(), false);
    auto out = render::gl::Buffer::create(inputs.size() * outputsPerInput * sizeof(vec4), nullptr, false);
    render::gl::bindStorageBuffer(render::ssbo::ComputeInput, in);
    render::gl::bindStorageBuffer(render::ssbo::ComputeOutput, out);
    (*program)->use();
    (*program)->set(0, std::uint32_t(inputs.size()));
    render::gl::dispatchCompute(std::uint32_t((inputs.size() + 63) / 64), 1, 1);
    render::gl::storageBarrier();
    std::vector<vec4> results(inputs.size() * outputsPerInput);
    out.read(0, results.size() * sizeof(vec4), results.data());
    return results;
}

}  // namespace facet::test
