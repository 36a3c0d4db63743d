#include <algorithm>
#include <cmath>

#include <facet/render/GpuLayouts.hpp>
#include "BlurPyramid.hpp"

namespace facet::render {

int pyramidLevelCount(int width, int height, int wanted) {
    const int full = int(std::floor(std::log2(float(std::max({width, height, 1}))))) + 1;
    return std::clamp(wanted, 1, full);
}

core::Expected<void> buildBlurPyramid(ShaderLibrary& shaders, const gl::Texture2D& texture) {
    static constexpr std::string_view kFiles[] = {"blur_pyramid.comp"};
    auto program = shaders.program(kFiles, {});
    if (!program) return std::unexpected(program.error());
    (*program)->use();
    for (int level = 1, w = texture.width() / 2, h = texture.height() / 2; level < texture.levels();
         ++level, w = std::max(w / 2, 1), h = std::max(h / 2, 1)) {
        gl::bindImage(unit::PyramidFiner, texture, level - 1, gl::ImageAccess::Read);
        gl::bindImage(unit::PyramidOutput, texture, level, gl::ImageAccess::Write);
        gl::dispatchCompute(std::uint32_t((w + 7) / 8), std::uint32_t((h + 7) / 8), 1);
        gl::imageBarrier();
    }
    return {};
}

}  // namespace facet::render
