#pragma once
// Math vocabulary: GLM types. Conventions everywhere in Facet (as glTF): right-handed, +Y up, -Z forward,
// metres, radians, quaternions as (w, x, y, z) in glm::quat.
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace facet {
using glm::mat3;
using glm::mat4;
using glm::quat;
using glm::uvec2;
using glm::vec2;
using glm::vec3;
using glm::vec4;

inline constexpr float kPi = 3.14159265358979323846f;

// True when every component is finite (no NaN, no Inf).
bool isFinite(const vec3& v);
bool isFinite(const vec4& v);
bool isFinite(const quat& q);
bool isFinite(const mat4& m);
}  // namespace facet
