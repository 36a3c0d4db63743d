#pragma once
// A blur pyramid in a texture's mip chain: each level below 0 a binomial (~Gaussian) 2x downsample of the one
// above (shaders/blur_pyramid.comp), so level k is close to a Gaussian of level 0 with sigma ~ 2^(k-1) pixels
// for k >= 2 (0.87 px at level 1). Screen-space reflections read it at their cone's footprint, depth of field's
// fast mode at the circle of confusion.
#include <facet/core/Error.hpp>
#include <facet/render/ShaderLibrary.hpp>
#include <facet/render/gl/Gl.hpp>

namespace facet::render {

// Fills levels 1.. of `texture` (RGBA16F) from its level 0.
core::Expected<void> buildBlurPyramid(ShaderLibrary& shaders, const gl::Texture2D& texture);

// Levels of a pyramid over a width x height target: at most `wanted`, down to a 1-texel-wide level.
int pyramidLevelCount(int width, int height, int wanted);

}  // namespace facet::render
