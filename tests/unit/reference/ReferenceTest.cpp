// The reference path tracer checked against what is exactly known: the glTF BRDF under a point light evaluated
// in closed form at the analytic sphere, and the white furnace, where a convex object under a uniform
// environment shows its directional albedo, integrated here by a quadrature of its own. The BRDF in this file is
// written again from the glTF specification (Appendix B), independently of the tracer's BrdfModel.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <optional>

#include <facet/content/AssetCache.hpp>
#include <facet/content/ProceduralMesh.hpp>
#include <facet/core/JobSystem.hpp>
#include <facet/ecs/Components.hpp>
#include <facet/ecs/Hierarchy.hpp>
#include <facet/reference/PathTracer.hpp>
#include <facet/render/RenderWorld.hpp>
#include <facet/render/extract/ExtractRenderWorld.hpp>

using namespace facet;
using glm::dvec3;

namespace {

constexpr double kPi = 3.14159265358979323846;

// glTF 2.0 Appendix B: f = (1 - F) c_diff / pi + F D V.
dvec3 gltfBrdf(const dvec3& n, const dvec3& v, const dvec3& l, const dvec3& baseColor, double metallic, double roughness) {
    const double nl = glm::dot(n, l), nv = glm::dot(n, v);
    if (nl <= 0.0 || nv <= 0.0) return dvec3(0.0);
    const dvec3 h = glm::normalize(l + v);
    const double nh = glm::dot(n, h), vh = glm::dot(v, h);
    const double r = std::max(roughness, 0.045), a = r * r, a2 = a * a;
    const double d = a2 / (kPi * std::pow(nh * nh * (a2 - 1.0) + 1.0, 2.0));
    // Height-correlated Smith (Heitz 2014, eq. 99), as glTF's appendix recommends over the separable form.
    const double vis = 0.5 / (nl * std::sqrt(nv * nv * (1.0 - a2) + a2) + nv * std::sqrt(nl * nl * (1.0 - a2) + a2));
    const dvec3 f0 = glm::mix(dvec3(0.04), baseColor, metallic);
    const dvec3 f = f0 + (dvec3(1.0) - f0) * std::pow(1.0 - std::abs(vh), 5.0);
    return (dvec3(1.0) - f) * (baseColor * (1.0 - metallic)) / kPi + f * (d * vis);
}

// Directional albedo at n.v = mu: midpoint quadrature over the hemisphere in (cos theta, phi).
dvec3 albedo(double mu, const dvec3& baseColor, double metallic, double roughness) {
    const dvec3 n(0, 0, 1), v(std::sqrt(1.0 - mu * mu), 0.0, mu);
    const int nt = 512, np = 256;
    dvec3 sum(0.0);
    for (int i = 0; i < nt; ++i) {
        const double ct = (double(i) + 0.5) / nt, st = std::sqrt(1.0 - ct * ct);
        for (int j = 0; j < np; ++j) {
            const double phi = (double(j) + 0.5) / np * 2.0 * kPi;
            const dvec3 l(st * std::cos(phi), st * std::sin(phi), ct);
            sum += gltfBrdf(n, v, l, baseColor, metallic, roughness) * ct;
        }
    }
    return sum * (2.0 * kPi / (double(nt) * double(np)));
}

// One SDF root of a single primitive (ecs::SdfPrimitive order: 0 sphere, 1 box, 7 plane) placed by `toRender`, as
// extraction compiles it: a leaf node, a one-instruction program, the root's render-space bounds.
void addSdfPrimitive(render::SdfScene& sdf, std::uint32_t kind, const vec3& size, const mat4& toRender, const render::RenderMaterial& m,
                     bool castsShadows = true) {
    render::GpuSdfNode node;
    node.toRender = toRender;
    node.toLocal = glm::inverse(toRender);
    node.params = vec4(size, 0.0f);
    node.repeat = vec4(1.0f, 1.0f, 1.0f, 1.0f);  // w: the distance scale of a rigid transform
    node.info = glm::uvec4(kind, std::uint32_t(sdf.materials.size()), 0u, 0u);
    render::GpuSdfMaterial material;
    material.baseColor = m.baseColor;
    material.emissive = vec4(m.emissive, 0.0f);
    material.params = vec4(m.metallic, m.roughness, 0.0f, 0.0f);
    sdf.materials.push_back(material);
    render::GpuSdfRoot root;
    const bool unbounded = kind == 7;
    const vec3 centre(toRender[3]);
    const float extent = 2.0f * glm::length(size) * std::max({glm::length(vec3(toRender[0])), glm::length(vec3(toRender[1])), glm::length(vec3(toRender[2]))});
    root.boundsMin = unbounded ? vec4(vec3(-1e30f), 1.0f) : vec4(centre - vec3(extent), 0.0f);
    root.boundsMax = unbounded ? vec4(vec3(1e30f), 1.0f) : vec4(centre + vec3(extent), 0.0f);
    root.program = glm::uvec4(std::uint32_t(sdf.program.size()), 1u, castsShadows ? 1u : 0u, 0u);
    sdf.program.emplace_back(render::kSdfLeaf, std::uint32_t(sdf.nodes.size()));
    sdf.nodes.push_back(node);
    sdf.roots.push_back(root);
    sdf.maxStackDepth = std::max<std::size_t>(sdf.maxStackDepth, 1);
}

// A sphere in front of the camera: a tessellated mesh, or the SDF sphere (exact).
struct SphereScene {
    content::AssetCache assets;
    render::RenderWorld world;
    dvec3 centre{0.0, 0.0, -4.0};
    double radius = 1.0;
    SphereScene(int width, int height, const render::RenderMaterial& material, bool asSdf = false, int segments = 256) {
        world.camera.projection = render::reversedZInfinitePerspective(0.6f, float(width) / float(height), 0.05f);
        if (asSdf) {
            addSdfPrimitive(world.sdf, 0, vec3(float(radius)), glm::translate(mat4(1.0f), vec3(centre)), material);
            return;
        }
        const MeshHandle sphere = assets.addMesh(content::makeUvSphere(1.0f, segments, segments / 2), "test:sphere");
        world.materials.push_back(material);
        world.draws.push(glm::translate(mat4(1.0f), vec3(centre)), sphere, 0);
    }
    // A shadow-casting point light of `intensity` candela.
    void addPointLight(const vec3& position, float intensity) {
        render::LightParams p;
        p.kind = render::LightKind::Point;
        p.position = position;
        p.intensity = intensity;
        world.lights.push_back(render::makeLight(p));
        world.lightCastsShadows.push_back(1);
    }
    // The analytic sphere's hit for the point (ox, oy) inside pixel (x, y) (default: its centre), if any.
    std::optional<dvec3> hitAt(int x, int y, int width, int height, dvec3& dir, double ox = 0.5, double oy = 0.5) const {
        const double sx = 1.0 / world.camera.projection[0][0], sy = 1.0 / world.camera.projection[1][1];
        dir = glm::normalize(dvec3(((x + ox) / width * 2.0 - 1.0) * sx, (1.0 - (y + oy) / height * 2.0) * sy, -1.0));
        const double b = glm::dot(dir, -centre), c = glm::dot(centre, centre) - radius * radius, disc = b * b - c;
        if (disc < 0.0) return std::nullopt;
        return dir * (-b - std::sqrt(disc));
    }
};

// A procedural sky without a sun (uniform when the three colours are equal: a white furnace).
render::RenderEnvironment sky(const vec3& zenith, const vec3& horizon, const vec3& ground) {
    render::RenderEnvironment env;
    env.zenith = zenith;
    env.horizon = horizon;
    env.ground = ground;
    return env;
}

const float* pixel(const content::ImageRgbaF& im, int x, int y) { return &im.pixels[4 * (std::size_t(y) * std::size_t(im.width) + std::size_t(x))]; }


// The sphere under a point light against the BRDF's closed form at the analytic sphere, per pixel: the mean
// relative error over the pixel channels that see only the sphere, away from its silhouette and terminator.
double closedFormSphereError(bool asSdf) {
    const int w = 64, h = 64;
    render::RenderMaterial m;
    m.baseColor = vec4(0.8f, 0.5f, 0.3f, 1.0f);
    m.metallic = 0.0f;
    m.roughness = 0.5f;
    SphereScene s(w, h, m, asSdf);
    const vec3 lightAt(2.0f, 2.5f, -1.5f);
    const float intensity = 40.0f;
    s.addPointLight(lightAt, intensity);
    reference::ReferenceSettings settings;
    settings.width = w;
    settings.height = h;
    settings.samplesPerPixel = 64;
    settings.multipleScattering = false;  // the closed form below is the single-scattering BRDF
    const auto image = reference::renderReference(s.world, s.assets, settings);
    if (!image) {
        ADD_FAILURE() << image.error().toString();
        return 1.0;
    }
    // The closed form at a point of the analytic sphere, averaged over an 8x8 grid in the pixel (the tracer's box
    // filter), where the whole pixel sees the sphere away from its silhouette and terminator.
    auto closedForm = [&](int x, int y, std::optional<dvec3>& expected) {
        dvec3 sum(0.0);
        for (int j = 0; j < 8; ++j)
            for (int i = 0; i < 8; ++i) {
                dvec3 dir;
                const auto hit = s.hitAt(x, y, w, h, dir, (i + 0.5) / 8.0, (j + 0.5) / 8.0);
                if (!hit) return;
                const dvec3 n = glm::normalize(*hit - s.centre), toLight = dvec3(lightAt) - *hit;
                const dvec3 l = glm::normalize(toLight);
                if (glm::dot(n, -dir) < 0.5 || glm::dot(n, l) < 0.3) return;
                sum += gltfBrdf(n, -dir, l, dvec3(m.baseColor), m.metallic, m.roughness) * (double(intensity) / glm::dot(toLight, toLight)) *
                       glm::dot(n, l);
            }
        expected = sum / 64.0;
    };
    double sumRelative = 0.0;
    int counted = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            std::optional<dvec3> closed;
            closedForm(x, y, closed);
            if (!closed) continue;
            const dvec3 expected = *closed;
            const float* got = pixel(image->radiance, x, y);
            for (int c = 0; c < 3; ++c) {
                const double rel = std::abs(got[c] - expected[c]) / expected[c];
                EXPECT_LT(rel, 0.03) << x << "," << y << " channel " << c << ": " << got[c] << " against " << expected[c];
                sumRelative += rel;
                ++counted;
            }
        }
    EXPECT_GT(counted, 300);
    return counted > 0 ? sumRelative / counted : 1.0;
}

}  // namespace

TEST(ReferenceTest, TheBrdfUnderAPointLightMatchesTheClosedFormPerPixel) {
    EXPECT_LT(closedFormSphereError(false), 0.003) << "mean relative error";  // measured 0.0022 (2,541 pixel channels)
}

TEST(ReferenceTest, AnSdfSphereIsTracedToTheExactSurface) {
    // The same sphere as an SDF: sphere traced, bisected to the surface, its normal the field's gradient. No
    // tessellation, so only the sampling noise is left: measured 0.0022 as for the mesh (the same samples).
    EXPECT_LT(closedFormSphereError(true), 0.003) << "mean relative error";
}



TEST(ReferenceTest, AWhiteFurnaceShowsTheDirectionalAlbedoAndConvergesAsOneOverRootN) {
    struct Case {
        dvec3 baseColor;
        double metallic, roughness;
    };
    for (const Case& c : {Case{dvec3(1.0), 1.0, 0.3}, Case{dvec3(0.5), 0.0, 0.6}, Case{dvec3(0.9, 0.6, 0.3), 1.0, 1.0}}) {
        SCOPED_TRACE(c.roughness);
        const int w = 40, h = 40;
        render::RenderMaterial m;
        m.baseColor = vec4(vec3(c.baseColor), 1.0f);
        m.metallic = float(c.metallic);
        m.roughness = float(c.roughness);
        SphereScene s(w, h, m);
        s.world.environment = sky(vec3(1.0f), vec3(1.0f), vec3(1.0f));
        // Albedo against n.v on a grid, interpolated per pixel.
        std::vector<dvec3> table;
        for (int i = 0; i <= 32; ++i) table.push_back(albedo(std::max(double(i) / 32.0, 1e-3), c.baseColor, c.metallic, c.roughness));
        auto expectedAt = [&](double mu) {
            const double f = mu * 32.0;
            const int i = std::min(int(f), 31);
            return glm::mix(table[std::size_t(i)], table[std::size_t(i) + 1], f - i);
        };
        double rms[2] = {0.0, 0.0}, meanError[2] = {0.0, 0.0}, bias = 0.0;
        const int spps[2] = {4, 64};
        for (int run = 0; run < 2; ++run) {
            reference::ReferenceSettings settings;
            settings.width = w;
            settings.height = h;
            settings.samplesPerPixel = spps[run];
            settings.multipleScattering = false;  // the albedo below is the single-scattering BRDF's
            const auto image = reference::renderReference(s.world, s.assets, settings);
            ASSERT_TRUE(image) << image.error().toString();
            int counted = 0;
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) {
                    dvec3 dir;
                    const auto hit = s.hitAt(x, y, w, h, dir);
                    if (!hit) continue;
                    const double mu = glm::dot(glm::normalize(*hit - s.centre), -dir);
                    if (mu < 0.3) continue;
                    const dvec3 expected = expectedAt(mu);
                    const float* got = pixel(image->radiance, x, y);
                    const float* se = pixel(image->standardError, x, y);
                    for (int k = 0; k < 3; ++k) {
                        const double d = (got[k] - expected[k]) / expected[k];
                        rms[run] += d * d;
                        meanError[run] += se[k] / expected[k];
                        if (run == 1) bias += d;
                        ++counted;
                    }
                }
            rms[run] = std::sqrt(rms[run] / counted);
            meanError[run] /= counted;
            if (run == 1) bias /= counted;
        }
        // Unbiased: the mean error over the sphere is a fraction of a percent (measured -0.26%, -0.09%, -0.33%;
        // pixel averaging and the albedo table's interpolation account for it); the error is what the standard
        // error says (RMS 0.041 / 0.035 / 0.088 against mean standard errors 0.040 / 0.035 / 0.090); and it
        // falls as 1 / sqrt(samples): 3.91x, 3.86x, 4.06x from 4 to 64 (sqrt(16) = 4).
        EXPECT_LT(std::abs(bias), 0.005) << "mean relative error at 64 spp";
        EXPECT_LT(rms[1], 1.2 * meanError[1] + 0.005) << "error against the standard error";
        EXPECT_GT(rms[0] / rms[1], 3.3);
        EXPECT_LT(rms[0] / rms[1], 4.8);
    }
}

TEST(ReferenceTest, WithMultipleScatteringAWhiteMetalReflectsEverythingAtEveryRoughness) {
    for (double roughness : {0.2, 0.6, 1.0}) {
        SCOPED_TRACE(roughness);
        render::RenderMaterial m;
        m.baseColor = vec4(1.0f);
        m.metallic = 1.0f;
        m.roughness = float(roughness);
        SphereScene s(32, 32, m);
        s.world.environment = sky(vec3(1.0f), vec3(1.0f), vec3(1.0f));
        reference::ReferenceSettings settings;
        settings.width = settings.height = 32;
        settings.samplesPerPixel = 64;
        const auto image = reference::renderReference(s.world, s.assets, settings);
        ASSERT_TRUE(image);
        double sum = 0.0;
        int counted = 0;
        for (int y = 0; y < 32; ++y)
            for (int x = 0; x < 32; ++x) {
                dvec3 dir;
                const auto hit = s.hitAt(x, y, 32, 32, dir);
                if (!hit || glm::dot(glm::normalize(*hit - s.centre), -dir) < 0.3) continue;
                sum += pixel(image->radiance, x, y)[1];
                ++counted;
            }
        // Measured 0.998, 0.997, 0.996 (single scattering alone: 0.96, 0.80, 0.60 at n.v near 1).
        std::printf("MEASURE white metal r=%.1f: %.5f\n", roughness, sum / counted);
        EXPECT_NEAR(sum / counted, 1.0, 0.01);
    }
}

TEST(ReferenceTest, ANormalMapTiltsTheShadingNormalAsGltfDefinesIt) {
    // A ground plane seen from straight above, its normal map one constant texel tilting the normal along both
    // tangent-frame axes; a directional light. The centre pixel against the closed form at the tilted
    // normal built from the mesh's own tangent (glTF 2.0, 3.9.3: B = cross(N, T) * w).
    content::AssetCache assets;
    render::RenderWorld world;
    world.camera.projection = render::reversedZInfinitePerspective(0.3f, 1.0f, 0.05f);
    world.camera.view = glm::lookAt(vec3(0.0f), vec3(0.0f, -1.0f, 0.0f), vec3(0, 0, -1));
    const content::MeshData plane = content::makePlane(0.5f, 1);
    const glm::vec4 tangent = plane.tangents.at(0);
    const MeshHandle mesh = assets.addMesh(plane, "plane");
    const std::uint8_t texel[4] = {191, 160, 230, 255};  // tilts along both T and B, so the handedness matters
    content::ImageRgba8 map{2, 2, {}};
    for (int i = 0; i < 4; ++i) map.pixels.insert(map.pixels.end(), texel, texel + 4);
    render::RenderMaterial m;
    m.baseColor = vec4(0.7f, 0.7f, 0.7f, 1.0f);
    m.metallic = 0.0f;
    m.roughness = 0.4f;
    m.normalTexture = assets.addTexture(map, content::ColorSpace::Linear, "tilt");
    world.materials.push_back(m);
    world.draws.push(glm::scale(glm::translate(mat4(1.0f), vec3(0, -3, 0)), vec3(10, 1, 10)), mesh, 0);
    render::LightParams sun;
    sun.kind = render::LightKind::Directional;
    sun.direction = glm::normalize(vec3(0.6f, -1.0f, 0.3f));
    sun.intensity = 5.0f;
    world.lights.push_back(render::makeLight(sun));
    world.lightCastsShadows.push_back(0);
    reference::ReferenceSettings settings;
    settings.width = settings.height = 9;
    settings.samplesPerPixel = 4;
    settings.multipleScattering = false;
    const auto image = reference::renderReference(world, assets, settings);
    ASSERT_TRUE(image) << image.error().toString();
    const dvec3 n(0, 1, 0), t = glm::normalize(dvec3(tangent)), b = glm::cross(n, t) * double(tangent.w);
    const dvec3 tn = dvec3(texel[0], texel[1], texel[2]) / 255.0 * 2.0 - 1.0;
    const dvec3 tilted = glm::normalize(t * tn.x + b * tn.y + n * tn.z);
    const dvec3 l = -glm::normalize(dvec3(sun.direction)), v(0, 1, 0);
    const dvec3 expected = gltfBrdf(tilted, v, l, dvec3(0.7), 0.0, 0.4) * 5.0 * glm::dot(tilted, l);
    const dvec3 flat = gltfBrdf(n, v, l, dvec3(0.7), 0.0, 0.4) * 5.0 * glm::dot(n, l);
    const float* got = pixel(image->radiance, 4, 4);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], expected[c], 0.01 * expected[c]) << c;
    EXPECT_GT(std::abs(expected.x - flat.x), 0.05 * flat.x) << "the map changes the shading measurably";
}

TEST(ReferenceTest, ShadowsFollowCastsShadowsOfLightsMeshesAndSdfShapes) {
    // A unit cube 2 m above a ground plane under a sun travelling along (1, -1, 0): its shadow falls around
    // (2, -10, 0), which the camera above sees past the cube. Direct light only (no environment), so a shadowed
    // ground pixel is black. The cube and the ground are each a mesh or an SDF (a box; the unbounded plane).
    auto groundPixel = [](bool meshCasts, bool lightCasts, bool sdfCube, bool sdfGround) {
        content::AssetCache assets;
        render::RenderWorld world;
        world.camera.projection = render::reversedZInfinitePerspective(0.5f, 1.0f, 0.05f);
        world.camera.view = glm::lookAt(vec3(0.0f), vec3(0.0f, -1.0f, -0.001f), vec3(0, 0, -1));
        render::RenderMaterial grey;
        grey.baseColor = vec4(0.5f, 0.5f, 0.5f, 1.0f);
        grey.metallic = 0.0f;
        world.materials.push_back(grey);
        const mat4 ground = glm::translate(mat4(1.0f), vec3(0, -10, 0)), cube = glm::translate(mat4(1.0f), vec3(0, -8, 0));
        if (sdfGround) addSdfPrimitive(world.sdf, 7, vec3(0.0f), ground, grey);
        else world.draws.push(glm::scale(ground, vec3(20, 1, 20)), assets.addMesh(content::makePlane(0.5f, 1), "plane"), 0);
        if (sdfCube) addSdfPrimitive(world.sdf, 1, vec3(0.5f), cube, grey, meshCasts);
        else world.draws.push(cube, assets.addMesh(content::makeCube(0.5f), "cube"), 0, meshCasts);
        render::LightParams sun;
        sun.kind = render::LightKind::Directional;
        sun.direction = glm::normalize(vec3(1, -1, 0));
        sun.intensity = 10.0f;
        world.lights.push_back(render::makeLight(sun));
        world.lightCastsShadows.push_back(lightCasts ? 1 : 0);
        reference::ReferenceSettings settings;
        settings.width = settings.height = 33;
        settings.samplesPerPixel = 1;
        auto image = reference::renderReference(world, assets, settings);
        EXPECT_TRUE(image);
        const vec4 clip = world.camera.projection * world.camera.view * vec4(2.0f, -10.0f, 0.0f, 1.0f);
        const int x = int((clip.x / clip.w * 0.5f + 0.5f) * 33.0f), y = int((0.5f - clip.y / clip.w * 0.5f) * 33.0f);
        return image ? pixel(image->radiance, x, y)[0] : -1.0f;
    };
    for (const bool sdfCube : {false, true})
        for (const bool sdfGround : {false, true}) {
            SCOPED_TRACE(std::string(sdfCube ? "SDF" : "mesh") + " cube over " + (sdfGround ? "SDF" : "mesh") + " ground");
            EXPECT_EQ(groundPixel(true, true, sdfCube, sdfGround), 0.0f) << "in the cube's shadow";
            // E cos / pi * albedo: 10 lux at 45 degrees on a 0.5 grey Lambertian (F0 0.04 takes a little).
            EXPECT_NEAR(groundPixel(false, true, sdfCube, sdfGround), 10.0 * std::sqrt(0.5) * 0.5 / 3.14159265358979, 0.1) << "castsShadows false casts none";
            EXPECT_GT(groundPixel(true, false, sdfCube, sdfGround), 0.5f) << "a light with castsShadows false is never occluded";
        }
}

TEST(ReferenceTest, TheImageDoesNotDependOnTheThreadCountAndBadSettingsNameTheField) {
    render::RenderMaterial m;
    m.roughness = 0.4f;
    SphereScene s(24, 16, m);
    render::RenderEnvironment env = sky(vec3(0.3f, 0.5f, 1.0f), vec3(1.0f), vec3(0.2f));
    env.sunDirection = glm::normalize(vec3(0.3f, 1.0f, 0.2f));
    env.sunCosRadius = std::cos(0.05f);
    env.sunRadiance = 5e4f;
    s.world.environment = env;
    reference::ReferenceSettings settings;
    settings.width = 24;
    settings.height = 16;
    settings.samplesPerPixel = 8;
    settings.maxBounces = 4;
    core::JobSystem jobs(3);
    const auto one = reference::renderReference(s.world, s.assets, settings);
    const auto many = reference::renderReference(s.world, s.assets, settings, &jobs);
    ASSERT_TRUE(one && many);
    EXPECT_EQ(one->radiance.pixels, many->radiance.pixels);
    for (float v : one->radiance.pixels) ASSERT_TRUE(std::isfinite(v));
    settings.width = 0;
    const auto bad = reference::renderReference(s.world, s.assets, settings);
    ASSERT_FALSE(bad);
    EXPECT_EQ(bad.error().field, "size");
}

TEST(ReferenceTest, TilesMergeBitForBitAndSampleBatchesIntoTheRenderOfTheirSum) {
    render::RenderMaterial m;
    m.roughness = 0.5f;
    SphereScene s(30, 17, m);
    s.world.environment = sky(vec3(0.2f, 0.4f, 1.0f), vec3(1.0f), vec3(0.3f));
    reference::ReferenceSettings settings;
    settings.width = 30;
    settings.height = 17;
    settings.samplesPerPixel = 16;
    const auto whole = reference::renderReference(s.world, s.assets, settings);
    ASSERT_TRUE(whole);
    std::vector<reference::ReferenceImage> tiles;
    for (int t = 0; t < 4; ++t) {
        reference::ReferenceSettings tile = settings;
        tile.tileIndex = t;
        tile.tileCount = 4;
        auto piece = reference::renderReference(s.world, s.assets, tile);
        ASSERT_TRUE(piece);
        tiles.push_back(std::move(*piece));
    }
    const auto merged = reference::mergeReferenceImages(tiles);
    ASSERT_TRUE(merged);
    EXPECT_EQ(merged->radiance.pixels, whole->radiance.pixels);
    EXPECT_EQ(merged->standardError.pixels, whole->standardError.pixels);

    std::vector<reference::ReferenceImage> batches;
    for (int b = 0; b < 2; ++b) {
        reference::ReferenceSettings batch = settings;
        batch.samplesPerPixel = 8;
        batch.firstSample = 8 * b;
        auto piece = reference::renderReference(s.world, s.assets, batch);
        ASSERT_TRUE(piece);
        batches.push_back(std::move(*piece));
    }
    const auto pooled = reference::mergeReferenceImages(batches);
    ASSERT_TRUE(pooled);
    EXPECT_EQ(pooled->samplesPerPixel, 16);
    for (std::size_t i = 0; i < whole->radiance.pixels.size(); ++i) {
        const float a = pooled->radiance.pixels[i], b = whole->radiance.pixels[i];
        ASSERT_NEAR(a, b, 1e-5f * std::max(1.0f, std::abs(b))) << "radiance " << i;
        const float ea = pooled->standardError.pixels[i], eb = whole->standardError.pixels[i];
        ASSERT_NEAR(ea, eb, 1e-3f * std::max(1e-3f, std::abs(eb))) << "standard error (alpha: count) " << i;
    }
    reference::ReferenceImage wrong = batches[1];
    wrong.radiance.width = 31;
    const reference::ReferenceImage mismatched[] = {batches[0], wrong};
    const auto bad = reference::mergeReferenceImages(mismatched);
    ASSERT_FALSE(bad);
    EXPECT_EQ(bad.error().field, "piece 1");
}

TEST(ReferenceTest, TheBlackmanHarrisFilterSpreadsAnEdgeOverTwoPixelsEachSideAndKeepsFlatRegions) {
    // An emissive quad covering the left half of the view exactly to a pixel boundary (column 16 of 32).
    content::AssetCache assets;
    render::RenderWorld world;
    world.camera.projection = render::reversedZInfinitePerspective(0.5f, 4.0f, 0.05f);
    render::RenderMaterial glow;
    glow.baseColor = vec4(0.0f, 0.0f, 0.0f, 1.0f);
    glow.emissive = vec3(1.0f);
    world.materials.push_back(glow);
    // makePlane faces +Y: turned to face the camera (+Z), 20 m wide, its right edge at x = 0.
    const mat4 model = glm::translate(mat4(1.0f), vec3(-10.0f, 0.0f, -5.0f)) * glm::rotate(mat4(1.0f), 1.5707963f, vec3(1, 0, 0)) *
                       glm::scale(mat4(1.0f), vec3(20.0f, 1.0f, 20.0f));
    world.draws.push(model, assets.addMesh(content::makePlane(0.5f, 1), "quad"), 0);
    auto rowOf = [&](reference::PixelFilter filter) {
        reference::ReferenceSettings settings;
        settings.width = 32;
        settings.height = 8;
        settings.samplesPerPixel = 256;
        settings.filter = filter;
        auto image = reference::renderReference(world, assets, settings);
        EXPECT_TRUE(image);
        std::vector<float> row;
        for (int x = 0; x < 32; ++x) row.push_back(image ? pixel(image->radiance, x, 4)[0] : -1.0f);
        return row;
    };
    const std::vector<float> box = rowOf(reference::PixelFilter::Box), bh = rowOf(reference::PixelFilter::BlackmanHarris);
    EXPECT_EQ(box[15], 1.0f);
    EXPECT_EQ(box[16], 0.0f);
    // Two pixels each side of the edge blend; beyond the filter's 2-pixel radius the flat regions are exact.
    EXPECT_EQ(bh[13], 1.0f);
    EXPECT_EQ(bh[18], 0.0f);
    EXPECT_LT(bh[15], 0.99f);
    EXPECT_GT(bh[16], 0.01f);
    EXPECT_GT(bh[15], bh[16]);
    // The window is symmetric: the pixels either side of the edge sum to 1 within the noise of 256 samples.
    EXPECT_NEAR(bh[15] + bh[16], 1.0f, 0.06f);
}

TEST(ReferenceTest, AThinLensBlursAnEdgeIntoTheDiskOfItsCircleOfConfusion) {
    // An emissive half-plane (x >= 0) in front of a black background, seen through the thin lens of an ECS camera
    // (sensor 0.1 m, field of view 0.5 rad: f = 0.196 m; f/1: lens radius 0.098 m) focused at 2 m. Out of focus
    // at 1 m, a point blurs into a disk of radius r |z - zf| / (z zf) / tan(fov / 2) in NDC (3.07 pixels here),
    // so the edge's profile is the disk's edge-spread function (acos(-u) + u sqrt(1 - u^2)) / pi, u = x / R,
    // averaged over each pixel (the box filter). At 2 m the edge stays sharp.
    const int size = 32;
    auto render = [&](float depth) {
        ecs::Registry registry;
        registry.create(ecs::Transform{}, ecs::Camera{0.5f, 0.05f, 1.0f, 1.0f / 60.0f, 100.0f, 0.1f, 2.0f, true});
        ecs::updateWorldTransforms(registry);
        render::ExtractSettings es;
        es.aspect = 1.0f;
        render::RenderWorld world = render::extractRenderWorld(registry, es);
        EXPECT_NEAR(world.camera.lensRadius, 0.5 * 0.1 / std::tan(0.25) / 2.0, 1e-6) << "f / (2 N)";
        content::AssetCache assets;
        render::RenderMaterial glow;
        glow.baseColor = vec4(0.0f, 0.0f, 0.0f, 1.0f);
        glow.emissive = vec3(1.0f);
        world.materials.push_back(glow);
        // The plane's +Y normal turned towards the camera, its left edge on x = 0.
        const mat4 model = glm::translate(mat4(1.0f), vec3(2.0f, 0.0f, -depth)) * glm::rotate(mat4(1.0f), 1.5707963f, vec3(1, 0, 0)) *
                           glm::scale(mat4(1.0f), vec3(4.0f));
        world.draws.push(model, assets.addMesh(content::makePlane(0.5f, 1), "plane"), 0);
        reference::ReferenceSettings settings;
        settings.width = settings.height = size;
        settings.samplesPerPixel = 1024;
        core::JobSystem jobs(2);
        auto image = reference::renderReference(world, assets, settings, &jobs);
        EXPECT_TRUE(image) << image.error().toString();
        return image ? image->radiance : content::ImageRgbaF{};
    };
    const content::ImageRgbaF blurred = render(1.0f), sharp = render(2.0f);
    ASSERT_EQ(blurred.width, size);
    ASSERT_EQ(sharp.width, size);
    const double radius = 0.5 * 0.1 / std::tan(0.25) / 2.0 * (2.0 - 1.0) / (1.0 * 2.0) / std::tan(0.25);  // NDC
    auto edgeSpread = [&](double ndc) {
        const double u = std::clamp(ndc / radius, -1.0, 1.0);
        return (std::acos(-u) + u * std::sqrt(1.0 - u * u)) / 3.14159265358979;
    };
    double sumError = 0.0;
    int blurredColumns = 0;
    for (int x = 0; x < size; ++x) {
        double expected = 0.0;
        for (int i = 0; i < 64; ++i) expected += edgeSpread(((x + (i + 0.5) / 64.0) / size) * 2.0 - 1.0) / 64.0;
        const int y = size / 2;
        const double got = pixel(blurred, x, y)[0];
        EXPECT_NEAR(got, expected, 0.05) << "column " << x;
        sumError += std::abs(got - expected);
        if (expected > 0.01 && expected < 0.99) ++blurredColumns;
        const float s = pixel(sharp, x, y)[0];
        EXPECT_EQ(s, x < size / 2 ? 0.0f : 1.0f) << "in focus, column " << x;
    }
    EXPECT_GE(blurredColumns, 5) << "the blur spans the circle of confusion's 6 pixels";
    // Measured 0.0019 (a radius 20% off reads 0.0081).
    EXPECT_LT(sumError / size, 0.004) << "mean absolute error against the edge-spread function";
}

TEST(ReferenceTest, TheExpectedRelativeRmseIsTheStandardErrorAsFacetCompareWouldWeighIt) {
    // Two sampled pixels (radiance 1 with standard error 0.1; radiance 0 with 0.01) and one another tile left
    // unsampled: sqrt(mean(0.01 / 1.01 x 3, 1e-4 / 0.01 x 3)), the unsampled pixel not counted.
    reference::ReferenceImage image;
    image.radiance = {3, 1, {1, 1, 1, 1, 0, 0, 0, 1, 5, 5, 5, 0}};
    image.standardError = {3, 1, {0.1f, 0.1f, 0.1f, 64, 0.01f, 0.01f, 0.01f, 64, 9, 9, 9, 0}};
    const double want = std::sqrt((3.0 * 0.1f * 0.1f / 1.01 + 3.0 * 0.01f * 0.01f / 0.01) / 6.0);
    EXPECT_NEAR(reference::expectedRelativeRmse(image), want, 1e-9);
    EXPECT_EQ(reference::expectedRelativeRmse(reference::ReferenceImage{}), 0.0);
}

TEST(ReferenceTest, AnInfiniteDiffusePlaneUnderAUniformSkyShowsItsDirectionalAlbedo) {
    // The unbounded SDF plane y = -1 seen from the origin, pitched down, under a uniform sky of radiance 1: the
    // plane sees only sky above it, so at every n.v it reflects its directional albedo (the test's quadrature),
    // out to grazing angles near the horizon; the sky above the horizon reads 1. Per pixel within its standard
    // error (the albedo taken at the pixel's centre), over the plane within 0.5%.
    const int w = 64, h = 48;
    render::RenderMaterial grey;
    grey.baseColor = vec4(0.5f, 0.5f, 0.5f, 1.0f);
    grey.metallic = 0.0f;
    grey.roughness = 0.5f;
    content::AssetCache assets;
    render::RenderWorld world;
    world.camera.projection = render::reversedZInfinitePerspective(1.0f, float(w) / float(h), 0.05f);
    world.camera.view = glm::rotate(mat4(1.0f), 0.45f, vec3(1, 0, 0));  // looking down by 0.45 rad
    addSdfPrimitive(world.sdf, 7, vec3(0.0f), glm::translate(mat4(1.0f), vec3(0, -1, 0)), grey);
    world.environment = sky(vec3(1.0f), vec3(1.0f), vec3(1.0f));
    reference::ReferenceSettings settings;
    settings.width = w;
    settings.height = h;
    settings.samplesPerPixel = 64;
    settings.multipleScattering = false;
    core::JobSystem jobs(2);
    const auto image = reference::renderReference(world, assets, settings, &jobs);
    ASSERT_TRUE(image) << image.error().toString();
    std::vector<dvec3> table;
    for (int i = 0; i <= 32; ++i) table.push_back(albedo(std::max(double(i) / 32.0, 1e-3), dvec3(0.5), 0.0, 0.5));
    const glm::dmat3 toWorld = glm::transpose(glm::dmat3(world.camera.view));
    const double sx = 1.0 / world.camera.projection[0][0], sy = 1.0 / world.camera.projection[1][1];
    double sumError = 0.0;
    int plane = 0, skyPixels = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            // The pixel's centre and its corners all on the plane at n.v >= 0.1, or all on the sky.
            double mu[5];
            int onPlane = 0;
            const double offsets[5][2] = {{0.5, 0.5}, {0.0, 0.0}, {1.0, 0.0}, {0.0, 1.0}, {1.0, 1.0}};
            for (int k = 0; k < 5; ++k) {
                const dvec3 d = glm::normalize(toWorld * dvec3(((x + offsets[k][0]) / w * 2.0 - 1.0) * sx, (1.0 - (y + offsets[k][1]) / h * 2.0) * sy, -1.0));
                mu[k] = -d.y;
                onPlane += d.y < 0.0 ? 1 : 0;
            }
            const float* got = pixel(image->radiance, x, y);
            if (onPlane == 0) {
                EXPECT_NEAR(got[0], 1.0f, 1e-6f) << "sky at " << x << "," << y;
                ++skyPixels;
                continue;
            }
            if (onPlane < 5 || *std::min_element(mu, mu + 5) < 0.1) continue;
            const double f = mu[0] * 32.0;
            const int i = std::min(int(f), 31);
            const double expected = glm::mix(table[std::size_t(i)], table[std::size_t(i) + 1], f - i).x;
            EXPECT_NEAR(got[0], expected, 5.0 * pixel(image->standardError, x, y)[0] + 0.01 * expected) << x << "," << y << " at n.v " << mu[0];
            sumError += (got[0] - expected) / expected;
            ++plane;
        }
    ASSERT_GT(plane, 1000);
    ASSERT_GT(skyPixels, 100);
    // Every pixel finite, and none a firefly: the brightest plane pixel within 10% of the brightest albedo.
    for (std::size_t i = 0; i < image->radiance.pixels.size(); ++i) ASSERT_TRUE(std::isfinite(image->radiance.pixels[i]));
    float brightest = 0.0f;
    for (int y = h / 2; y < h; ++y)
        for (int x = 0; x < w; ++x) brightest = std::max(brightest, pixel(image->radiance, x, y)[0]);
    EXPECT_LT(brightest, 1.1 * std::max(table.front().x, table.back().x)) << "fireflies";
    EXPECT_LT(std::abs(sumError / plane), 0.005) << "mean signed error over the plane";  // measured +0.03%
}

TEST(ReferenceTest, AMirrorSphereShowsTheEnvironmentInTheReflectedDirection) {
    // A white metal at roughness 0 (F = 1, the lobe clamped to alpha 0.002) under the procedural sky's gradient,
    // mix(zenith, horizon, (1 - y)^4) above the horizon and the horizon colour below (ground = horizon): each
    // pixel is the sky in the reflected direction, averaged over the pixel (8x8 points of the analytic sphere).
    // The tracer's box filter takes 64 random points: each pixel agrees within its standard error, and the
    // sphere as a whole within 0.3%.
    const int w = 48, h = 48;
    render::RenderMaterial mirror;
    mirror.baseColor = vec4(1.0f);
    mirror.metallic = 1.0f;
    mirror.roughness = 0.0f;
    SphereScene s(w, h, mirror, true);
    const vec3 zenith(0.2f, 0.4f, 1.0f), horizon(1.0f, 0.9f, 0.7f);
    s.world.environment = sky(zenith, horizon, horizon);
    reference::ReferenceSettings settings;
    settings.width = w;
    settings.height = h;
    settings.samplesPerPixel = 64;
    settings.multipleScattering = false;
    const auto image = reference::renderReference(s.world, s.assets, settings);
    ASSERT_TRUE(image) << image.error().toString();
    auto skyAt = [&](const dvec3& e) {
        return e.y >= 0.0 ? glm::mix(dvec3(zenith), dvec3(horizon), std::pow(1.0 - e.y, 4.0)) : dvec3(horizon);
    };
    double ratio = 0.0;
    int counted = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            dvec3 sum(0.0);
            bool inside = true;
            for (int j = 0; j < 8 && inside; ++j)
                for (int i = 0; i < 8 && inside; ++i) {
                    dvec3 dir;
                    const auto hit = s.hitAt(x, y, w, h, dir, (i + 0.5) / 8.0, (j + 0.5) / 8.0);
                    if (!hit) {
                        inside = false;
                        break;
                    }
                    const dvec3 n = glm::normalize(*hit - s.centre);
                    if (glm::dot(n, -dir) < 0.3) inside = false;
                    sum += skyAt(glm::reflect(dir, n));
                }
            if (!inside) continue;
            const dvec3 expected = sum / 64.0;
            const float* got = pixel(image->radiance, x, y);
            const float* se = pixel(image->standardError, x, y);
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(got[c], expected[c], 5.0 * se[c] + 0.003 * expected[c]) << x << "," << y << " channel " << c;
            ratio += got[2] / expected[2];
            ++counted;
        }
    ASSERT_GT(counted, 400);
    // Measured 0.9999 (0.9993 when 5% of a metal's samples went to a cosine lobe of zero weight).
    EXPECT_NEAR(ratio / counted, 1.0, 0.003) << "mean of the pixels' ratios";
}

TEST(ReferenceTest, APreviewFollowsEveryPassAndConvergesToTheFinalImage) {
    // 32 samples in passes of 2: 15 previews before the final image, each with the samples taken so far; the
    // last one within the final image's noise of it.
    render::RenderMaterial m;
    m.baseColor = vec4(0.8f, 0.5f, 0.3f, 1.0f);
    m.metallic = 0.0f;
    SphereScene s(24, 24, m);
    s.world.environment = sky(vec3(1.0f), vec3(0.8f), vec3(0.3f));
    reference::ReferenceSettings settings;
    settings.width = settings.height = 24;
    settings.samplesPerPixel = 32;
    std::vector<int> taken;
    content::ImageRgbaF last;
    settings.onPass = [&](const reference::ReferenceImage& preview) {
        taken.push_back(preview.samplesPerPixel);
        EXPECT_EQ(preview.radiance.width, 24);
        last = preview.radiance;
    };
    const auto image = reference::renderReference(s.world, s.assets, settings);
    ASSERT_TRUE(image) << image.error().toString();
    ASSERT_EQ(taken.size(), 15u);
    for (std::size_t i = 0; i < taken.size(); ++i) EXPECT_EQ(taken[i], int(2 * (i + 1)));
    double difference = 0.0, total = 0.0;
    for (std::size_t i = 0; i < last.pixels.size(); i += 4) {
        difference += std::abs(last.pixels[i] - image->radiance.pixels[i]);
        total += image->radiance.pixels[i];
    }
    EXPECT_LT(difference / total, 0.05) << "30 of the final 32 samples";
}

TEST(ReferenceTest, ACoarseSmoothMeshShowsTheSmoothTerminator) {
    // The built-in sphere's tessellation (64 x 32) under a shadow-casting point light from the side: in the band
    // where the analytic sphere's n.l is 0.02-0.2, light arrives wherever the shading normal faces it and shadow
    // rays leave from the shading point, so no pixel goes black where the analytic (SDF) sphere is lit; the band
    // as a whole within 2% of the analytic sphere's. Lighting only facets that face the light had left 16 of
    // these pixels black in facet-wide steps.
    const int size = 128;
    render::RenderMaterial grey;
    grey.baseColor = vec4(0.8f, 0.8f, 0.8f, 1.0f);
    grey.metallic = 0.0f;
    grey.roughness = 0.6f;
    auto render = [&](bool asSdf) {
        SphereScene s(size, size, grey, asSdf, 64);
        s.addPointLight(vec3(4.0f, 0.5f, -3.5f), 50.0f);
        reference::ReferenceSettings settings;
        settings.width = settings.height = size;
        settings.samplesPerPixel = 16;
        core::JobSystem jobs(2);
        auto image = reference::renderReference(s.world, s.assets, settings, &jobs);
        EXPECT_TRUE(image);
        return image ? image->radiance : content::ImageRgbaF{};
    };
    const content::ImageRgbaF mesh = render(false), smooth = render(true);
    ASSERT_EQ(mesh.width, size);
    ASSERT_EQ(smooth.width, size);
    SphereScene geometry(size, size, grey);
    int band = 0, black = 0;
    double meshSum = 0.0, smoothSum = 0.0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            dvec3 dir;
            const auto hit = geometry.hitAt(x, y, size, size, dir);
            if (!hit) continue;
            const dvec3 n = glm::normalize(*hit - geometry.centre);
            const double nl = glm::dot(n, glm::normalize(dvec3(4.0, 0.5, -3.5) - *hit));
            if (nl < 0.02 || nl > 0.2 || glm::dot(n, -dir) < 0.2) continue;
            ++band;
            black += pixel(mesh, x, y)[0] < 1e-4f ? 1 : 0;
            meshSum += pixel(mesh, x, y)[0];
            smoothSum += pixel(smooth, x, y)[0];
        }
    ASSERT_GT(band, 500);
    EXPECT_EQ(black, 0) << "of " << band;
    EXPECT_NEAR(meshSum / smoothSum, 1.0, 0.02);  // measured 1.008
}
