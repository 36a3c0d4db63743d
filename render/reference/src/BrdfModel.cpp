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

// Smith's masking for GGX, G1 = 2 n.v / (n.v + sqrt(a^2 + (1 - a^2) (n.v)^2)).
double smithG1(double a2, double cosV) { return 2.0 * cosV / (cosV + std::sqrt(a2 + (1.0 - a2) * cosV * cosV)); }

// V = G2 / (4 n.l n.v) with the height-correlated G2 = 1 / (1 + Lambda(v) + Lambda(l)),
// Lambda(x) = (sqrt(1 + a^2 tan^2) - 1) / 2, written without the tangent.
double heightCorrelatedV(double a2, double cosV, double cosL) {
    return 0.5 / (cosL * std::sqrt(cosV * cosV * (1.0 - a2) + a2) + cosV * std::sqrt(cosL * cosL * (1.0 - a2) + a2));
}

// A visible normal for view v (Heitz 2018, listing 1): stretch the view, sample the projected hemisphere,
// unstretch.
dvec3 visibleNormal(const dvec3& v, double alpha, double u1, double u2) {
    const dvec3 vh = glm::normalize(dvec3(alpha * v.x, alpha * v.y, v.z));
    const double lensq = vh.x * vh.x + vh.y * vh.y;
    const dvec3 t1 = lensq > 0.0 ? dvec3(-vh.y, vh.x, 0.0) / std::sqrt(lensq) : dvec3(1.0, 0.0, 0.0);
    const dvec3 t2 = glm::cross(vh, t1);
    const double r = std::sqrt(u1), phi = 2.0 * kPi * u2;
    const double p1 = r * std::cos(phi);
    double p2 = r * std::sin(phi);
    const double blend = 0.5 * (1.0 + vh.z);
    p2 = (1.0 - blend) * std::sqrt(std::max(0.0, 1.0 - p1 * p1)) + blend * p2;
    const dvec3 nh = p1 * t1 + p2 * t2 + std::sqrt(std::max(0.0, 1.0 - p1 * p1 - p2 * p2)) * vh;
    return glm::normalize(dvec3(alpha * nh.x, alpha * nh.y, std::max(nh.z, 0.0)));
}

constexpr int kTable = 33;  // mu and roughness samples of the albedo table, at i / (kTable - 1), ends included

struct AlbedoTable {
    double e[kTable][kTable];  // [roughness][mu]
    double average[kTable];
    AlbedoTable() {
        for (int r = 0; r < kTable; ++r) {
            const double roughness = std::max(double(r) / (kTable - 1), 0.045);
            const double alpha = roughness * roughness, a2 = alpha * alpha;
            double avg = 0.0;
            for (int m = 0; m < kTable; ++m) {
                const double mu = std::max(double(m) / (kTable - 1), 1e-3);
                const dvec3 v(std::sqrt(1.0 - mu * mu), 0.0, mu);
                // Stratified visible-normal sampling: with F = 1, f cos / pdf = 4 V n.l n.v / G1(v) per sample,
                // accurate for sharp lobes where a quadrature in angle is not.
                constexpr int kStrata = 48;
                double sum = 0.0;
                for (int i = 0; i < kStrata; ++i)
                    for (int j = 0; j < kStrata; ++j) {
                        const dvec3 l = glm::reflect(-v, visibleNormal(v, alpha, (i + 0.5) / kStrata, (j + 0.5) / kStrata));
                        if (l.z > 0.0) sum += 4.0 * heightCorrelatedV(a2, mu, l.z) * l.z * mu / smithG1(a2, mu);
                    }
                e[r][m] = std::min(sum / double(kStrata * kStrata), 1.0);
            }
            // E_avg = 2 int E(mu) mu dmu by the trapezoid rule on the same samples the lookup interpolates.
            for (int m = 0; m + 1 < kTable; ++m) {
                const double a = double(m) / (kTable - 1), b = double(m + 1) / (kTable - 1);
                avg += 0.5 * (e[r][m] * a + e[r][m + 1] * b) * (b - a);
            }
            average[r] = 2.0 * avg;
        }
    }
};

const AlbedoTable& albedoTable() {
    static const AlbedoTable table;
    return table;
}

// Linear interpolation of a table sampled at i / (kTable - 1).
double lookup(double x, const double* values) {
    const double f = std::clamp(x * (kTable - 1), 0.0, double(kTable - 1));
    const int i = std::min(int(f), kTable - 2);
    return values[i] + (values[i + 1] - values[i]) * (f - i);
}

}  // namespace

double singleScatterAlbedo(double mu, double roughness) {
    const AlbedoTable& t = albedoTable();
    const double f = std::clamp(roughness * (kTable - 1), 0.0, double(kTable - 1));
    const int i = std::min(int(f), kTable - 2);
    const double a = lookup(mu, t.e[i]), b = lookup(mu, t.e[i + 1]);
    return a + (b - a) * (f - i);
}

double singleScatterAverage(double roughness) { return lookup(roughness, albedoTable().average); }

BrdfModel::BrdfModel(const BrdfInputs& in) {
    const double metallic = std::clamp(in.metallic, 0.0, 1.0);
    diffuse_ = in.baseColor * (1.0 - metallic);
    f0_ = glm::mix(dvec3(0.04), in.baseColor, metallic);
    roughness_ = std::clamp(in.roughness, 0.045, 1.0);
    alpha_ = roughness_ * roughness_;
    multiple_ = in.multipleScattering;
    if (multiple_) {
        const double eAvg = singleScatterAverage(roughness_);
        const dvec3 fAvg = f0_ + (dvec3(1.0) - f0_) / 21.0;
        const dvec3 fms = fAvg * fAvg * eAvg / (dvec3(1.0) - fAvg * (1.0 - eAvg));
        fms_ = fms / (kPi * std::max(1.0 - eAvg, 1e-6));
    }
}

dvec3 BrdfModel::multipleScattering(double cosV, double cosL) const {
    if (!multiple_) return dvec3(0.0);
    return fms_ * ((1.0 - singleScatterAlbedo(cosV, roughness_)) * (1.0 - singleScatterAlbedo(cosL, roughness_)));
}

double BrdfModel::ggxD(double cosH) const {
    const double a2 = alpha_ * alpha_;
    const double d = cosH * cosH * (a2 - 1.0) + 1.0;
    return a2 / (kPi * d * d);
}

double BrdfModel::smithG1(double cosV) const { return facet::reference::smithG1(alpha_ * alpha_, cosV); }

double BrdfModel::visibility(double cosV, double cosL) const { return heightCorrelatedV(alpha_ * alpha_, cosV, cosL); }

dvec3 BrdfModel::evaluate(const dvec3& v, const dvec3& l) const {
    if (v.z <= 0.0 || l.z <= 0.0) return dvec3(0.0);
    const dvec3 h = glm::normalize(v + l);
    const dvec3 f = schlick(f0_, std::max(glm::dot(v, h), 0.0));
    const dvec3 specular = f * (ggxD(h.z) * visibility(v.z, l.z));
    return (dvec3(1.0) - f) * diffuse_ / kPi + specular + multipleScattering(v.z, l.z);
}

// The specular lobe's share of the samples: its Fresnel-weighted albedo against the diffuse and
// multiple-scattering lobes', so smooth metals sample almost only specular and rough ones and dark dielectrics
// more by the cosine; never 0 or 1 while both lobes reflect something (every lobe keeps support), but 1 when the
// cosine lobes reflect nothing (a metal without multiple scattering): a mirror then wastes no samples on a lobe of
// zero weight, whose 5% left the other samples weighted 1 / 0.95 and a pixel that drew none of them 5% bright.
double BrdfModel::specularProbability(const dvec3& v) const {
    const dvec3 f = schlick(f0_, v.z);
    const double e = multiple_ ? singleScatterAlbedo(v.z, roughness_) : 1.0;
    const double s = (f.x + f.y + f.z) / 3.0 * e;
    // Cosine sampling serves the diffuse lobe and the multiple-scattering one (about (1 - E) of F_avg's energy).
    const double ms = multiple_ ? (fms_.x + fms_.y + fms_.z) / 3.0 * kPi * (1.0 - e) * (1.0 - singleScatterAverage(roughness_)) : 0.0;
    const double d = (diffuse_.x + diffuse_.y + diffuse_.z) / 3.0 * (1.0 - s) + ms;
    if (!(d > 0.0)) return 1.0;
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
        s.l = glm::reflect(-v, visibleNormal(v, alpha_, u1, u2));
    } else {
        const double r = std::sqrt(u1), phi = 2.0 * kPi * u2;
        s.l = dvec3(r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0, 1.0 - u1)));
    }
    s.pdf = pdf(v, s.l);
    return s;
}

}  // namespace facet::reference
