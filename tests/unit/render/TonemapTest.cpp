// The three tone curves on the GPU against the double-precision reference, and the properties that make each
// one usable: black stays black, monotonic in exposure, bounded, and PBR Neutral's identity below its shoulder.
#include <gtest/gtest.h>

#include <cmath>

#include <facet/render/ShaderLibrary.hpp>
#include <facet/render/TonemapReference.hpp>
#include <facet/render/gl/Gl.hpp>

#include "ComputeProbe.hpp"
#include "GlTestContext.hpp"

using namespace facet;

namespace {
class TonemapTest : public test::GlTest {};

using Curve = glm::dvec3 (*)(const glm::dvec3&);
constexpr Curve kCurves[] = {render::reference::tonemapAcesFitted, render::reference::tonemapPbrNeutral,
                             render::reference::tonemapAgx};
constexpr const char* kNames[] = {"ACES fitted", "PBR Neutral", "AgX"};
}  // namespace

TEST_F(TonemapTest, GpuCurvesMatchTheReference) {
    std::vector<vec4> inputs;
    for (int i = -40; i <= 40; ++i) inputs.emplace_back(vec3(std::pow(2.0f, float(i) * 0.4f)), 0.0f);  // 2^-16 .. 2^16 grey
    for (float s : {0.01f, 0.18f, 1.0f, 4.0f, 100.0f})
        for (const vec3& c : {vec3(1, 0, 0), vec3(0, 1, 0), vec3(0, 0, 1), vec3(1, 0.5f, 0.1f), vec3(0.05f, 0.2f, 0.9f)})
            inputs.emplace_back(c * s, 0.0f);
    inputs.emplace_back(vec3(0.0f), 0.0f);
    inputs.emplace_back(vec3(64512.0f), 0.0f);  // the pre-exposed clamp

    const std::vector<vec4> results = test::runComputeProbe("debug/tonemap_probe.comp", inputs, 3);
    ASSERT_EQ(results.size(), inputs.size() * 3);

    double worst = 0.0;
    for (std::size_t i = 0; i < inputs.size(); ++i)
        for (std::size_t curve = 0; curve < 3; ++curve) {
            const glm::dvec3 want = kCurves[curve](glm::dvec3(vec3(inputs[i])));
            const vec4 got = results[3 * i + curve];
            for (int c = 0; c < 3; ++c) {
                ASSERT_TRUE(std::isfinite(got[c]));
                ASSERT_GE(got[c], 0.0f);
                ASSERT_LE(got[c], 1.0f);
                worst = std::max(worst, std::abs(double(got[c]) - want[c]));
                // Measured 8.3e-6: fp32 GLSL against double.
                ASSERT_NEAR(got[c], want[c], 1.5e-5) << kNames[curve] << " input " << i << " channel " << c;
            }
        }
    std::printf("tone curves, GPU vs reference over %zu inputs: worst absolute error %.2e\n", inputs.size(), worst);
}

TEST(TonemapReferenceTest, CurvesAreMonotonicBoundedAndKeepBlack) {
    for (std::size_t curve = 0; curve < 3; ++curve) {
        SCOPED_TRACE(kNames[curve]);
        EXPECT_LT(kCurves[curve](glm::dvec3(0.0)).g, 1e-3) << "black stays (near) black";
        double previous = -1.0;
        for (int i = -80; i <= 80; ++i) {
            const double y = kCurves[curve](glm::dvec3(std::pow(2.0, i * 0.2))).g;
            EXPECT_GE(y, previous - 1e-9) << "monotonic at 2^" << i * 0.2;
            EXPECT_LE(y, 1.0);
            previous = y;
        }
        EXPECT_GT(kCurves[curve](glm::dvec3(1e4)).g, 0.97) << "very bright reaches white";
    }
    // PBR Neutral reproduces colours below its shoulder up to the fixed toe offset of 0.04.
    const glm::dvec3 base(0.5, 0.3, 0.2);
    const glm::dvec3 mapped = render::reference::tonemapPbrNeutral(base);
    EXPECT_NEAR(mapped.r, 0.46, 1e-12);
    EXPECT_NEAR(mapped.g, 0.26, 1e-12);
    EXPECT_NEAR(mapped.b, 0.16, 1e-12);
    // Very bright saturated colours roll off towards white under every curve (no channel stuck at 0).
    for (std::size_t curve = 0; curve < 3; ++curve) EXPECT_GT(kCurves[curve](glm::dvec3(1000.0, 1.0, 1.0)).g, 0.3) << kNames[curve];
}
