// Tone curves in double precision (see tonemap.glsl). Matrices are written column by column, like the GLSL.
#include <algorithm>
#include <cmath>

#include <facet/render/TonemapReference.hpp>

namespace facet::render::reference {
namespace {
glm::dvec3 saturate(const glm::dvec3& v) { return glm::clamp(v, 0.0, 1.0); }
}  // namespace

glm::dvec3 tonemapAcesFitted(const glm::dvec3& color) {
    const glm::dmat3 input(0.59719, 0.07600, 0.02840, 0.35458, 0.90834, 0.13383, 0.04823, 0.01566, 0.83777);
    const glm::dmat3 output(1.60475, -0.10208, -0.00327, -0.53108, 1.10813, -0.07276, -0.07367, -0.00605, 1.07602);
    const glm::dvec3 v = input * color;
    const glm::dvec3 a = v * (v + 0.0245786) - 0.000090537;
    const glm::dvec3 b = v * (0.983729 * v + 0.4329510) + 0.238081;
    return saturate(output * (a / b));
}

glm::dvec3 tonemapPbrNeutral(const glm::dvec3& in) {
    const double startCompression = 0.8 - 0.04, desaturation = 0.15;
    glm::dvec3 color = in;
    const double x = std::min({color.r, color.g, color.b});
    const double offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
    color -= offset;
    const double peak = std::max({color.r, color.g, color.b});
    if (peak < startCompression) return saturate(color);
    const double d = 1.0 - startCompression;
    const double newPeak = 1.0 - d * d / (peak + d - startCompression);
    color *= newPeak / peak;
    const double g = 1.0 - 1.0 / (desaturation * (peak - newPeak) + 1.0);
    return saturate(glm::mix(color, glm::dvec3(newPeak), g));
}

glm::dvec3 tonemapAgx(const glm::dvec3& color) {
    const glm::dmat3 inset(0.842479062253094, 0.0423282422610123, 0.0423756549057051, 0.0784335999999992,
                           0.878468636469772, 0.0784336, 0.0792237451477643, 0.0791661274605434, 0.879142973793104);
    const glm::dmat3 outset(1.19687900512017, -0.0528968517574562, -0.0529716355144438, -0.0980208811401368,
                            1.15190312990417, -0.0980434501171241, -0.0990297440797205, -0.0989611768448433,
                            1.15107367264116);
    const double minEv = -12.47393, maxEv = 4.026069;
    glm::dvec3 v = inset * glm::max(color, glm::dvec3(0.0));
    for (int i = 0; i < 3; ++i) {
        const double e = std::clamp(std::log2(std::max(v[i], 1e-10)), minEv, maxEv);
        const double t = (e - minEv) / (maxEv - minEv);
        const double t2 = t * t, t4 = t2 * t2;
        v[i] = 15.5 * t4 * t2 - 40.14 * t4 * t + 31.96 * t4 - 6.868 * t2 * t + 0.4298 * t2 + 0.1191 * t - 0.00232;
    }
    v = outset * v;
    for (int i = 0; i < 3; ++i) v[i] = std::pow(std::max(v[i], 0.0), 2.2);
    return saturate(v);
}

}  // namespace facet::render::reference
