#pragma once
// Which shadow volumes a frame draws, and how: casters culled against the light's range and against the view
// (a caster whose volume cannot reach the view frustum draws nothing), the z-pass / z-fail choice per volume,
// and the light's scissor rectangle. All conservative: a wrong "maybe" costs fill, a wrong "no" would leak.
#include <array>

#include <facet/core/Math.hpp>
#include <facet/render/RenderWorld.hpp>
#include <facet/render/gl/Gl.hpp>

namespace facet::render::shadows {

struct Sphere {
    vec3 center{0.0f};
    float radius = 0.0f;
};

// The view frustum's side and near planes in render space (inside: dot(n, p) + d >= 0, n unit); the far
// plane is at infinity.
using Frustum = std::array<vec4, 5>;
Frustum viewFrustum(const RenderCamera& camera);
bool sphereInFrustum(const Frustum& f, const Sphere& s);

// The light's range sphere (unbounded lights: radius 0 means infinite).
bool lightReachesView(const Frustum& f, const RenderLight& light);
// The caster can shadow something the light reaches (its bounds meet the light's range).
bool casterInLightRange(const Sphere& caster, const RenderLight& light);
// The caster's shadow volume, clipped to the light's range, may be visible: the region behind the caster
// sphere from the light (`light` homogeneous) lies in the convex hull of the caster sphere and the cone's
// cross-section at the range, or runs to infinity along the cone.
bool volumeMayBeVisible(const Frustum& f, const Sphere& caster, const vec4& light, float range);

// Whether the camera's near-plane rectangle may lie inside the caster's shadow volume, which makes z-pass
// counting wrong there: z-fail (with caps) is then required. Tested against the cone from the light tangent to
// the caster sphere (a cylinder for directional lights), beyond the sphere's near side.
bool nearPlaneMayBeShadowed(const RenderCamera& camera, const Sphere& caster, const vec4& light);

// Pixels the light's range can touch (the projected bounding box of its range sphere); the whole target
// for unbounded and directional lights, or when the sphere reaches the near plane.
gl::ScissorRect lightScissor(const RenderCamera& camera, const RenderLight& light, int width, int height);

}  // namespace facet::render::shadows
