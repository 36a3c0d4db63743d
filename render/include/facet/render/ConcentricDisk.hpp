#pragma once
// Shirley and Chiu 1997, "A low distortion map between disk and square": (u1, u2) in [0, 1]^2 onto the unit
// disk, uniform in area and continuous, so a stratified square stays stratified on the disk. The reference
// tracer's thin lens and the renderer's lens accumulation both sample apertures with it.
#include <cmath>

#include <glm/glm.hpp>

namespace facet::render {

inline glm::dvec2 concentricDisk(double u1, double u2) {
    constexpr double kQuarterPi = 0.78539816339744830962;
    const double a = 2.0 * u1 - 1.0, b = 2.0 * u2 - 1.0;
    if (a == 0.0 && b == 0.0) return glm::dvec2(0.0);
    double r, phi;
    if (std::abs(a) > std::abs(b)) {
        r = a;
        phi = kQuarterPi * (b / a);
    } else {
        r = b;
        phi = 2.0 * kQuarterPi - kQuarterPi * (a / b);
    }
    return glm::dvec2(r * std::cos(phi), r * std::sin(phi));
}

}  // namespace facet::render
