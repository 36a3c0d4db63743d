// Double-precision mirror of brdf.glsl (see the header there for the formulas and their sources).
#include <algorithm>
#include <cmath>

#include <facet/render/BrdfReference.hpp>

namespace facet::render::reference {

double distributionGgx(double NoH, double alpha) {
    const double a2 = alpha * alpha;
    const double f = (NoH * NoH) * (a2 - 1.0) + 1.0;
    return a2 / (3.14159265358979323846 * f * f);
}

double visibilitySmithGgxCorrelated(double NoV, double NoL, double alpha) {
    const double a2 = alpha * alpha;
    const double ggxV = NoL * std::sqrt(NoV * NoV * (1.0 - a2) + a2);
    const double ggxL = NoV * std::sqrt(NoL * NoL * (1.0 - a2) + a2);
    return 0.5 / (ggxV + ggxL);
}

glm::dvec3 fresnelSchlick(const glm::dvec3& f0, double VoH) {
    return f0 + (glm::dvec3(1.0) - f0) * std::pow(1.0 - VoH, 5.0);
}

Lobes evaluateBrdf(const glm::dvec3& n, const glm::dvec3& v, const glm::dvec3& l, double perceptualRoughness,
                   const glm::dvec3& f0, const glm::dvec3& diffuseColor) {
    const glm::dvec3 h = glm::normalize(v + l);
    const double NoV = std::max(glm::dot(n, v), kMinNdotV);
    const double NoL = std::clamp(glm::dot(n, l), 0.0, 1.0);
    const double NoH = std::clamp(glm::dot(n, h), 0.0, 1.0);
    const double VoH = std::clamp(glm::dot(v, h), 0.0, 1.0);
    const double r = std::clamp(perceptualRoughness, kMinPerceptualRoughness, 1.0);
    const double alpha = r * r;
    const glm::dvec3 F = fresnelSchlick(f0, VoH);
    Lobes lobes;
    lobes.specular = distributionGgx(NoH, alpha) * visibilitySmithGgxCorrelated(NoV, NoL, alpha) * F;
    lobes.diffuse = (glm::dvec3(1.0) - F) * diffuseColor / 3.14159265358979323846;
    return lobes;
}

}  // namespace facet::render::reference
