// Render-world helpers: draw list bookkeeping, exposure, projection, light packing.
#include <algorithm>
#include <cmath>

#include <facet/render/RenderWorld.hpp>

namespace facet::render {

void DrawList::clear() {
    model.clear();
    normalMatrix.clear();
    mirrored.clear();
    mesh.clear();
    material.clear();
    castsShadows.clear();
    entity.clear();
}

mat3 normalMatrixOf(const mat4& model) {
    // The cofactor matrix, det(M) * M^-T, transforms normals like the inverse transpose but stays finite for
    // singular M (a zero scale on one axis still leaves the other two): columns are the cross products of
    // pairs of M's columns. Multiplying by sign(det) keeps normals outward under mirroring; the shader
    // normalises, so the magnitude does not matter.
    const vec3 c0(model[0]), c1(model[1]), c2(model[2]);
    mat3 cofactor(glm::cross(c1, c2), glm::cross(c2, c0), glm::cross(c0, c1));
    return glm::dot(c0, glm::cross(c1, c2)) < 0.0f ? -cofactor : cofactor;
}

void DrawList::push(const mat4& m, MeshHandle h, std::uint32_t materialIndex, bool casts, std::uint64_t drawnEntity) {
    castsShadows.push_back(casts ? 1 : 0);
    entity.push_back(drawnEntity);
    model.push_back(m);
    normalMatrix.push_back(normalMatrixOf(m));
    mirrored.push_back(glm::determinant(mat3(m)) < 0.0f);
    mesh.push_back(h);
    material.push_back(materialIndex);
}

float focalLength(float sensorHeight, float verticalFov) { return 0.5f * sensorHeight / std::tan(0.5f * verticalFov); }

CircleOfConfusion CircleOfConfusion::of(const RenderCamera& camera, int height) {
    // projection[1][1] = 1 / tan(fov / 2) for the reversed-Z perspective.
    CircleOfConfusion c;
    c.scale = camera.lensRadius * camera.projection[1][1] * 0.5f * float(height);
    c.inverseFocus = 1.0f / std::max(camera.focusDistance, 1e-6f);
    return c;
}

float ev100FromCamera(float aperture, float shutterSeconds, float iso) {
    return std::log2((aperture * aperture) / shutterSeconds * 100.0f / iso);
}

float exposureFromEv100(float ev100) { return 1.0f / (1.2f * std::exp2(ev100)); }

mat4 reversedZInfinitePerspective(float verticalFov, float aspect, float nearPlane) {
    const float f = 1.0f / std::tan(verticalFov * 0.5f);
    mat4 p(0.0f);
    p[0][0] = f / aspect;
    p[1][1] = f;
    p[2][3] = -1.0f;      // w_clip = -z_view
    p[3][2] = nearPlane;  // z_clip = near
    return p;
}

RenderLight makeLight(const LightParams& p) {
    RenderLight l;
    l.kind = p.kind;
    l.position = p.position;
    l.range = p.range;
    l.direction = glm::normalize(p.direction);
    l.radiance = glm::min(p.color * p.intensity, vec3(1e30f));  // finite even for absurd inputs
    // KHR_lights_punctual's recommended smooth cone: scale/offset so that cos(outer) -> 0 and cos(inner) -> 1.
    const float cosOuter = std::cos(p.outerCone);
    const float cosInner = std::cos(std::min(p.innerCone, p.outerCone));
    l.coneScale = 1.0f / std::max(0.001f, cosInner - cosOuter);
    l.coneOffset = -cosOuter * l.coneScale;
    l.constantLinearQuadratic = p.constantLinearQuadratic;
    l.attenuation = p.attenuation;
    return l;
}

GpuLight packLight(const RenderLight& l, std::uint32_t shadowSlot) {
    GpuLight g;
    g.positionRange = vec4(l.position, l.range);
    g.directionType = vec4(l.direction, float(static_cast<int>(l.kind)));
    g.colorIntensity = vec4(l.radiance, float(shadowSlot));
    g.spotFalloff = vec4(l.coneScale, l.coneOffset, float(l.constantLinearQuadratic ? gpu::FalloffClq : gpu::FalloffInverseSquare), 0.0f);
    g.attenuation = vec4(l.attenuation, 0.0f);
    return g;
}

}  // namespace facet::render
