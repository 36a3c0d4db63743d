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

glm::dvec2 splitSumDfg(double NoV, double perceptualRoughness, int samplesPerAxis) {
    NoV = std::max(NoV, kMinNdotV);
    const double r = std::clamp(perceptualRoughness, kMinPerceptualRoughness, 1.0);
    const double alpha = r * r, a2 = alpha * alpha;
    const glm::dvec3 v(std::sqrt(1.0 - NoV * NoV), 0.0, NoV);
    // Visible-normal sampling frame: the view stretched to the unit-roughness configuration.
    const glm::dvec3 vh = glm::normalize(glm::dvec3(alpha * v.x, alpha * v.y, v.z));
    const double lensq = vh.x * vh.x + vh.y * vh.y;
    const glm::dvec3 t1 = lensq > 0.0 ? glm::dvec3(-vh.y, vh.x, 0.0) / std::sqrt(lensq) : glm::dvec3(1.0, 0.0, 0.0);
    const glm::dvec3 t2 = glm::cross(vh, t1);
    const double g1v = 2.0 * NoV / (NoV + std::sqrt(a2 + (1.0 - a2) * NoV * NoV));
    double a = 0.0, b = 0.0;
    const int n = samplesPerAxis;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const double u1 = (i + 0.5) / n, u2 = (j + 0.5) / n;
            const double radius = std::sqrt(u1), phi = 2.0 * 3.14159265358979323846 * u2;
            double p1 = radius * std::cos(phi), p2 = radius * std::sin(phi);
            const double s = 0.5 * (1.0 + vh.z);
            p2 = (1.0 - s) * std::sqrt(1.0 - p1 * p1) + s * p2;
            const glm::dvec3 nh = p1 * t1 + p2 * t2 + std::sqrt(std::max(0.0, 1.0 - p1 * p1 - p2 * p2)) * vh;
            const glm::dvec3 h = glm::normalize(glm::dvec3(alpha * nh.x, alpha * nh.y, std::max(0.0, nh.z)));
            const double VoH = glm::dot(v, h);
            const glm::dvec3 l = 2.0 * VoH * h - v;
            if (l.z <= 0.0 || VoH <= 0.0) continue;
            const double g2 = 4.0 * visibilitySmithGgxCorrelated(NoV, l.z, alpha) * l.z * NoV;
            const double weight = g2 / g1v;
            const double fc = std::pow(1.0 - VoH, 5.0);
            a += (1.0 - fc) * weight;
            b += fc * weight;
        }
    return glm::dvec2(a, b) / double(n * n);
}

}  // namespace facet::render::reference
