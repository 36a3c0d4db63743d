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

glm::dvec2 splitSumDfg(double NoV, double perceptualRoughness, int uSteps, int phiSteps) {
    constexpr double kPi = 3.14159265358979323846;
    NoV = std::max(NoV, kMinNdotV);
    const double r = std::clamp(perceptualRoughness, kMinPerceptualRoughness, 1.0);
    const double alpha = r * r, a2 = alpha * alpha;
    const glm::dvec3 v(std::sqrt(1.0 - NoV * NoV), 0.0, NoV);
    double a = 0.0, b = 0.0;
    for (int i = 0; i < uSteps; ++i) {
        // tan^2(theta_h) = alpha^2 u / (1 - u): the polar angle at which a fraction u of the projected
        // microfacet area lies closer to the normal. Cells are crowded towards u = 1 by u = 1 - (1 - s)^3:
        // there the half vectors of grazing views tilt far and n.l / n.h changes fastest (uniform cells in u
        // were 2e-3 off at n.v = 0.02; these converge to 1e-6 at 1024 steps).
        const double s = (i + 0.5) / uSteps;
        const double u = 1.0 - (1.0 - s) * (1.0 - s) * (1.0 - s), du = 3.0 * (1.0 - s) * (1.0 - s);
        const double cos2 = (1.0 - u) / (1.0 + (a2 - 1.0) * u);
        const double NoH = std::sqrt(cos2), sinH = std::sqrt(std::max(0.0, 1.0 - cos2));
        for (int j = 0; j < phiSteps; ++j) {
            const double phi = kPi * (j + 0.5) / phiSteps;
            const glm::dvec3 h(sinH * std::cos(phi), sinH * std::sin(phi), NoH);
            const double VoH = glm::dot(v, h);
            if (VoH <= 0.0) continue;
            const double NoL = 2.0 * VoH * NoH - NoV;  // l = 2 (v.h) h - v
            if (NoL <= 0.0) continue;
            const double w = visibilitySmithGgxCorrelated(NoV, NoL, alpha) * NoL * 4.0 * VoH / NoH * du;
            const double fc = std::pow(1.0 - VoH, 5.0);
            a += (1.0 - fc) * w;
            b += fc * w;
        }
    }
    // du dphi / (2 pi) over phi in [0, 2pi) = 2 x the half range: cell area (1/uSteps)(pi/phiSteps) x 2 / 2pi
    // (du / ds is in w).
    const double cell = 1.0 / (double(uSteps) * double(phiSteps));
    return glm::dvec2(a, b) * cell;
}

double diffuseFresnelWeight(double NoV, int muSteps, int phiSteps) {
    constexpr double kPi = 3.14159265358979323846;
    NoV = std::max(NoV, kMinNdotV);
    const glm::dvec3 v(std::sqrt(1.0 - NoV * NoV), 0.0, NoV);
    // n.l dw = d(sin^2 theta) dphi / 2; over phi in [0, pi] (even in phi) that is twice the half.
    double sum = 0.0;
    for (int i = 0; i < muSteps; ++i) {
        const double sin2 = (double(i) + 0.5) / double(muSteps), sinTheta = std::sqrt(sin2), cosTheta = std::sqrt(1.0 - sin2);
        for (int j = 0; j < phiSteps; ++j) {
            const double phi = (double(j) + 0.5) / double(phiSteps) * kPi;
            const glm::dvec3 l(sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta);
            const double VoH = std::sqrt(std::max(0.0, 0.5 * (1.0 + glm::dot(v, l))));  // v.h for h = (v + l) / |v + l|
            sum += 1.0 - std::pow(1.0 - VoH, 5.0);
        }
    }
    // (1 / pi) * (1 / 2) * (2 over the mirrored half) * (1 * pi) * mean = mean.
    return sum / (double(muSteps) * double(phiSteps));
}

glm::dvec3 energyCompensation(const glm::dvec3& f0, const glm::dvec2& dfg) {
    return glm::dvec3(1.0) + f0 * (1.0 / std::max(dfg.x + dfg.y, 1e-4) - 1.0);
}

}  // namespace facet::render::reference
