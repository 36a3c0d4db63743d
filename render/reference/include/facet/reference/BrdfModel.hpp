#pragma once
// The glTF 2.0 metallic-roughness BRDF in double precision for the reference path tracer, written from the
// specification (glTF 2.0, Appendix B) and the papers, not from Facet's GLSL:
//   f = (1 - F) * diffuse / pi + D * V * F,  diffuse = baseColor (1 - metallic),  F0 = mix(0.04, baseColor, metallic)
//   D: GGX / Trowbridge-Reitz, alpha = roughness^2 (Walter et al. 2007, eq. 33)
//   V: height-correlated Smith for GGX, G2 / (4 n.l n.v) (Heitz 2014, "Understanding the Masking-Shadowing
//      Function", eq. 99)
//   F: Schlick 1994
// Sampling: the GGX distribution of visible normals (Heitz 2018, "Sampling the GGX Distribution of Visible
// Normals", JCGT 7(4)) for the specular lobe, cosine-weighted for the diffuse lobe.
// Vectors are in the local shading frame: the normal is +Z.
#include <glm/glm.hpp>

namespace facet::reference {

using glm::dvec3;

struct BrdfInputs {
    dvec3 baseColor{1.0};
    double metallic = 0.0;
    double roughness = 1.0;  // perceptual; clamped to >= 0.045 as the real-time renderer's material model is
};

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
    double ggxD(double cosH) const;
    double smithG1(double cosV) const;
    double visibility(double cosV, double cosL) const;
    dvec3 diffuse_, f0_;
    double alpha_ = 1.0;
};

}  // namespace facet::reference
