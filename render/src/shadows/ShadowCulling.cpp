#include <algorithm>
#include <cmath>

#include <facet/render/internal/shadows/ShadowCulling.hpp>

namespace facet::render::shadows {
namespace {

bool isDirectional(const RenderLight& l) {
    return l.kind == LightKind::Directional;
}
float planeDistance(const vec4& plane, const vec3& p) { return glm::dot(vec3(plane), p) + plane.w; }

}  // namespace

Frustum viewFrustum(const RenderCamera& camera) {
    const mat4 m = camera.projection * camera.view;
    auto row = [&](int i) { return vec4(m[0][i], m[1][i], m[2][i], m[3][i]); };
    // Gribb and Hartmann 2001; clip space is [-w, w] in x and y and [0, w] in z, reversed so that z = w at
    // the near plane (the far plane z = 0 is at infinity and has no plane).
    Frustum f{row(3) + row(0), row(3) - row(0), row(3) + row(1), row(3) - row(1), row(3) - row(2)};
    for (vec4& p : f) p /= glm::length(vec3(p));
    return f;
}

bool sphereInFrustum(const Frustum& f, const Sphere& s) {
    for (const vec4& p : f)
        if (planeDistance(p, s.center) < -s.radius) return false;
    return true;
}

bool lightReachesView(const Frustum& f, const RenderLight& light) {
    if (isDirectional(light) || light.range <= 0.0f) return true;
    return sphereInFrustum(f, {light.position, light.range});
}

bool casterInLightRange(const Sphere& caster, const RenderLight& light) {
    if (isDirectional(light) || light.range <= 0.0f) return true;
    return glm::distance(caster.center, light.position) <= caster.radius + light.range;
}

bool volumeMayBeVisible(const Frustum& f, const Sphere& s, const vec4& light, float range) {
    if (light.w == 0.0f) {
        const vec3 u = glm::normalize(-vec3(light));  // the direction the light travels
        for (const vec4& p : f)
            if (planeDistance(p, s.center) < -s.radius && glm::dot(vec3(p), u) <= 0.0f) return false;
        return true;
    }
    const vec3 L(light);
    const vec3 v = s.center - L;
    const float D = glm::length(v);
    if (D <= s.radius) return range > 0.0f ? sphereInFrustum(f, {L, range}) : true;  // the light is inside the bounds
    const vec3 u = v / D;
    const float sinTheta = s.radius / D;
    const float tanTheta = s.radius / std::sqrt(std::max(D * D - s.radius * s.radius, 1e-30f));
    const Sphere far{L + u * range, range * tanTheta};
    for (const vec4& p : f) {
        if (planeDistance(p, s.center) >= -s.radius) continue;
        if (range > 0.0f ? planeDistance(p, far.center) < -far.radius : glm::dot(vec3(p), u) <= -sinTheta) return false;
    }
    return true;
}

bool nearPlaneMayBeShadowed(const RenderCamera& camera, const Sphere& s, const vec4& light) {
    // A sphere about the camera through the near rectangle's corners holds the whole rectangle.
    const float tx = 1.0f / camera.projection[0][0], ty = 1.0f / camera.projection[1][1];
    const float rq = camera.nearPlane * std::sqrt(1.0f + tx * tx + ty * ty) * 1.01f;
    const vec3 Q = camera.position;
    if (glm::distance(Q, s.center) <= s.radius + rq) return true;
    if (light.w == 0.0f) {
        const vec3 u = glm::normalize(-vec3(light));
        const vec3 w = Q - s.center;
        const float axial = glm::dot(w, u);
        if (axial + rq < 0.0f) return false;  // up-light of the caster's widest section: never shadowed
        return glm::length(w - axial * u) <= s.radius + rq;
    }
    const vec3 L(light);
    const float D = glm::distance(s.center, L);
    if (D <= s.radius) return true;
    const vec3 u = (s.center - L) / D;
    const vec3 w = Q - L;
    const float dw = glm::length(w);
    if (dw <= rq) return false;  // at the light: in front of the caster, which the sphere test above excluded
    // Shadowed points outside the caster sphere lie beyond the plane of the cone's tangent circle.
    if (glm::dot(w, u) + rq < (D * D - s.radius * s.radius) / D) return false;
    const float phi = std::acos(std::clamp(glm::dot(w, u) / dw, -1.0f, 1.0f));
    return phi <= std::asin(s.radius / D) + std::asin(std::min(1.0f, rq / dw));
}

gl::ScissorRect lightScissor(const RenderCamera& camera, const RenderLight& light, int width, int height) {
    const gl::ScissorRect full{0, 0, width, height};
    const float R = light.range;
    if (isDirectional(light) || R <= 0.0f) return full;
    const vec3 c = vec3(camera.view * vec4(light.position, 1.0f));
    if (c.z + R > -camera.nearPlane) return full;  // reaches the near plane or behind the camera
    vec2 lo(1e30f), hi(-1e30f);
    for (int i = 0; i < 8; ++i) {
        const vec3 corner = c + vec3(i & 1 ? R : -R, i & 2 ? R : -R, i & 4 ? R : -R);
        const vec4 clip = camera.projection * vec4(corner, 1.0f);
        const vec2 ndc = vec2(clip) / clip.w;
        lo = glm::min(lo, ndc);
        hi = glm::max(hi, ndc);
    }
    const int x0 = std::clamp(int(std::floor((lo.x * 0.5f + 0.5f) * float(width))), 0, width);
    const int x1 = std::clamp(int(std::ceil((hi.x * 0.5f + 0.5f) * float(width))), 0, width);
    const int y0 = std::clamp(int(std::floor((lo.y * 0.5f + 0.5f) * float(height))), 0, height);
    const int y1 = std::clamp(int(std::ceil((hi.y * 0.5f + 0.5f) * float(height))), 0, height);
    return {x0, y0, x1 - x0, y1 - y0};
}

}  // namespace facet::render::shadows
