// The shader BRDF (brdf.glsl, evaluated by a compute shader on the GPU) against the double-precision C++
// reference, over a grid that includes roughness 0 and 1, n.v -> 0, n.l -> 0 and both lobes; and the reference's
// formulas against their definitions (the GGX distribution's normalisation, the height-correlated Smith
// visibility in Heitz's Lambda form, Schlick's Fresnel at its ends), so that a formula wrong in both the GLSL and
// its C++ port does not pass.
#include <gtest/gtest.h>

#include <cmath>

#include <facet/render/BrdfReference.hpp>
#include <facet/render/ShaderLibrary.hpp>
#include <facet/render/gl/Gl.hpp>

#include "ComputeProbe.hpp"
#include "GlTestContext.hpp"

using namespace facet;

namespace {
struct ProbeSample {
    vec4 n, v, l, f0Rough, diffuse;
};
}  // namespace

class BrdfTest : public test::GlTest {};

// Measured worst relative error of the GPU BRDF against the double-precision reference: 8.1e-4 (fp32 GLSL).
constexpr double kGpuBound = 1e-3;

TEST_F(BrdfTest, GpuMatchesReferenceEverywhereIncludingHardCases) {
    const float cosines[] = {0.0f, 1e-5f, 1e-3f, 0.01f, 0.1f, 0.3f, 0.5f, 0.8f, 0.95f, 1.0f};
    const float azimuths[] = {0.0f, 1.2f, kPi};
    const float roughnesses[] = {0.0f, 0.02f, 0.045f, 0.1f, 0.25f, 0.5f, 0.75f, 1.0f};
    const vec3 f0s[] = {vec3(0.04f), vec3(0.95f, 0.64f, 0.54f), vec3(1.0f)};
    std::vector<ProbeSample> samples;
    for (float NoV : cosines)
        for (float NoL : cosines)
            for (float phi : azimuths)
                for (float r : roughnesses)
                    for (const vec3& f0 : f0s) {
                        const float sv = std::sqrt(1.0f - NoV * NoV), sl = std::sqrt(1.0f - NoL * NoL);
                        samples.push_back({vec4(0, 0, 1, 0), vec4(sv, 0, NoV, 0),
                                           vec4(sl * std::cos(phi), sl * std::sin(phi), NoL, 0), vec4(f0, r),
                                           vec4(0.5f, 0.3f, 0.1f, 0)});
                    }
    ASSERT_GT(samples.size(), 500u);

    const std::vector<vec4> results = test::runComputeProbe("debug/brdf_probe.comp", samples, 2);
    ASSERT_EQ(results.size(), samples.size() * 2);

    std::size_t checked = 0;
    double worstRelative = 0.0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const ProbeSample& s = samples[i];
        const auto ref = render::reference::evaluateBrdf(glm::dvec3(vec3(s.n)), glm::dvec3(vec3(s.v)),
                                                         glm::dvec3(vec3(s.l)), s.f0Rough.a,
                                                         glm::dvec3(vec3(s.f0Rough)), glm::dvec3(vec3(s.diffuse)));
        for (int lobe = 0; lobe < 2; ++lobe) {
            const glm::dvec3 expected = lobe == 0 ? ref.diffuse : ref.specular;
            const vec4 got = results[2 * i + std::size_t(lobe)];
            for (int c = 0; c < 3; ++c) {
                ASSERT_TRUE(std::isfinite(got[c])) << "sample " << i << " lobe " << lobe << " is not finite";
                ASSERT_TRUE(std::isfinite(expected[c]));
                ASSERT_GE(got[c], 0.0f);
                const double err = std::abs(double(got[c]) - expected[c]);
                const double tol = kGpuBound * std::abs(expected[c]) + 1e-6;
                worstRelative = std::max(worstRelative, err / (std::abs(expected[c]) + 1e-6));
                ASSERT_LE(err, tol) << "sample " << i << " lobe " << (lobe ? "specular" : "diffuse") << " channel " << c
                                    << ": n.v=" << s.v.z << " n.l=" << s.l.z << " roughness=" << s.f0Rough.a
                                    << " gpu=" << got[c] << " reference=" << expected[c];
                ++checked;
            }
        }
    }
    EXPECT_EQ(checked, samples.size() * 6);
    std::printf("%zu samples, %zu values compared; worst relative error %.3g\n", samples.size(), checked, worstRelative);
    RecordProperty("worst_relative_error", std::to_string(worstRelative));
}

TEST(BrdfReferenceTest, WhiteFurnaceSpecularNeverCreatesEnergy) {
    // With f0 = 1 the specular lobe's directional albedo, the integral of f * cos over the hemisphere, must stay
    // <= 1 (single scattering loses energy at high roughness, never gains). Estimated by importance-sampling the
    // GGX half vector (Walter et al. 2007, eq. 35-39) on a Hammersley set, where f cos / pdf = 4 V NoL VoH / NoH.
    const int kSamples = 1 << 16;
    for (double roughness : {0.0, 0.1, 0.3, 0.6, 1.0}) {
        const double r = std::max(roughness, render::reference::kMinPerceptualRoughness), alpha = r * r;
        for (double NoV : {0.05, 0.5, 1.0}) {
            const glm::dvec3 n(0, 0, 1), v(std::sqrt(1 - NoV * NoV), 0, NoV);
            double sum = 0.0;
            for (int i = 0; i < kSamples; ++i) {
                const double u1 = (i + 0.5) / kSamples;
                std::uint32_t bits = std::uint32_t(i);  // radical inverse base 2
                bits = (bits << 16u) | (bits >> 16u);
                bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
                bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
                bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
                bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
                const double u2 = double(bits) * 2.3283064365386963e-10;
                const double cosH = std::sqrt((1 - u1) / (1 + (alpha * alpha - 1) * u1)), sinH = std::sqrt(1 - cosH * cosH);
                const glm::dvec3 h(sinH * std::cos(2 * M_PI * u2), sinH * std::sin(2 * M_PI * u2), cosH);
                const double VoH = glm::dot(v, h);
                const glm::dvec3 l = 2 * VoH * h - v;
                if (l.z <= 0 || VoH <= 0) continue;
                const auto f = render::reference::evaluateBrdf(n, v, l, roughness, glm::dvec3(1.0), glm::dvec3(0.0));
                const double pdf = render::reference::distributionGgx(cosH, alpha) * cosH / (4 * VoH);
                sum += f.specular.x * l.z / pdf;
            }
            sum /= kSamples;
            EXPECT_LE(sum, 1.0 + 1e-3) << "roughness " << roughness << " n.v " << NoV;
            EXPECT_TRUE(std::isfinite(sum));
            if (roughness <= 0.3 && NoV >= 0.5) {
                EXPECT_GT(sum, 0.95) << "smooth surfaces reflect nearly everything; roughness " << roughness;
            }
        }
    }
}

TEST(BrdfReferenceTest, FormulasMatchTheirDefinitions) {
    using namespace render::reference;
    // GGX: the projected microfacet area integrates to 1 over the hemisphere, integral of D(h) cos dw_h = 1
    // (Walter et al. 2007, eq. 4). Midpoint rule in theta with cells crowded towards the peak by theta = s^3 pi/2.
    for (double alpha : {0.002, 0.05, 0.3, 1.0}) {
        const int n = 200000;
        double sum = 0.0;
        for (int i = 0; i < n; ++i) {
            const double s = (i + 0.5) / n, theta = s * s * s * M_PI / 2, dTheta = 3 * s * s * M_PI / 2 / n;
            sum += distributionGgx(std::cos(theta), alpha) * std::cos(theta) * std::sin(theta) * 2 * M_PI * dTheta;
        }
        EXPECT_NEAR(sum, 1.0, 1e-4) << "alpha " << alpha;
    }
    // Height-correlated Smith: V = G2 / (4 n.l n.v), G2 = 1 / (1 + Lambda(v) + Lambda(l)),
    // Lambda(mu) = (sqrt(1 + alpha^2 tan^2) - 1) / 2 (Heitz 2014, eq. 72 and 99).
    auto lambda = [](double mu, double alpha) { return 0.5 * (std::sqrt(1.0 + alpha * alpha * (1.0 - mu * mu) / (mu * mu)) - 1.0); };
    double worstV = 0.0;
    for (double alpha : {0.002, 0.1, 0.5, 1.0})
        for (double NoV : {0.01, 0.2, 0.7, 1.0})
            for (double NoL : {0.01, 0.3, 0.9, 1.0}) {
                const double g2 = 1.0 / (1.0 + lambda(NoV, alpha) + lambda(NoL, alpha));
                const double want = g2 / (4.0 * NoL * NoV);
                const double rel = std::abs(visibilitySmithGgxCorrelated(NoV, NoL, alpha) - want) / want;
                worstV = std::max(worstV, rel);
                EXPECT_LT(rel, 1e-12) << "alpha " << alpha << " n.v " << NoV << " n.l " << NoL;
            }
    // Schlick: F(1) = f0 at normal incidence, F(0) = 1 at grazing, for any f0.
    EXPECT_EQ(fresnelSchlick(glm::dvec3(0.04, 0.5, 1.0), 1.0), glm::dvec3(0.04, 0.5, 1.0));
    EXPECT_EQ(fresnelSchlick(glm::dvec3(0.04, 0.5, 1.0), 0.0), glm::dvec3(1.0));
    // Lambert: the diffuse lobe at normal incidence (F = f0) is (1 - f0) albedo / pi.
    const auto lobes = evaluateBrdf({0, 0, 1}, {0, 0, 1}, {0, 0, 1}, 0.5, glm::dvec3(0.04), glm::dvec3(0.8));
    EXPECT_NEAR(lobes.diffuse.x, 0.96 * 0.8 / M_PI, 1e-15);
    std::printf("Smith visibility against Heitz's Lambda form: worst relative difference %.1e\n", worstV);
}
