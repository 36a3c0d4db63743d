#include <algorithm>
#include <cmath>
#include <limits>

#include "TraceScene.hpp"

namespace facet::reference {

TraceScene::TraceScene(const render::RenderWorld& world, const content::AssetCache& assets) : sdf_(world.sdf), sdfRootEntities_(world.sdf.rootEntities) {
    device_ = rtcNewDevice(nullptr);
    scene_ = rtcNewScene(device_);
    casters_ = rtcNewScene(device_);
    const render::DrawList& draws = world.draws;
    geometries_.reserve(draws.size());
    for (std::size_t i = 0; i < draws.size(); ++i) {
        const content::MeshAsset* mesh = assets.mesh(draws.mesh[i]);
        if (!mesh || mesh->data.indices.empty()) continue;
        const content::MeshData& m = mesh->data;
        Geometry g;
        g.material = &world.materials[draws.material[i]];
        g.mirrored = draws.mirrored[i] != 0;
        g.entity = i < draws.entity.size() ? draws.entity[i] : 0;
        g.positions.resize(m.positions.size() * 3 + 1, 0.0f);
        for (std::size_t v = 0; v < m.positions.size(); ++v) {
            const glm::vec4 p = draws.model[i] * glm::vec4(m.positions[v], 1.0f);
            g.positions[3 * v] = p.x;
            g.positions[3 * v + 1] = p.y;
            g.positions[3 * v + 2] = p.z;
        }
        if (m.normals.size() == m.positions.size()) {
            g.normals.resize(m.normals.size());
            for (std::size_t v = 0; v < m.normals.size(); ++v) {
                const glm::vec3 n = draws.normalMatrix[i] * m.normals[v];
                const float len = glm::length(n);
                g.normals[v] = len > 0.0f ? n / len : glm::vec3(0.0f);
            }
        }
        if (m.tangents.size() == m.positions.size()) {
            g.tangents.resize(m.tangents.size());
            const glm::mat3 linear(draws.model[i]);
            const float sign = draws.mirrored[i] ? -1.0f : 1.0f;  // a mirrored transform flips the bitangent
            for (std::size_t v = 0; v < m.tangents.size(); ++v)
                g.tangents[v] = glm::vec4(linear * glm::vec3(m.tangents[v]), m.tangents[v].w * sign);
        }
        g.uvs = m.uvs;
        g.uvs1 = m.uvs1;
        g.indices = m.indices;
        triangles_ += m.indices.size() / 3;
        geometries_.push_back(std::move(g));
        const unsigned id = unsigned(geometries_.size() - 1);
        attach(scene_, geometries_.back(), id);
        const bool casts = (i >= draws.castsShadows.size() || draws.castsShadows[i]) &&
                           geometries_.back().material->alphaMode == render::RenderAlphaMode::Opaque;
        if (casts) attach(casters_, geometries_.back(), id);
    }
    rtcCommitScene(scene_);
    rtcCommitScene(casters_);
}

TraceScene::~TraceScene() {
    rtcReleaseScene(casters_);
    rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
}

void TraceScene::attach(RTCScene scene, const Geometry& g, unsigned id) const {
    RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, g.positions.data(), 0, 3 * sizeof(float),
                               (g.positions.size() - 1) / 3);
    rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, g.indices.data(), 0, 3 * sizeof(std::uint32_t),
                               g.indices.size() / 3);
    rtcCommitGeometry(geometry);
    rtcAttachGeometryByID(scene, geometry, id);
    rtcReleaseGeometry(geometry);
}

namespace {

RTCRay rayOf(const dvec3& origin, const dvec3& direction, double maxDistance) {
    RTCRay ray{};
    ray.org_x = float(origin.x);
    ray.org_y = float(origin.y);
    ray.org_z = float(origin.z);
    ray.dir_x = float(direction.x);
    ray.dir_y = float(direction.y);
    ray.dir_z = float(direction.z);
    ray.tnear = 0.0f;
    ray.tfar = float(std::min(maxDistance, double(std::numeric_limits<float>::max())));
    ray.mask = ~0u;
    return ray;
}

}  // namespace

bool TraceScene::intersect(const dvec3& origin, const dvec3& direction, double maxDistance, SurfaceHit& hit) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rh{};
    rh.ray = rayOf(origin, direction, maxDistance);
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene_, &context, &rh);
    const bool meshHit = rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
    SdfSurface s;
    if (!sdf_.empty() && sdf_.intersect(origin, direction, meshHit ? double(rh.ray.tfar) : maxDistance, s)) {
        hit.distance = s.distance;
        hit.position = s.position;
        hit.geometricNormal = hit.shadingNormal = s.normal;
        hit.shadingPoint = s.position;
        hit.frontFace = s.frontFace;
        hit.extent = 1e-4;  // offsets of 1e-7 m and up off a surface found to 1e-7 of its distance from the camera
        hit.material = nullptr;
        hit.sdfMaterial = render::RenderMaterial{};
        hit.sdfMaterial.baseColor = glm::vec4(glm::vec3(s.baseColor), float(s.alpha));
        hit.sdfMaterial.emissive = glm::vec3(s.emissive);
        hit.sdfMaterial.metallic = float(s.metallic);
        hit.sdfMaterial.roughness = float(s.roughness);
        hit.sdfMaterial.doubleSided = true;  // a camera inside a solid sees its inside, as the SDF march shows it
        hit.uv = hit.uv1 = dvec2(0.0);
        hit.tangent = glm::dvec4(0.0);
        hit.entity = s.root < sdfRootEntities_.size() ? sdfRootEntities_[s.root] : 0;
        return true;
    }
    if (!meshHit) return false;
    const Geometry& g = geometries_[rh.hit.geomID];
    const std::uint32_t* tri = &g.indices[3 * std::size_t(rh.hit.primID)];
    auto position = [&](std::uint32_t v) { return dvec3(g.positions[3 * v], g.positions[3 * v + 1], g.positions[3 * v + 2]); };
    const dvec3 p0 = position(tri[0]), p1 = position(tri[1]), p2 = position(tri[2]);
    const double u = rh.hit.u, v = rh.hit.v, w = 1.0 - u - v;
    dvec3 ng = glm::cross(p1 - p0, p2 - p0);
    const double area = glm::length(ng);
    ng = area > 0.0 ? ng / area : -direction;
    if (g.mirrored) ng = -ng;  // a mirrored transform turns counter-clockwise front faces clockwise
    hit.distance = rh.ray.tfar;
    hit.position = w * p0 + u * p1 + v * p2;
    hit.frontFace = glm::dot(ng, direction) < 0.0;
    hit.extent = std::max({glm::length(p1 - p0), glm::length(p2 - p0), glm::length(p2 - p1)});
    hit.material = g.material;
    hit.entity = g.entity;
    dvec3 ns = ng;
    hit.shadingPoint = hit.position;
    if (!g.normals.empty()) {
        const dvec3 n = w * dvec3(g.normals[tri[0]]) + u * dvec3(g.normals[tri[1]]) + v * dvec3(g.normals[tri[2]]);
        if (glm::dot(n, n) > 1e-24) ns = glm::normalize(n);
        if (hit.frontFace) {
            const dvec3 corners[3] = {p0, p1, p2};
            const double weights[3] = {w, u, v};
            dvec3 lifted(0.0);
            for (int k = 0; k < 3; ++k) {
                const dvec3 nk(g.normals[tri[k]]);
                lifted += weights[k] * (hit.position - glm::dot(hit.position - corners[k], nk) * nk);
            }
            if (glm::dot(lifted - hit.position, ng) > 0.0) hit.shadingPoint = lifted;
        }
    }
    // Both normals on the side the ray came from (double-sided materials shade back faces with the flipped
    // normal, as the real-time renderer does).
    if (!hit.frontFace) {
        ng = -ng;
        ns = -ns;
    }
    hit.geometricNormal = ng;
    hit.shadingNormal = ns;
    auto interpolate = [&](const std::vector<glm::vec2>& uvs) {
        return uvs.empty() ? dvec2(0.0) : w * dvec2(uvs[tri[0]]) + u * dvec2(uvs[tri[1]]) + v * dvec2(uvs[tri[2]]);
    };
    if (!g.tangents.empty()) {
        const glm::dvec4 t = w * glm::dvec4(g.tangents[tri[0]]) + u * glm::dvec4(g.tangents[tri[1]]) + v * glm::dvec4(g.tangents[tri[2]]);
        hit.tangent = glm::dvec4(dvec3(t), g.tangents[tri[0]].w < 0.0f ? -1.0 : 1.0);
    }
    hit.uv = interpolate(g.uvs);
    hit.uv1 = interpolate(g.uvs1);
    return true;
}

bool TraceScene::occluded(const dvec3& origin, const dvec3& direction, double maxDistance) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay ray = rayOf(origin, direction, maxDistance);
    rtcOccluded1(casters_, &context, &ray);
    if (ray.tfar < 0.0f) return true;  // Embree sets tfar to -inf when it finds an occluder
    return !sdf_.empty() && sdf_.occluded(origin, direction, maxDistance);
}

}  // namespace facet::reference
