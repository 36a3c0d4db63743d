// Stencil shadow volumes: the CPU volumes are closed and consistently wound for closed, open and mirrored
// meshes; on the GPU the shadow mask of every shadowed light matches a CPU ray-cast reference (a segment from
// each pixel's surface point to the light against every caster triangle) on scenes built to break the
// technique: camera outside and inside volumes, the near plane cutting one, overlapping casters, a caster
// between two lights, open meshes and a normal-mapped low-poly caster.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <tuple>

#include <facet/content/Image.hpp>
#include <facet/content/MeshTopology.hpp>
#include <facet/content/ProceduralMesh.hpp>
#include <facet/ecs/Components.hpp>
#include <facet/render/Renderer.hpp>
#include <facet/render/RendererDiagnostics.hpp>
#include <facet/render/extract/ExtractRenderWorld.hpp>
#include <facet/render/internal/shadows/ShadowCulling.hpp>
#include <facet/render/internal/shadows/ShadowVolumes.hpp>
#include <facet/runtime/Engine.hpp>
#include <facet/runtime/SceneRenderer.hpp>

#include "GlTestContext.hpp"
#include "RenderScene.hpp"

using namespace facet;

namespace {

// ----------------------------------------------------------------------------------------------- CPU volumes

content::MeshData boxMissingTop() {
    content::MeshData cube = content::makeCube();
    content::MeshData open;
    open.positions = cube.positions;
    open.normals = cube.normals;
    open.uvs = cube.uvs;
    for (std::size_t t = 0; t < cube.triangleCount(); ++t) {
        const vec3 n = cube.normals[cube.indices[3 * t]];
        if (n.y > 0.5f) continue;  // the +Y face
        for (int k = 0; k < 3; ++k) open.indices.push_back(cube.indices[3 * t + k]);
    }
    return open;
}

using EdgeKey = std::tuple<float, float, float, float, float, float, float, float>;
EdgeKey edgeKey(const vec4& a, const vec4& b) { return {a.x, a.y, a.z, a.w, b.x, b.y, b.z, b.w}; }

// Every directed edge of a closed, consistently wound triangle soup is matched by the reverse edge.
std::size_t unmatchedEdges(const std::vector<vec4>& triangles) {
    std::map<EdgeKey, int> count;
    for (std::size_t t = 0; t + 2 < triangles.size(); t += 3)
        for (int k = 0; k < 3; ++k) {
            const vec4& a = triangles[t + k];
            const vec4& b = triangles[t + (k + 1) % 3];
            if (a == b) continue;  // a degenerate edge (two vertices at the same point at infinity)
            ++count[edgeKey(a, b)];
            --count[edgeKey(b, a)];
        }
    std::size_t unmatched = 0;
    for (const auto& [key, n] : count) unmatched += std::size_t(std::abs(n));
    return unmatched / 2;
}

struct VolumeCase {
    const char* name;
    content::MeshData mesh;
};

}  // namespace

TEST(ShadowVolumes, AreClosedForClosedOpenAndMirroredMeshesAndEveryLightKind) {
    std::vector<VolumeCase> cases;
    cases.push_back({"sphere", content::makeUvSphere(1.0f, 16, 8)});
    cases.push_back({"torus", content::makeTorus(0.5f, 0.2f, 16, 8)});
    cases.push_back({"plane", content::makePlane()});
    cases.push_back({"box missing a face", boxMissingTop()});
    const vec4 lights[] = {vec4(0.3f, 2.0f, 0.7f, 1.0f), vec4(-0.6f, 1.0f, 0.2f, 0.0f), vec4(0.1f, 0.05f, 0.0f, 1.0f)};
    const mat4 placements[] = {glm::translate(mat4(1.0f), vec3(0.2f, -0.1f, 0.3f)),
                               glm::scale(mat4(1.0f), vec3(-1.0f, 2.0f, 0.5f))};  // mirrored, non-uniform
    for (VolumeCase& c : cases) {
        const content::MeshTopology topology = content::computeTopology(c.mesh);
        const render::shadows::CasterMesh caster = render::shadows::buildCasterMesh(c.mesh, topology);
        EXPECT_EQ(caster.closed, topology.watertight) << c.name;
        for (const mat4& model : placements) {
            render::shadows::PlacedCaster placed;
            render::shadows::placeCaster(caster, model, glm::determinant(mat3(model)) < 0.0f, placed);
            for (const vec4& light : lights) {
                std::vector<vec4> volume, caps;
                std::vector<std::int8_t> scratch;
                const auto counts = render::shadows::appendShadowVolume(placed, light, volume, &caps, scratch);
                volume.insert(volume.end(), caps.begin(), caps.end());
                EXPECT_GT(counts.sideTriangles + counts.capTriangles, 0u) << c.name;
                EXPECT_EQ(unmatchedEdges(volume), 0u) << c.name << " light " << light.x << "," << light.y << "," << light.w;
            }
        }
    }
}

// Signed volume of a closed soup of finite triangles (divergence theorem): positive when wound outward.
double signedVolume(const std::vector<vec4>& triangles) {
    double v = 0.0;
    for (std::size_t t = 0; t + 2 < triangles.size(); t += 3)
        v += glm::dot(glm::dvec3(vec3(triangles[t])), glm::cross(glm::dvec3(vec3(triangles[t + 1])), glm::dvec3(vec3(triangles[t + 2])))) / 6.0;
    return v;
}

TEST(ShadowVolumes, TruncatedVolumesAreClosedAndWoundOutwardInEachBatch) {
    // A ranged light's volume stops at a finite distance: the z-pass batch must end in its dark cap (it is open
    // only where the caster's own surface, the light cap, closes it), the z-fail batch is closed by both caps;
    // with every vertex finite, the signed volume shows the winding points outward.
    std::vector<VolumeCase> cases;
    cases.push_back({"sphere", content::makeUvSphere(1.0f, 16, 8)});
    cases.push_back({"box missing a face", boxMissingTop()});
    const mat4 models[] = {glm::translate(mat4(1.0f), vec3(0.0f, 0.0f, -5.0f)),
                           glm::translate(mat4(1.0f), vec3(0.5f, 0.0f, -4.0f)) * glm::scale(mat4(1.0f), vec3(-1.0f, 0.7f, 1.3f))};
    const render::RenderLight light = render::makeLight(
        {.kind = render::LightKind::Point, .intensity = 10.0f, .range = 10.0f, .outerCone = 0.5f, .attenuation = vec3(1.0f)});
    for (VolumeCase& c : cases) {
        const content::MeshTopology topology = content::computeTopology(c.mesh);
        const render::shadows::CasterMesh caster = render::shadows::buildCasterMesh(c.mesh, topology);
        for (const mat4& model : models) {
            render::shadows::PlacedCaster placed;
            render::shadows::placeCaster(caster, model, glm::determinant(mat3(model)) < 0.0f, placed);
            const float extrusion = render::shadows::extrusionDistance(light, placed.center, placed.radius);
            ASSERT_GT(extrusion, 10.0f) << "beyond the range";
            std::vector<vec4> zPass, zFail, caps;
            std::vector<std::int8_t> scratch;
            render::shadows::appendShadowVolume(placed, vec4(0, 0, 0, 1), zPass, nullptr, scratch, extrusion);
            render::shadows::appendShadowVolume(placed, vec4(0, 0, 0, 1), zFail, &caps, scratch, extrusion);
            for (const vec4& v : zPass) ASSERT_EQ(v.w, 1.0f) << "truncated: every vertex finite";
            // The light caps are the caps not at the extrusion distance from the light (at the origin).
            std::vector<vec4> closed = zPass;
            for (std::size_t t = 0; t + 2 < caps.size(); t += 3)
                if (glm::length(vec3(caps[t])) < extrusion * 0.99f) closed.insert(closed.end(), caps.begin() + long(t), caps.begin() + long(t) + 3);
            EXPECT_GT(unmatchedEdges(zPass), 0u) << c.name << ": open at the light cap, as z-pass volumes are";
            EXPECT_EQ(unmatchedEdges(closed), 0u) << c.name << ": and closed by the light cap and the dark cap";
            EXPECT_GT(signedVolume(closed), 0.0) << c.name << ": wound outward";
            zFail.insert(zFail.end(), caps.begin(), caps.end());
            EXPECT_EQ(unmatchedEdges(zFail), 0u) << c.name;
            EXPECT_GT(signedVolume(zFail), 0.0) << c.name;
        }
    }
}

TEST(ShadowVolumes, ClosedMeshesExtrudeOnlyTheirSilhouette) {
    // A cube lit along +Y from far above has exactly the 4 edges of its top face as silhouette: 8 side
    // triangles for a point light, 4 for a directional one. The caps are the 10 triangles facing away from the
    // light (the sides, which the light at x = z = 0 sees from behind, and the bottom), each a light cap and a
    // dark cap: the volume starts at the solid's far side.
    const content::MeshData cube = content::makeCube();
    const render::shadows::CasterMesh caster = render::shadows::buildCasterMesh(cube, content::computeTopology(cube));
    ASSERT_TRUE(caster.closed);
    render::shadows::PlacedCaster placed;
    render::shadows::placeCaster(caster, mat4(1.0f), false, placed);
    std::vector<vec4> volume, caps;
    std::vector<std::int8_t> scratch;
    auto point = render::shadows::appendShadowVolume(placed, vec4(0, 10, 0, 1), volume, &caps, scratch);
    EXPECT_EQ(point.sideTriangles, 8u);
    EXPECT_EQ(point.capTriangles, 20u);
    auto directional = render::shadows::appendShadowVolume(placed, vec4(0, 1, 0, 0), volume, nullptr, scratch);
    EXPECT_EQ(directional.sideTriangles, 4u);
    EXPECT_EQ(directional.capTriangles, 0u);
}

TEST(ShadowVolumes, ZFailIsChosenWhenTheNearPlaneMayBeInShadow) {
    render::RenderCamera camera;
    camera.projection = render::reversedZInfinitePerspective(1.0f, 16.0f / 9.0f, 0.1f);
    camera.nearPlane = 0.1f;
    using render::shadows::nearPlaneMayBeShadowed;
    const render::shadows::Sphere above{vec3(0, 2, 0), 0.5f};
    // The camera (at the origin) under a caster lit from above is in its shadow; beside it, or between the
    // caster and the light, it is not.
    EXPECT_TRUE(nearPlaneMayBeShadowed(camera, above, vec4(0, 10, 0, 1)));
    EXPECT_FALSE(nearPlaneMayBeShadowed(camera, {vec3(3, 2, 0), 0.5f}, vec4(3, 10, 0, 1)));
    EXPECT_FALSE(nearPlaneMayBeShadowed(camera, {vec3(0, -3, 0), 0.5f}, vec4(0, 10, 0, 1)));
    EXPECT_FALSE(nearPlaneMayBeShadowed(camera, {vec3(0, 2, 0), 0.5f}, vec4(0, 1.0f, 0, 1))) << "light below the caster";
    // Directional: from above (the light comes from +Y) the camera under the caster is shadowed; from below not.
    EXPECT_TRUE(nearPlaneMayBeShadowed(camera, above, vec4(0, 1, 0, 0)));
    EXPECT_FALSE(nearPlaneMayBeShadowed(camera, above, vec4(0, -1, 0, 0)));
    EXPECT_FALSE(nearPlaneMayBeShadowed(camera, {vec3(2, 2, 0), 0.5f}, vec4(0, 1, 0, 0)));
    EXPECT_TRUE(nearPlaneMayBeShadowed(camera, {vec3(0.3f, 0.0f, 0.0f), 0.5f}, vec4(0, 10, 0, 1)))
        << "the camera inside the caster's bounds";
}

// ----------------------------------------------------------------------------------------- GPU vs ray casts

namespace {

class ShadowReferenceTest : public test::GlTest {};

struct Triangle {
    vec3 a, b, c;
    vec3 normal{0.0f};          // outward unit normal, render space
    float terminatorSine = 0.0f;  // sin of the largest lean of its vertex normals from `normal` (at most 0.5)
    bool closed = false;        // of a watertight caster
};

// Whether the triangle blocks light from `toLight` (unit, from the triangle towards the light) in the shadow
// model the volumes implement (render/internal/.../shadows/ShadowVolumes.hpp): open casters block from both
// sides; a watertight one with the light outside it only with the triangles facing away from the light, and not
// with its terminator triangles, whose vertex normals lean further than the light is behind their plane.
bool blocks(const Triangle& t, const vec3& toLight, bool lightOutside) {
    if (!t.closed || !lightOutside) return true;
    const float cosine = glm::dot(t.normal, toLight);
    return cosine < 0.0f && !(cosine > -t.terminatorSine);
}

// Moller-Trumbore; the segment's parameter of the hit, or a negative value.
float intersect(const vec3& origin, const vec3& dir, const Triangle& t) {
    const vec3 e1 = t.b - t.a, e2 = t.c - t.a;
    const vec3 p = glm::cross(dir, e2);
    const float det = glm::dot(e1, p);
    if (std::abs(det) < 1e-12f) return -1.0f;
    const float inv = 1.0f / det;
    const vec3 s = origin - t.a;
    const float u = glm::dot(s, p) * inv;
    if (u < 0.0f || u > 1.0f) return -1.0f;
    const vec3 q = glm::cross(s, e1);
    const float v = glm::dot(dir, q) * inv;
    if (v < 0.0f || u + v > 1.0f) return -1.0f;
    return glm::dot(e2, q) * inv;
}

struct ShadowScene {
    runtime::Engine engine;
    vec3 eye{0, 3, 8}, target{0, 0, 0};
    ecs::Entity add(const std::string& mesh, const vec3& at, const vec3& scale = vec3(1.0f), const quat& rotation = quat(1, 0, 0, 0),
                    ecs::Material material = {}) {
        auto& r = engine.registry();
        material.baseColorFactor = vec4(0.8f, 0.8f, 0.8f, 1.0f);
        material.metallic = 0.0f;
        material.roughness = 0.6f;
        return r.create(ecs::Transform{at, rotation, scale}, ecs::MeshRenderer{*engine.assets().loadMesh(mesh, {})}, material);
    }
    ecs::Entity addMesh(content::MeshData data, const vec3& at, const vec3& scale = vec3(1.0f)) {
        auto& r = engine.registry();
        ecs::Material m;
        m.doubleSided = true;
        return r.create(ecs::Transform{at, quat(1, 0, 0, 0), scale}, ecs::MeshRenderer{engine.assets().addMesh(std::move(data))}, m);
    }
    void point(const vec3& at, float intensity = 60.0f, float range = 0.0f) {
        ecs::Light l;
        l.intensity = intensity;
        l.range = range;
        engine.registry().create(ecs::Transform{at}, l);
    }
    void spot(const vec3& at, const vec3& direction, float outer) {
        ecs::Light l;
        l.type = ecs::LightType::Spot;
        l.intensity = 200.0f;
        l.outerConeAngle = outer;
        l.innerConeAngle = outer * 0.8f;
        engine.registry().create(ecs::Transform{at, glm::quatLookAt(glm::normalize(direction), std::abs(glm::normalize(direction).y) > 0.99f ? vec3(1, 0, 0) : vec3(0, 1, 0))}, l);
    }
    void directional(const vec3& direction) {
        ecs::Light l;
        l.type = ecs::LightType::Directional;
        l.intensity = 3.0f;
        engine.registry().create(ecs::Transform{vec3(0), glm::quatLookAt(glm::normalize(direction), std::abs(glm::normalize(direction).y) > 0.99f ? vec3(1, 0, 0) : vec3(0, 1, 0))}, l);
    }
    void ground() { add("builtin:plane", vec3(0), vec3(12, 1, 12)); }
};

struct MaskComparison {
    std::size_t compared = 0, mismatched = 0, shadowedReference = 0;
    std::uint32_t zFailVolumes = 0, volumes = 0, shadowedLights = 0, slotted = 0;
};

const char* pathName(render::RenderPath path) {
    return path == render::RenderPath::Deferred ? "deferred" : path == render::RenderPath::ForwardPlus ? "forward_plus" : "forward";
}

constexpr int kWidth = 200, kHeight = 120;

MaskComparison compareWithReference(ShadowScene& scene, render::RenderPath path, const std::string& what) {
    auto& r = scene.engine.registry();
    ecs::Camera cam;
    cam.nearPlane = 0.05f;
    r.create(ecs::Transform{scene.eye, glm::quatLookAt(glm::normalize(scene.target - scene.eye), vec3(0, 1, 0))}, cam);
    render::RendererSettings settings;
    settings.width = kWidth;
    settings.height = kHeight;
    settings.path = path;
    auto renderer = render::Renderer::create(settings);
    EXPECT_TRUE(renderer);
    if (!renderer) return {};
    auto result = runtime::renderFrames(scene.engine, **renderer, {});
    EXPECT_TRUE(result) << result.error().toString();
    if (!result) return {};
    render::ExtractSettings extract;
    extract.aspect = float(kWidth) / float(kHeight);
    const render::RenderWorld world = render::extractRenderWorld(r, extract);

    std::vector<Triangle> triangles;
    std::vector<std::pair<vec3, float>> bounds;  // per draw, to skip rays that miss it
    std::vector<std::pair<std::size_t, std::size_t>> ranges;
    for (std::size_t i = 0; i < world.draws.size(); ++i) {
        if (!world.draws.castsShadows[i]) continue;
        const content::MeshData& m = scene.engine.assets().mesh(world.draws.mesh[i])->data;
        const std::size_t first = triangles.size();
        const bool closed = content::computeTopology(m).watertight;
        vec3 lo(1e30f), hi(-1e30f);
        for (std::size_t t = 0; t < m.triangleCount(); ++t) {
            Triangle tri;
            vec3* corners[] = {&tri.a, &tri.b, &tri.c};
            for (int k = 0; k < 3; ++k) {
                *corners[k] = vec3(world.draws.model[i] * vec4(m.positions[m.indices[3 * t + k]], 1.0f));
                lo = glm::min(lo, *corners[k]);
                hi = glm::max(hi, *corners[k]);
            }
            const vec3 cross = glm::cross(tri.b - tri.a, tri.c - tri.a);
            if (glm::length(cross) > 0.0f) tri.normal = glm::normalize(cross) * (world.draws.mirrored[i] ? -1.0f : 1.0f);
            tri.closed = closed;
            if (m.normals.size() == m.positions.size())
                for (int k = 0; k < 3; ++k) {
                    const vec3 vn = world.draws.normalMatrix[i] * m.normals[m.indices[3 * t + k]];
                    if (glm::length(vn) > 0.0f && glm::dot(vn, tri.normal) > 0.0f)
                        tri.terminatorSine = std::max(tri.terminatorSine, std::min(glm::length(glm::cross(tri.normal, glm::normalize(vn))), 0.5f));
                }
            triangles.push_back(tri);
        }
        bounds.emplace_back((lo + hi) * 0.5f, glm::length(hi - lo) * 0.5f + 1e-3f);
        ranges.emplace_back(first, triangles.size());
    }

    const std::vector<float> depth = (*renderer)->readDepth();
    const std::vector<std::uint32_t>& slots = render::diagnostics::shadowSlots(**renderer);
    const render::FrameStats& stats = result->frames.back();
    MaskComparison out;
    out.zFailVolumes = stats.shadows.zFailVolumes;
    out.volumes = stats.shadows.volumes;
    out.shadowedLights = stats.shadows.shadowedLights;
    const mat4 toRender = glm::inverse(world.camera.view);
    for (std::size_t l = 0; l < world.lights.size(); ++l) {
        if (!slots[l]) continue;
        ++out.slotted;
        const std::uint32_t slot = slots[l] - 1;
        const std::vector<std::uint32_t> mask = render::diagnostics::readShadowMask(**renderer, int(slot / 32));
        EXPECT_EQ(mask.size(), std::size_t(kWidth) * kHeight);
        if (mask.size() != std::size_t(kWidth) * kHeight) return out;
        const render::RenderLight& light = world.lights[l];
        const bool directional = light.kind == render::LightKind::Directional;
        std::vector<int> reference(mask.size(), -1);  // -1 no geometry, 0 lit, 1 shadowed
        std::vector<std::uint8_t> facesAway(mask.size(), 0);
        // The surface point of a pixel (render space), from the depth buffer.
        auto surfacePoint = [&](int x, int y, vec3& P) {
            const float d = depth[std::size_t(y) * kWidth + std::size_t(x)];
            if (d <= 0.0f) return false;
            const float distance = world.camera.projection[3][2] / d;
            const float ndcX = (float(x) + 0.5f) / kWidth * 2.0f - 1.0f, ndcY = 1.0f - (float(y) + 0.5f) / kHeight * 2.0f;
            const vec3 view(ndcX * distance / world.camera.projection[0][0], ndcY * distance / world.camera.projection[1][1], -distance);
            P = vec3(toRender * vec4(view, 1.0f));
            return true;
        };
        for (int y = 0; y < kHeight; ++y)
            for (int x = 0; x < kWidth; ++x) {
                vec3 P, Px, Py;
                if (!surfacePoint(x, y, P)) continue;
                const float d = depth[std::size_t(y) * kWidth + std::size_t(x)];
                const float distance = world.camera.projection[3][2] / d;
                // Which way the surface faces the light: the normal from the neighbours' points, turned towards
                // the camera.
                if (x + 1 < kWidth && y + 1 < kHeight && surfacePoint(x + 1, y, Px) && surfacePoint(x, y + 1, Py)) {
                    vec3 n = glm::cross(Px - P, Py - P);
                    const vec3 toLightHere = light.kind == render::LightKind::Directional ? -light.direction : light.position - P;
                    if (glm::length(n) > 0.0f && glm::length(toLightHere) > 0.0f) {
                        n = glm::normalize(n);
                        if (glm::dot(n, -P) < 0.0f) n = -n;  // the camera is at the render-space origin
                        facesAway[std::size_t(y) * kWidth + std::size_t(x)] = glm::dot(n, glm::normalize(toLightHere)) < 0.05f;
                    }
                }
                const vec3 toLight = directional ? -light.direction * 1e4f : light.position - P;
                const float length = glm::length(toLight);
                // Beyond its range a light adds nothing, and volumes are truncated there: not compared.
                if (!directional && light.range > 0.0f && length >= light.range) continue;
                const vec3 dir = toLight / length;
                const float eps = 2e-3f * std::max(1.0f, distance * 0.1f);
                bool hit = false;
                for (std::size_t k = 0; k < ranges.size() && !hit; ++k) {
                    // Ray vs the draw's bounding sphere first.
                    const vec3 oc = P - bounds[k].first;
                    const float b = glm::dot(oc, dir), c = glm::dot(oc, oc) - bounds[k].second * bounds[k].second;
                    if (c > 0.0f && (b > 0.0f || b * b - c < 0.0f)) continue;
                    const bool lightOutside = directional || glm::distance(light.position, bounds[k].first) > bounds[k].second;
                    for (std::size_t t = ranges[k].first; t < ranges[k].second && !hit; ++t) {
                        const Triangle& tri = triangles[t];
                        const vec3 centroid = (tri.a + tri.b + tri.c) / 3.0f;
                        const vec3 toTriangleLight = directional ? -light.direction : glm::normalize(light.position - centroid);
                        if (!blocks(tri, toTriangleLight, lightOutside)) continue;
                        const float s = intersect(P, dir, tri);
                        hit = s > eps && s < length - eps;
                    }
                }
                reference[std::size_t(y) * kWidth + std::size_t(x)] = hit ? 1 : 0;
            }
        // Compare away from a 1-pixel band along the reference's shadow edges. The comparison image (test output
        // directory) shows agreement in grey, GPU-only shadow red, reference-only shadow green, the band blue.
        content::ImageRgba8 picture{kWidth, kHeight, std::vector<std::uint8_t>(std::size_t(kWidth) * kHeight * 4, 0)};
        auto paint = [&](std::size_t i, std::uint8_t red, std::uint8_t green, std::uint8_t blue) {
            picture.pixels[4 * i] = red;
            picture.pixels[4 * i + 1] = green;
            picture.pixels[4 * i + 2] = blue;
            picture.pixels[4 * i + 3] = 255;
        };
        for (int y = 1; y + 1 < kHeight; ++y)
            for (int x = 1; x + 1 < kWidth; ++x) {
                const std::size_t i = std::size_t(y) * kWidth + std::size_t(x);
                if (reference[i] < 0) continue;
                // Surfaces facing away from the light get no light whatever the mask says (and a closed caster's
                // far side lies on its own volume's cap): not compared, nor their neighbours (the normal is
                // reconstructed from depth, across facet edges too).
                bool away = false;
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) away |= facesAway[std::size_t(y + dy) * kWidth + std::size_t(x + dx)] != 0;
                if (away) continue;
                bool edge = false;
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        const int n = reference[std::size_t(y + dy) * kWidth + std::size_t(x + dx)];
                        edge |= n >= 0 && n != reference[i];
                    }
                const bool gpu = (mask[i] >> (slot % 32)) & 1u;
                if (edge) {
                    paint(i, 40, 40, gpu ? 120 : 200);
                    continue;
                }
                if (gpu == (reference[i] == 1)) paint(i, gpu ? 70 : 190, gpu ? 70 : 190, gpu ? 70 : 190);
                else paint(i, gpu ? 255 : 0, gpu ? 0 : 255, 0);
                ++out.compared;
                out.shadowedReference += reference[i];
                out.mismatched += gpu != (reference[i] == 1);
            }
        std::string file = what + "_" + pathName(path) + "_light" + std::to_string(l) + ".png";
        std::replace_if(file.begin(), file.end(), [](char ch) { return !std::isalnum(static_cast<unsigned char>(ch)) && ch != '.' && ch != '_'; }, '_');
        std::filesystem::create_directories(std::filesystem::path(FACET_TEST_OUTPUT_DIR) / "shadows");
        (void)content::writeImage(std::filesystem::path(FACET_TEST_OUTPUT_DIR) / "shadows" / file, picture);
    }
    const double rate = out.compared ? double(out.mismatched) / double(out.compared) : 1.0;
    std::printf("%-44s %-13s %zu of %zu pixels differ from the ray-cast reference (%.3f%%), %zu shadowed; "
                "%u lights, %u volumes, %u z-fail\n",
                what.c_str(), pathName(path), out.mismatched, out.compared,
                100.0 * rate, out.shadowedReference, out.shadowedLights, out.volumes, out.zFailVolumes);
    EXPECT_LE(rate, 0.0005) << what << ": measured 0, and 1 of 41,375 for the three-light scene";
    // Every light that casts shadows got a mask slot (none skipped, so none compared by luck) and was shadowed.
    std::uint32_t casting = 0;
    r.each<ecs::Light>([&](ecs::Entity, const ecs::Light& light) { casting += light.castsShadows; });
    EXPECT_EQ(out.slotted, casting) << what;
    EXPECT_EQ(out.shadowedLights, casting) << what;
    EXPECT_GT(out.shadowedReference, out.compared / 50) << what << ": the scene should show some shadow";
    EXPECT_LT(out.shadowedReference, out.compared) << what << ": and some light";
    return out;
}

using SceneBuilder = void (*)(ShadowScene&);

void cameraOutside(ShadowScene& s) {
    s.ground();
    s.add("builtin:sphere", vec3(-1.5f, 1.0f, 0.0f));
    s.add("builtin:cube", vec3(1.2f, 0.6f, -0.5f), vec3(1.2f), glm::angleAxis(0.6f, vec3(0, 1, 0)));
    s.add("builtin:torus", vec3(0.5f, 1.8f, 1.5f), vec3(1.0f), glm::angleAxis(1.0f, vec3(1, 0, 0)));
    s.point(vec3(0.5f, 5.0f, 1.0f), 60.0f, 9.0f);  // ranged: its volumes are truncated beyond the range
    s.spot(vec3(-3.0f, 4.0f, 3.0f), vec3(0.6f, -1.0f, -0.6f), 0.7f);
    s.directional(vec3(0.4f, -1.0f, -0.3f));
}
// A slab over the camera lit from straight above: slabX = 0 puts the camera well inside its shadow, 1.5 on the
// shadow's boundary, so that the near plane is half in, half out.
void slabOverCamera(ShadowScene& s, float slabX) {
    s.ground();
    s.add("builtin:cube", vec3(slabX, 3.0f, 4.0f), vec3(3.0f, 0.2f, 3.0f));
    s.add("builtin:sphere", vec3(slabX == 0.0f ? 0.0f : -0.5f, 0.8f, -1.0f));
    s.point(vec3(slabX == 0.0f ? 0.3f : slabX, 7.0f, 4.2f), 120.0f);
    s.eye = vec3(0.0f, 1.2f, 4.5f);
    s.target = vec3(0.0f, 0.3f, -2.0f);
}
void cameraInside(ShadowScene& s) { slabOverCamera(s, 0.0f); }
void nearPlaneCut(ShadowScene& s) { slabOverCamera(s, 1.5f); }
void overlapping(ShadowScene& s) {
    // Stacked casters (counts of 2 and 3 under them) and a mirrored, non-uniformly scaled one.
    s.ground();
    s.add("builtin:cube", vec3(0.0f, 1.0f, 0.0f), vec3(1.5f, 0.2f, 1.5f));
    s.add("builtin:cube", vec3(0.3f, 2.0f, 0.2f), vec3(1.2f, 0.2f, 1.2f));
    s.add("builtin:sphere", vec3(-0.2f, 3.0f, 0.0f), vec3(0.8f));
    s.add("builtin:cube", vec3(-2.5f, 1.5f, 0.5f), vec3(-0.6f, 0.8f, 0.5f), glm::angleAxis(0.5f, vec3(0, 0, 1)));
    s.point(vec3(0.2f, 6.0f, 0.3f), 100.0f, 10.0f);
}
void betweenTwoLights(ShadowScene& s) {
    s.ground();
    s.add("builtin:cylinder", vec3(0.0f, 1.0f, 0.0f), vec3(0.5f, 2.0f, 0.5f));
    s.point(vec3(-3.0f, 2.5f, 0.5f), 60.0f, 12.0f);
    s.point(vec3(3.0f, 2.5f, -0.5f), 60.0f, 12.0f);
}
void openMeshes(ShadowScene& s) {
    // A single-sided plane facing away from the light, and boxes missing their top face (one facing the
    // light, one upside down), whose insides the camera sees.
    s.ground();
    s.add("builtin:plane", vec3(-2.0f, 1.5f, 0.0f), vec3(1.5f, 1.0f, 1.5f), glm::angleAxis(float(std::numbers::pi), vec3(1, 0, 0)));
    s.addMesh(boxMissingTop(), vec3(1.0f, 0.6f, 0.5f), vec3(1.2f));
    s.addMesh(boxMissingTop(), vec3(1.5f, 2.2f, -1.5f), vec3(1.0f, -1.0f, 1.0f));
    s.point(vec3(0.5f, 6.0f, 2.0f), 100.0f);
    s.eye = vec3(0.0f, 5.0f, 6.0f);
}

void beyondTruncatedVolume(ShadowScene& s) {
    // A ranged light's volume stops just past its range; the camera looks back through that far end onto a wall
    // in the umbra, so z-pass must count the (finite) dark cap.
    s.add("builtin:sphere", vec3(0.0f, 0.0f, -5.0f));  // radius 1
    const vec3 n = glm::normalize(vec3(1.0f, 0.0f, 0.3f));
    const quat toWall = glm::angleAxis(std::acos(glm::dot(vec3(0, 1, 0), n)), glm::normalize(glm::cross(vec3(0, 1, 0), n)));
    s.add("builtin:plane", vec3(0.285f, 0.0f, -6.91f), vec3(6.0f, 1.0f, 6.0f), toWall);
    s.point(vec3(0.0f), 80.0f, 10.0f);
    s.eye = vec3(8.0f, 0.0f, -25.0f);
    s.target = vec3(0.285f, 0.0f, -6.91f);
}

void normalMappedLowPoly(ShadowScene& s, bool normalMap) {
    // An 8 x 4 sphere whose normal map tilts normals by up to ~60 degrees: shading changes, shadows must not.
    s.ground();
    content::MeshData mesh = content::makeUvSphere(0.7f, 8, 4);
    content::computeTangents(mesh);
    ecs::Material m;
    m.roughness = 0.5f;
    if (normalMap) {
        content::ImageRgba8 bumps{16, 16, std::vector<std::uint8_t>(16 * 16 * 4)};
        for (int i = 0; i < 16 * 16; ++i) {
            const float a = float(i) * 2.39996f;  // golden angle: tilts in every direction
            bumps.pixels[4 * i] = std::uint8_t(127.5f + 110.0f * std::cos(a));
            bumps.pixels[4 * i + 1] = std::uint8_t(127.5f + 110.0f * std::sin(a));
            bumps.pixels[4 * i + 2] = 190;
            bumps.pixels[4 * i + 3] = 255;
        }
        m.normalTexture = s.engine.assets().addTexture(std::move(bumps), content::ColorSpace::Linear, "test:bumps");
    }
    s.engine.registry().create(ecs::Transform{vec3(0.0f, 1.2f, 0.0f)}, ecs::MeshRenderer{s.engine.assets().addMesh(std::move(mesh))}, m);
    s.point(vec3(1.5f, 4.0f, 1.0f), 80.0f);
    s.eye = vec3(1.0f, 2.5f, 4.0f);
    s.target = vec3(0.0f, 0.8f, 0.0f);
}

}  // namespace

TEST_F(ShadowReferenceTest, ASmoothSpheresTerminatorIsNotShadowedByTheSphere) {
    // The built-in UV sphere (64 x 32) under one shadow-casting point light, against the same frame without
    // shadows: in the band where the analytic sphere's n.l is 0.02-0.2, no pixel may turn black because of the
    // sphere's own volume. Before its terminator triangles were left out of the volume, 28 did (a stepped dark
    // band a facet wide), where the reference tracer on the same mesh has 19 and the analytic sphere none.
    const int size = 128;
    auto render = [&](bool castsShadows) {
        runtime::Engine engine;
        auto& r = engine.registry();
        r.create(ecs::Transform{vec3(0, 0, 3.6f)}, ecs::Camera{0.6f, 0.1f, 2.0f, 1.0f / 60.0f, 100.0f});
        ecs::Material m;
        m.baseColorFactor = vec4(0.8f, 0.8f, 0.8f, 1.0f);
        m.metallic = 0.0f;
        m.roughness = 0.6f;
        r.create(ecs::Transform{}, ecs::MeshRenderer{*engine.assets().loadMesh("builtin:sphere", {}), true}, m);
        ecs::Light light;
        light.intensity = 50.0f;
        light.castsShadows = castsShadows;
        r.create(ecs::Transform{vec3(4.0f, 0.5f, 0.5f)}, light);
        render::RendererSettings settings;
        settings.width = settings.height = size;
        auto renderer = render::Renderer::create(settings);
        EXPECT_TRUE(renderer);
        runtime::SceneRenderOptions options;
        options.readHdr = true;
        auto result = runtime::renderFrames(engine, **renderer, options);
        EXPECT_TRUE(result);
        return result ? result->hdr : content::ImageRgbaF{};
    };
    const content::ImageRgbaF shadowed = render(true), unshadowed = render(false);
    ASSERT_EQ(shadowed.pixels.size(), std::size_t(size) * size * 4);
    ASSERT_EQ(unshadowed.pixels.size(), shadowed.pixels.size());
    const double t = std::tan(0.3);
    const glm::dvec3 eye(0, 0, 3.6), lightAt(4.0, 0.5, 0.5);
    int band = 0, darkened = 0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const glm::dvec3 d = glm::normalize(glm::dvec3(((x + 0.5) / size * 2 - 1) * t, (1 - (y + 0.5) / size * 2) * t, -1.0));
            const double b = glm::dot(eye, d), c = glm::dot(eye, eye) - 1.0, disc = b * b - c;
            if (disc < 0.0) continue;
            const glm::dvec3 p = eye + d * (-b - std::sqrt(disc));
            const double nl = glm::dot(glm::normalize(p), glm::normalize(lightAt - p));
            if (nl < 0.02 || nl > 0.2) continue;
            ++band;
            const std::size_t i = 4 * (std::size_t(y) * size + std::size_t(x));
            if (shadowed.pixels[i] < 0.5f * unshadowed.pixels[i]) ++darkened;
        }
    EXPECT_GT(band, 1000);
    EXPECT_EQ(darkened, 0) << "of " << band << " terminator pixels";
}

TEST_F(ShadowReferenceTest, NormalMapsDoNotMoveTheShadowTerminator) {
    // The mask is the geometric shadow: with and without a strong normal map it is the same, bit for bit, and
    // matches the ray casts (no terminator artefacts that depend on the shading normal).
    std::vector<std::uint32_t> masks[2];
    for (int withMap = 0; withMap < 2; ++withMap) {
        ShadowScene scene;
        normalMappedLowPoly(scene, withMap == 1);
        compareWithReference(scene, render::RenderPath::Forward, withMap ? "low-poly caster, normal mapped" : "low-poly caster");
        render::RendererSettings settings = test::sized(kWidth, kHeight);
        auto renderer = render::Renderer::create(settings);
        ASSERT_TRUE(renderer);
        ASSERT_TRUE(runtime::renderFrames(scene.engine, **renderer, {}));
        masks[withMap] = render::diagnostics::readShadowMask(**renderer, 0);
    }
    ASSERT_FALSE(masks[0].empty());
    EXPECT_EQ(masks[0], masks[1]);
}

TEST_F(ShadowReferenceTest, MasksMatchARayCastReference) {
    struct Case {
        const char* name;
        SceneBuilder build;
        bool expectZFail;
    };
    const Case cases[] = {{"camera outside every volume", cameraOutside, false},
                          {"camera inside a volume", cameraInside, true},
                          {"near plane cutting a volume", nearPlaneCut, true},
                          {"overlapping and mirrored casters", overlapping, false},
                          {"a caster between two lights", betweenTwoLights, false},
                          {"camera beyond a truncated volume", beyondTruncatedVolume, false},
                          // Open meshes always count z-fail: their caps may be seen (a single-sided plane from behind).
                          {"open meshes (plane, boxes missing a face)", openMeshes, true}};
    for (const Case& c : cases)
        for (render::RenderPath path : {render::RenderPath::Forward, render::RenderPath::ForwardPlus, render::RenderPath::Deferred}) {
            ShadowScene scene;
            c.build(scene);
            const MaskComparison m = compareWithReference(scene, path, c.name);
            if (c.expectZFail) {
                EXPECT_GT(m.zFailVolumes, 0u) << c.name;
            } else {
                EXPECT_LT(m.zFailVolumes, m.volumes) << c.name << ": z-pass should be provably safe for some volume";
            }
        }
}
