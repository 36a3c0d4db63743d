#pragma once
// C++ reference of the shader BRDF in render/shaders/include/brdf.glsl, in double precision. Used by the BRDF
// test (GPU vs CPU) and by tests that predict shaded radiance. Same formulas, same clamps.
#include <facet/core/Math.hpp>

namespace facet::render::reference {

inline constexpr double kMinPerceptualRoughness = 0.045;
inline constexpr double kMinNdotV = 1e-4;

struct Lobes {
    glm::dvec3 diffuse{0.0};
    glm::dvec3 specular{0.0};
};

double distributionGgx(double NoH, double alpha);
double visibilitySmithGgxCorrelated(double NoV, double NoL, double alpha);
glm::dvec3 fresnelSchlick(const glm::dvec3& f0, double VoH);
Lobes evaluateBrdf(const glm::dvec3& n, const glm::dvec3& v, const glm::dvec3& l, double perceptualRoughness,
                   const glm::dvec3& f0, const glm::dvec3& diffuseColor);

}  // namespace facet::render::reference
