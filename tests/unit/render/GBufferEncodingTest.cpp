// Precision of the G-buffer's normal encoding: octahedral (include/octahedral.glsl, mirrored here) quantised to
// RG16 unorm, over a dense set of directions. The measured bound is quoted in docs/architecture.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <facet/core/Math.hpp>

using namespace facet;

namespace {
vec2 signNotZero(vec2 v) { return {v.x >= 0.0f ? 1.0f : -1.0f, v.y >= 0.0f ? 1.0f : -1.0f}; }
vec2 octEncode(vec3 n) {
    vec2 p = vec2(n.x, n.y) / (std::abs(n.x) + std::abs(n.y) + std::abs(n.z));
    if (n.z < 0.0f) p = (1.0f - glm::abs(vec2(p.y, p.x))) * signNotZero(p);
    return p * 0.5f + 0.5f;
}
vec3 octDecode(vec2 e) {
    const vec2 p = e * 2.0f - 1.0f;
    vec3 n(p, 1.0f - std::abs(p.x) - std::abs(p.y));
    if (n.z < 0.0f) {
        const vec2 folded = (1.0f - glm::abs(vec2(n.y, n.x))) * signNotZero(vec2(n.x, n.y));
        n.x = folded.x;
        n.y = folded.y;
    }
    return glm::normalize(n);
}
float quantise16(float v) { return std::round(std::clamp(v, 0.0f, 1.0f) * 65535.0f) / 65535.0f; }
}  // namespace

TEST(GBufferEncodingTest, OctahedralNormalsInRg16LoseUnderOneHundredthOfADegree) {
    const int n = 1 << 20;
    double worst = 0.0;
    for (int i = 0; i < n; ++i) {
        const float z = 1.0f - 2.0f * (float(i) + 0.5f) / float(n);
        const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
        const float phi = float(i) * 2.39996323f;
        const vec3 d(r * std::cos(phi), r * std::sin(phi), z);
        const vec2 e = octEncode(d);
        const vec3 back = octDecode(vec2(quantise16(e.x), quantise16(e.y)));
        // The angle from |a x b| and a . b in double: acos of a dot product near 1 cannot resolve it in float.
        const glm::dvec3 a(d), b(back);
        worst = std::max(worst, std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)));
    }
    std::printf("octahedral RG16 normals: worst angular error %.5f degrees over %d directions\n", worst * 180.0 / M_PI, n);
    EXPECT_LT(worst * 180.0 / M_PI, 0.01);
    // The poles and the folded edges (z = 0) stay exact enough too.
    for (const vec3& d : {vec3(0, 0, 1), vec3(0, 0, -1), vec3(1, 0, 0), vec3(0, -1, 0), glm::normalize(vec3(1, 1, 0))})
        EXPECT_GT(glm::dot(octDecode(octEncode(d)), d), 0.999999f);
}
