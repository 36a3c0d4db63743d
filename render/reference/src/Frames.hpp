#pragma once
// Small geometry shared by the reference tracer's parts.
#include <cmath>

#include <glm/glm.hpp>

namespace facet::reference {

inline constexpr double kPi = 3.14159265358979323846;

// An orthonormal frame (t, b, n) around unit n without branches or a singular direction (Duff et al. 2017,
// "Building an Orthonormal Basis, Revisited", listing 3).
inline void orthonormalFrame(const glm::dvec3& n, glm::dvec3& t, glm::dvec3& b) {
    const double sign = std::copysign(1.0, n.z);
    const double a = -1.0 / (sign + n.z), c = n.x * n.y * a;
    t = glm::dvec3(1.0 + sign * n.x * n.x * a, sign * c, -sign * n.x);
    b = glm::dvec3(c, sign + n.y * n.y * a, -n.y);
}

}  // namespace facet::reference
