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

// Split-sum DFG terms (A, B) with E(f0) = f0 A + B (Karis 2013), estimated independently of the GPU table:
// visible-normal sampling (Heitz 2018, "Sampling the GGX Distribution of Visible Normals") on a stratified
// `samplesPerAxis`^2 grid, where f cos / pdf = F * G2 / G1(v). Roughness is clamped as in the shader.
glm::dvec2 splitSumDfg(double NoV, double perceptualRoughness, int samplesPerAxis = 256);

}  // namespace facet::render::reference
