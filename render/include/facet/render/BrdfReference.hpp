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

// Split-sum DFG terms (A, B) with E(f0) = f0 A + B (Karis 2013), the single-scattering directional albedo of
// the specular lobe, computed by a different algorithm than the GPU table's visible-normal Monte Carlo
// (dfg.comp): a deterministic midpoint quadrature of the integral over half vectors, in the coordinates where
// the GGX distribution of projected microfacet area is uniform (u = tan^2 / (alpha^2 + tan^2) of the half
// vector's polar angle, and its azimuth), which resolves the lobe at every roughness:
//   E = integral of D V F n.l 4 (v.h) dw_h  =  (1 / 2pi) integral du dphi of V F n.l 4 (v.h) / (n.h).
// `uSteps` x `phiSteps` cells (phi over [0, pi], the integrand being even in phi), crowded towards grazing
// half vectors. Roughness and n.v are
// clamped as in the shader. Checked against closed forms at alpha = 1 and in the mirror limit (IblTest).
glm::dvec2 splitSumDfg(double NoV, double perceptualRoughness, int uSteps = 1024, int phiSteps = 256);

// The directional albedo of the diffuse lobe's Fresnel weight: C(n.v) = (1 / pi) integral of (1 - (1 - v.h)^5)
// n.l dw_l over the hemisphere, so that a surface under uniform light reflects diffuseColor (1 - f0) C of it
// diffusely ((1 - F) = (1 - f0)(1 - Fc), and neither depends on the roughness). Midpoint quadrature in
// (sin^2 theta, phi), where n.l dw is uniform; the GPU table's third channel samples it by Monte Carlo.
double diffuseFresnelWeight(double NoV, int muSteps = 512, int phiSteps = 256);

// Multiscatter energy compensation of the shading (shading.glsl): 1 + f0 (1 / E(1) - 1), E(1) = A + B.
glm::dvec3 energyCompensation(const glm::dvec3& f0, const glm::dvec2& dfg);

}  // namespace facet::render::reference
