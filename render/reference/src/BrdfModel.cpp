#include <algorithm>
#include <cmath>

#include <facet/reference/BrdfModel.hpp>

#include "Frames.hpp"

namespace facet::reference {
namespace {

dvec3 schlick(const dvec3& f0, double cosVH) {
    const double m = std::pow(std::clamp(1.0 - cosVH, 0.0, 1.0), 5.0);
    return f0 + (dvec3(1.0) - f0) * m;
}

}  // namespace

BrdfModel::BrdfModel(const BrdfInputs& in) {
    const double metallic = std::clamp(in.metallic, 0.0, 1.0);
    diffuse_ = in.baseColor * (1.0 - metallic);
    f0_ = glm::mix(dvec3(0.04), in.baseColor, metallic);
    const double r = std::clamp(in.roughness, 0.045, 1.0);
    alpha_ = r * r;
}

double BrdfModel::ggxD(double cosH) const {
    const double a2 = alpha_ * alpha_;
    const double d = cosH * cosH * (a2 - 1.0) + 1.0;
    return a2 / (kPi * d * d);
}

// Smith's masking for GGX, G1(v) = 2 n.v / (n.v + sqrt(a^2 + (1 - a^2) (n.v)^2)).
double BrdfModel::smithG1(double cosV) const {
    const double a2 = alpha_ * alpha_;
    return 2.0 * cosV / (cosV + std::sqrt(a2 + (1.0 - a2) * cosV * cosV));
}

// V = G2 / (4 n.l n.v) with the height-correlated G2 = 1 / (1 + Lambda(v) + Lambda(l)),
// Lambda(x) = (sqrt(1 + a^2 tan^2) - 1) / 2, written without the tangent.
double BrdfModel::visibility(double cosV, double cosL) const {
    const double a2 = alpha_ * alpha_;
    const double lv = cosL * std::sqrt(cosV * cosV * (1.0 - a2) + a2);
    const double ll = cosV * std::sqrt(cosL * cosL * (1.0 - a2) + a2);
    return 0.5 / (lv + ll);
}

dvec3 BrdfModel::evaluate(const dvec3& v, const dvec3& l) const {
    if (v.z <= 0.0 || l.z <= 0.0) return dvec3(0.0);
    const dvec3 h = glm::normalize(v + l);
    const dvec3 f = schlick(f0_, std::max(glm::dot(v, h), 0.0));
    const dvec3 specular = f * (ggxD(h.z) * visibility(v.z, l.z));
    return (dvec3(1.0) - f) * diffuse_ / kPi + specular;
}

// The specular lobe's share of the samples: its Fresnel weight at normal view against the diffuse albedo, so
// metals sample almost only specular and dark dielectrics mostly diffuse; never 0 or 1 (both lobes keep
// support).
double BrdfModel::specularProbability(const dvec3& v) const {
    const dvec3 f = schlick(f0_, v.z);
    const double s = (f.x + f.y + f.z) / 3.0;
    const double d = (diffuse_.x + diffuse_.y + diffuse_.z) / 3.0 * (1.0 - s);
    return std::clamp(s / std::max(s + d, 1e-12), 0.05, 0.95);
}

double BrdfModel::pdf(const dvec3& v, const dvec3& l) const {
    if (v.z <= 0.0 || l.z <= 0.0) return 0.0;
    const dvec3 h = glm::normalize(v + l);
    const double vh = glm::dot(v, h);
    if (vh <= 0.0) return 0.0;
    // Visible normals: D_v(h) = G1(v) max(0, v.h) D(h) / n.v; the reflection's Jacobian is 1 / (4 v.h).
    const double specular = smithG1(v.z) * ggxD(h.z) / (4.0 * v.z);
    const double diffuse = l.z / kPi;
    const double p = specularProbability(v);
    return p * specular + (1.0 - p) * diffuse;
}

BrdfSample BrdfModel::sample(const dvec3& v, double u0, double u1, double u2) const {
    BrdfSample s;
    if (v.z <= 0.0) return s;
    if (u0 < specularProbability(v)) {
        // Heitz 2018, listing 1: stretch the view, sample the projected hemisphere, unstretch.
        const dvec3 vh = glm::normalize(dvec3(alpha_ * v.x, alpha_ * v.y, v.z));
        const double lensq = vh.x * vh.x + vh.y * vh.y;
        const dvec3 t1 = lensq > 0.0 ? dvec3(-vh.y, vh.x, 0.0) / std::sqrt(lensq) : dvec3(1.0, 0.0, 0.0);
        const dvec3 t2 = glm::cross(vh, t1);
        const double r = std::sqrt(u1), phi = 2.0 * kPi * u2;
        const double p1 = r * std::cos(phi);
        double p2 = r * std::sin(phi);
        const double blend = 0.5 * (1.0 + vh.z);
        p2 = (1.0 - blend) * std::sqrt(std::max(0.0, 1.0 - p1 * p1)) + blend * p2;
        const dvec3 nh = p1 * t1 + p2 * t2 + std::sqrt(std::max(0.0, 1.0 - p1 * p1 - p2 * p2)) * vh;
        const dvec3 h = glm::normalize(dvec3(alpha_ * nh.x, alpha_ * nh.y, std::max(nh.z, 0.0)));
        s.l = glm::reflect(-v, h);
    } else {
        const double r = std::sqrt(u1), phi = 2.0 * kPi * u2;
        s.l = dvec3(r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0, 1.0 - u1)));
    }
    s.pdf = pdf(v, s.l);
    return s;
}

}  // namespace facet::reference
