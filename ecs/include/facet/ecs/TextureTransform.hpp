#pragma once
// Where a material samples one of its textures: which UV set, and the KHR_texture_transform affine map applied to
// it. The map is translation * rotation * scale (KHR_texture_transform README, "Overview"):
//   uv' = offset + R(rotation) * (scale * uv),   R = [cos sin; -sin cos]
// The README's GLSL literal for R is ambiguous (it reads as this matrix row by row, its transpose column by
// column); this orientation is the one Khronos' TextureTransformTest sample model marks correct (green marker),
// checked by rendering it.
#include <cmath>

#include <facet/core/Math.hpp>

namespace facet::ecs {

struct TextureTransform {
    vec2 offset{0.0f};
    float rotation = 0.0f;  // radians
    vec2 scale{1.0f};
    int texCoord = 0;  // 0: TEXCOORD_0, 1: TEXCOORD_1

    // The 2x3 matrix as two rows (a, b, tx) and (c, d, ty): uv' = (dot(row0.xy, uv) + row0.z, dot(row1.xy, uv) + row1.z).
    void rows(vec3& row0, vec3& row1) const {
        const float c = std::cos(rotation), s = std::sin(rotation);
        row0 = vec3(c * scale.x, s * scale.y, offset.x);
        row1 = vec3(-s * scale.x, c * scale.y, offset.y);
    }
    bool isDefault() const { return *this == TextureTransform{}; }
    friend bool operator==(const TextureTransform&, const TextureTransform&) = default;
};

}  // namespace facet::ecs
