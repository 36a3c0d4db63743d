#pragma once
// Double-precision C++ mirror of the tone curves in render/shaders/include/tonemap.glsl (formulas and sources
// are documented there). Used by the tonemap test (GPU vs CPU).
#include <facet/core/Math.hpp>

namespace facet::render::reference {

glm::dvec3 tonemapAcesFitted(const glm::dvec3& color);
glm::dvec3 tonemapPbrNeutral(const glm::dvec3& color);
glm::dvec3 tonemapAgx(const glm::dvec3& color);

}  // namespace facet::render::reference
