#pragma once
// The glTF 2.0 metallic-roughness BRDF in double precision for the reference path tracer, written from the
// specification (glTF 2.0, Appendix B) and the papers, not from Facet's GLSL:
//   f = (1 - F) * diffuse / pi + D * V * F,  diffuse = baseColor (1 - metallic),  F0 = mix(0.04, baseColor, metallic)
//   D: GGX / Trowbridge-Reitz, alpha = roughness^2 (Walter et al. 2007, eq. 33)
//   V: height-correlated Smith for GGX, G2 / (4 n.l n.v) (Heitz 2014, "Understanding the Masking-Shadowing
//      Function", eq. 99)
//   F: Schlick 1994
// Multiple scattering between microfacets, which the single-scattering lobe loses (up to 60% at roughness 1),
// is added as Kulla and Conty's energy-compensation lobe (2017, "Revisiting Physically Based Shading at
// Imageworks", slides 16-18): f_ms = (1 - E(mu_o)) (1 - E(mu_i)) / (pi (1 - E_avg)) * F_ms, with the
// single-scattering albedo E (F = 1) integrated here by quadrature, E_avg = 2 int E(mu) mu dmu, and
// F_ms = F_avg^2 E_avg / (1 - F_avg (1 - E_avg)), F_avg = F0 + (1 - F0) / 21 for Schlick's Fresnel. A white
// metal then reflects everything at every roughness. (The real-time renderer compensates with a different
// method, a scale on the single-scattering lobe from its DFG table: the two are independent.)
// Sampling: the GGX distribution of visible normals (Heitz 2018, "Sampling the GGX Distribution of Visible
// Normals", JCGT 7(4)) for the specular lobe, cosine-weighted for the diffuse and multiple-scattering lobes.
// Vectors are in the local shading frame: the normal is +Z.
#include <glm/glm.hpp>

namespace facet::reference {

using glm::dvec3;

struct BrdfInputs {
    dvec3 baseColor{1.0};
    double metallic = 0.0;
    double roughness = 1.0;  // perceptual; clamped to >= 0.045 as the real-time renderer's material model is
    bool multipleScattering = true;  // the Kulla-Conty lobe
};

// The single-scattering specular lobe's directional albedo with F = 1, E(mu) at perceptual roughness r, and its
// cosine-weighted average E_avg, from a table integrated by quadrature once (33 x 33, bilinear).
double singleScatterAlbedo(double mu, double roughness);
double singleScatterAverage(double roughness);

struct BrdfSample {
    dvec3 l{0.0, 0.0, 1.0};  // sampled direction (local), towards the light
    double pdf = 0.0;        // solid-angle density of l under the full mixture (both lobes)
};

class BrdfModel {
public:
    explicit BrdfModel(const BrdfInputs& inputs);
    // f(v, l) (without the cosine); 0 below the horizon of either direction.
    dvec3 evaluate(const dvec3& v, const dvec3& l) const;
    // Density of sample() producing l for view v.
    double pdf(const dvec3& v, const dvec3& l) const;
    // Picks a lobe with u0 and samples it with (u1, u2).
    BrdfSample sample(const dvec3& v, double u0, double u1, double u2) const;
    double alpha() const { return alpha_; }

private:
    double specularProbability(const dvec3& v) const;
    dvec3 multipleScattering(double cosV, double cosL) const;
    double ggxD(double cosH) const;
    double smithG1(double cosV) const;
    double visibility(double cosV, double cosL) const;
    dvec3 diffuse_, f0_;
    double alpha_ = 1.0, roughness_ = 1.0;
    bool multiple_ = true;
    dvec3 fms_{0.0};      // F_ms / (pi (1 - E_avg)): the lobe's colour and normalisation
};

}  // namespace facet::reference
