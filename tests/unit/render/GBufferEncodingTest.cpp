// Precision of the G-buffer's normal encoding on the GPU: octahedral.glsl's encode, 16-bit unorm quantisation as
// RG16 targets store it, decode, over a million directions against the exact input direction. The measured
// bound is quoted in docs/architecture.md and docs/testing.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <facet/core/Math.hpp>

#include "ComputeProbe.hpp"
#include "GlTestContext.hpp"

using namespace facet;

namespace {
class GBufferEncodingTest : public test::GlTest {};

// Angle between unit vectors from |a x b| and a . b in double: acos of a dot product near 1 cannot resolve it.
double angleBetween(const vec3& a, const vec3& b) {
    const glm::dvec3 x(a), y(b);
    return std::atan2(glm::length(glm::cross(x, y)), glm::dot(x, y));
}
}  // namespace

TEST_F(GBufferEncodingTest, OctahedralNormalsInRg16LoseUnderFourThousandthsOfADegree) {
    const int n = 1 << 20;
    std::vector<vec4> directions;
    directions.reserve(std::size_t(n) + 6);
    for (int i = 0; i < n; ++i) {  // a spherical Fibonacci set
        const float z = 1.0f - 2.0f * (float(i) + 0.5f) / float(n);
        const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
        const float phi = float(i) * 2.39996323f;
        directions.emplace_back(r * std::cos(phi), r * std::sin(phi), z, 0.0f);
    }
    // The poles and the folded edges (z = 0), where the encoding has its seams.
    for (const vec3& d : {vec3(0, 0, 1), vec3(0, 0, -1), vec3(1, 0, 0), vec3(0, -1, 0), glm::normalize(vec3(1, 1, 0)),
                          glm::normalize(vec3(-1, 1, -1e-4f))})
        directions.emplace_back(d, 0.0f);
    const std::vector<vec4> decoded = test::runComputeProbe("debug/octahedral_probe.comp", directions, 1);
    ASSERT_EQ(decoded.size(), directions.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < directions.size(); ++i) {
        ASSERT_TRUE(std::isfinite(decoded[i].x) && std::isfinite(decoded[i].y) && std::isfinite(decoded[i].z)) << i;
        worst = std::max(worst, angleBetween(vec3(directions[i]), vec3(decoded[i])));
    }
    const double degrees = worst * 180.0 / M_PI;
    std::printf("octahedral RG16 normals on the GPU: worst angular error %.5f degrees over %zu directions\n", degrees,
                directions.size());
    EXPECT_LT(degrees, 0.004);  // measured 0.0037
}
