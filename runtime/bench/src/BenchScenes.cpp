#include <cmath>
#include <algorithm>
#include <limits>
#include <random>

#include <facet/content/ProceduralMesh.hpp>
#include <facet/content/ProceduralTexture.hpp>
#include <facet/render/TonemapReference.hpp>
#include <facet/ecs/Components.hpp>
#include <facet/bench/BenchScenes.hpp>

namespace facet::bench {

using runtime::Engine;

void buildLightField(Engine& engine, int lights, std::uint32_t seed) {
    auto& r = engine.registry();
    r.create(ecs::Name{"Camera"}, ecs::Transform{vec3(0, 6, 14), glm::angleAxis(-0.45f, vec3(1, 0, 0))},
             ecs::Camera{0.9f, 0.1f, 2.0f, 1.0f / 60.0f, 100.0f});
    ecs::Material ground;
    ground.metallic = 0.0f;
    ground.roughness = 0.6f;
    r.create(ecs::Name{"Ground"}, ecs::Transform{vec3(0), quat(1, 0, 0, 0), vec3(40, 1, 40)},
             ecs::MeshRenderer{*engine.assets().loadMesh("builtin:plane", {})}, ground);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    ecs::Material box = ground;
    box.roughness = 0.3f;
    for (int i = 0; i < 40; ++i)
        r.create(ecs::Transform{vec3(u(rng) * 12, 0.5f, u(rng) * 12 - 2)}, ecs::MeshRenderer{*engine.assets().loadMesh("builtin:cube", {})}, box);
    const float rangeScale = std::sqrt(1024.0f / float(std::max(lights, 1)));
    for (int i = 0; i < lights; ++i) {
        ecs::Light l;
        l.type = i % 3 == 0 ? ecs::LightType::Spot : ecs::LightType::Point;
        l.color = vec3(0.5f + 0.5f * u(rng), 0.5f + 0.5f * u(rng), 0.5f + 0.5f * u(rng));
        l.range = (1.5f + u(rng)) * rangeScale;
        l.intensity = (2.0f + 2.0f * u(rng)) * rangeScale * rangeScale;  // same illuminance at the same fraction of range
        l.outerConeAngle = 0.6f;
        l.castsShadows = false;  // the field measures light culling; `facet bench shadows` measures shadows
        r.create(ecs::Transform{vec3(u(rng) * 14, 0.6f + 0.5f * u(rng), u(rng) * 14 - 2), glm::angleAxis(-1.3f, vec3(1, 0, 0))}, l);
    }
}

std::size_t buildShadowField(Engine& engine, int lights, int grid, int segments) {
    auto& r = engine.registry();
    const float extent = 1.5f * float(grid);
    r.create(ecs::Name{"Camera"}, ecs::Transform{vec3(0, 0.45f * extent, 0.75f * extent), glm::angleAxis(-0.55f, vec3(1, 0, 0))},
             ecs::Camera{0.9f, 0.1f, 2.0f, 1.0f / 60.0f, 400.0f});
    ecs::Material ground;
    ground.metallic = 0.0f;
    ground.roughness = 0.7f;
    r.create(ecs::Name{"Ground"}, ecs::Transform{vec3(0), quat(1, 0, 0, 0), vec3(2.0f * extent, 1, 2.0f * extent)},
             ecs::MeshRenderer{*engine.assets().loadMesh("builtin:plane", {}), false}, ground);
    content::MeshData sphere = content::makeUvSphere(0.5f, segments, std::max(segments / 2, 2));
    const std::size_t trianglesPerSphere = sphere.triangleCount();
    const MeshHandle mesh = engine.assets().addMesh(std::move(sphere), "bench:shadow-sphere");
    ecs::Material ball = ground;
    ball.roughness = 0.4f;
    for (int z = 0; z < grid; ++z)
        for (int x = 0; x < grid; ++x)
            r.create(ecs::Transform{vec3((float(x) - 0.5f * float(grid - 1)) * 1.5f, 0.6f, (float(z) - 0.5f * float(grid - 1)) * 1.5f)},
                     ecs::MeshRenderer{mesh}, ball);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (int i = 0; i < lights; ++i) {
        ecs::Light l;
        l.type = i % 4 == 3 ? ecs::LightType::Spot : ecs::LightType::Point;
        l.color = vec3(0.6f + 0.4f * u(rng), 0.6f + 0.4f * u(rng), 0.6f + 0.4f * u(rng));
        l.range = 8.0f;
        l.intensity = 60.0f;
        l.outerConeAngle = 0.8f;
        r.create(ecs::Transform{vec3(u(rng) * 0.4f * extent, 4.0f + 2.0f * u(rng), u(rng) * 0.4f * extent),
                                glm::angleAxis(-1.4f, vec3(1, 0, 0))}, l);
    }
    return trianglesPerSphere * std::size_t(grid) * std::size_t(grid);
}

void buildDrawField(Engine& engine, int count, std::uint32_t seed, bool tiles) {
    auto& r = engine.registry();
    const int side = std::max(1, int(std::ceil(std::sqrt(float(count)))));
    const float spacing = 1.5f, extent = spacing * float(side);
    r.create(ecs::Name{"Camera"}, ecs::Transform{vec3(0, 0.55f * extent, 0.8f * extent), glm::angleAxis(-0.6f, vec3(1, 0, 0))},
             ecs::Camera{0.9f, 0.1f, 2.0f, 1.0f / 60.0f, 100.0f});
    ecs::Light sun;
    sun.type = ecs::LightType::Directional;
    sun.intensity = 3.0f;
    sun.castsShadows = false;  // submission, not shadows (`facet bench shadows`)
    r.create(ecs::Name{"Sun"}, ecs::Transform{vec3(0), glm::angleAxis(-0.9f, vec3(1, 0.3f, 0))}, sun);
    const MeshHandle mesh = tiles ? engine.assets().addMesh(content::makePlane(0.5f, 1), "bench:tile")
                                  : *engine.assets().loadMesh("builtin:cube", {});
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (int i = 0; i < count; ++i) {
        const int x = i % side, z = i / side;
        ecs::Material m;
        m.baseColorFactor = vec4(0.2f + 0.8f * u(rng), 0.2f + 0.8f * u(rng), 0.2f + 0.8f * u(rng), 1.0f);
        m.roughness = 0.2f + 0.8f * u(rng);
        m.metallic = u(rng) < 0.3f ? 1.0f : 0.0f;
        const vec3 at((float(x) - 0.5f * float(side - 1)) * spacing, 0.5f, (float(z) - 0.5f * float(side - 1)) * spacing);
        r.create(ecs::Transform{at, glm::angleAxis(u(rng) * 6.2831853f, vec3(0, 1, 0))}, ecs::MeshRenderer{mesh}, m);
    }
}

void buildDepthOfFieldEdge(runtime::Engine& engine, float depth, bool depthOfField, float focus, float background, float scale) {
    auto& r = engine.registry();
    depth *= scale;
    focus *= scale;
    background *= scale;
    r.create(ecs::Transform{}, ecs::Camera{0.5f, 0.05f * scale, 1.0f, 1.0f / 60.0f, 100.0f, 0.1f, focus, depthOfField});
    ecs::Material glow;
    glow.baseColorFactor = vec4(0.0f, 0.0f, 0.0f, 1.0f);
    glow.metallic = 0.0f;
    glow.emissive = background > 0.0f ? vec3(1.0f, 0.0f, 0.0f) : vec3(1.0f);
    const MeshHandle plane = engine.assets().addMesh(content::makePlane(0.5f, 1), "bench:dof-plane");
    // The plane's +Y normal turned towards the camera, its left edge on x = 0.
    const quat facing = glm::angleAxis(1.5707963f, vec3(1, 0, 0));
    r.create(ecs::Transform{vec3(2.0f * scale, 0.0f, -depth), facing, vec3(4.0f * scale)}, ecs::MeshRenderer{plane, false}, glow);
    if (background > 0.0f) {
        glow.emissive = vec3(0.0f, 1.0f, 0.0f);
        r.create(ecs::Transform{vec3(0.0f, 0.0f, -background), facing, vec3(4.0f * background)}, ecs::MeshRenderer{plane, false}, glow);
    }
}

void buildNormalMappedFloor(runtime::Engine& engine, ecs::AntiAliasing antiAliasing) {
    auto& r = engine.registry();
    ecs::Camera camera{0.8f};
    camera.antiAliasing = antiAliasing;
    camera.shutter = 1.0f / 30.0f;
    r.create(ecs::Transform{vec3(0.0f, 1.2f, 0.0f), glm::angleAxis(-0.5f, vec3(1, 0, 0))}, camera);
    content::ProceduralTexture bumps;
    bumps.pattern = content::ProceduralTexture::Pattern::Noise;
    bumps.resolution = 1024;
    bumps.scale = 128.0f;
    bumps.low = vec4(0.35f, 0.5f, 1.0f, 1.0f);  // tangent-space normals (2 c - 1): x from -0.3 to 0.3, z up
    bumps.high = vec4(0.65f, 0.5f, 1.0f, 1.0f);
    ecs::Material metal;
    metal.baseColorFactor = vec4(0.95f, 0.93f, 0.88f, 1.0f);
    metal.metallic = 1.0f;
    metal.roughness = 0.15f;
    if (auto normal = engine.assets().proceduralTexture(bumps, content::ColorSpace::Linear, "bench:aa-bumps")) metal.normalTexture = *normal;
    const MeshHandle plane = engine.assets().addMesh(content::makePlane(2.0f, 1), "bench:aa-floor");
    r.create(ecs::Transform{vec3(0.0f, 0.0f, -2.5f)}, ecs::MeshRenderer{plane, false}, metal);
    ecs::Light light;
    light.intensity = 400.0f;
    light.castsShadows = false;
    r.create(ecs::Transform{vec3(0.0f, 1.0f, -5.0f)}, light);
    ecs::Environment sky;
    sky.intensity = 0.5f;
    r.create(sky);
}

void buildGlareSources(runtime::Engine& engine, float bloom, std::span<const GlareSource> sources) {
    auto& r = engine.registry();
    ecs::Camera camera{kGlareFov};
    camera.bloom = bloom;
    r.create(ecs::Transform{}, camera);
    const MeshHandle plane = engine.assets().addMesh(content::makePlane(0.5f, 1), "bench:glare-plane");
    for (const GlareSource& s : sources) {
        ecs::Material glow;
        glow.baseColorFactor = vec4(0.0f, 0.0f, 0.0f, 1.0f);
        glow.emissive = vec3(1.0f, 0.8f, 0.6f);
        glow.emissiveStrength = s.nits;
        r.create(ecs::Transform{vec3(s.centre, -2.0f), glm::angleAxis(1.5707963f, vec3(1, 0, 0)), vec3(s.size)}, ecs::MeshRenderer{plane, false}, glow);
    }
}

double glareError(const content::ImageRgbaF& image, const content::ImageRgbaF& reference, const content::ImageRgbaF& without) {
    double error = 0.0, glare = 0.0;
    for (std::size_t i = 0; i < reference.pixels.size(); ++i) {
        if (i % 4 == 3) continue;
        error += std::abs(double(image.pixels[i]) - double(reference.pixels[i]));
        glare += std::abs(double(reference.pixels[i]) - double(without.pixels[i]));
    }
    return glare > 0.0 ? error / glare : std::numeric_limits<double>::quiet_NaN();
}

namespace {
// The reflection scene's camera and spheres (buildReflectionScene, reflectionSceneFloorPixel).
constexpr float kReflectionFov = 0.8f, kReflectionPitch = -0.22f;
const vec3 kReflectionCamera(0.0f, 1.3f, 5.0f);
struct Ball {
    vec3 centre;
    float radius;
    vec3 colour;
};
const Ball kBalls[] = {{vec3(-1.2f, 0.5f, 0.0f), 0.5f, vec3(0.8f, 0.1f, 0.08f)},
                       {vec3(0.35f, 0.35f, 1.0f), 0.35f, vec3(0.8f, 0.8f, 0.8f)},
                       {vec3(1.4f, 0.45f, -0.8f), 0.45f, vec3(0.1f, 0.7f, 0.15f)}};
}  // namespace

// The camera ray through pixel (x, y)'s centre (world space, unit direction).
vec3 reflectionSceneRay(const ReflectionScene& scene, int x, int y, int width, int height) {
    const float tanHalf = std::tan(kReflectionFov * 0.5f), aspect = float(width) / float(height);
    const vec3 view((2.0f * (float(x) + 0.5f) / float(width) - 1.0f) * tanHalf * aspect,
                    (1.0f - 2.0f * (float(y) + 0.5f) / float(height)) * tanHalf, -1.0f);
    return glm::normalize(glm::angleAxis(scene.yaw, vec3(0, 1, 0)) * glm::angleAxis(kReflectionPitch, vec3(1, 0, 0)) * view);
}

// The nearest distance along the ray o + t d at which it meets a sphere (or the pole), or infinity.
float nearestBall(const ReflectionScene& scene, const vec3& o, const vec3& d) {
    float nearest = std::numeric_limits<float>::infinity();
    if (scene.pole) {  // the slab test against the pole's box, 0.17 .. 0.23 x 0 .. 1.2 x 0.47 .. 0.53
        const vec3 lo = vec3(0.17f, 0.0f, 0.47f) * scene.scale, hi = vec3(0.23f, 1.2f, 0.53f) * scene.scale;
        float t0 = 0.0f, t1 = std::numeric_limits<float>::infinity();
        for (int a = 0; a < 3; ++a) {
            if (std::abs(d[a]) < 1e-12f) {
                if (o[a] < lo[a] || o[a] > hi[a]) return nearest;
                continue;
            }
            float ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
            if (ta > tb) std::swap(ta, tb);
            t0 = std::max(t0, ta);
            t1 = std::min(t1, tb);
        }
        return t0 <= t1 && t0 > 0.0f ? t0 : nearest;
    }
    for (const Ball& b : kBalls) {
        const vec3 oc = o - b.centre * scene.scale;
        const float r = b.radius * scene.scale;
        const float half = glm::dot(oc, d), c = glm::dot(oc, oc) - r * r;
        if (half * half - c >= 0.0f && -half - std::sqrt(half * half - c) > 0.0f) nearest = std::min(nearest, -half - std::sqrt(half * half - c));
    }
    return nearest;
}

bool reflectionSceneFloorPixel(const ReflectionScene& scene, int x, int y, int width, int height) {
    const vec3 d = reflectionSceneRay(scene, x, y, width, height);
    const vec3 o = kReflectionCamera * scene.scale;
    if (d.y >= 0.0f) return false;
    const float tFloor = -o.y / d.y;
    if (nearestBall(scene, o, d) < tFloor) return false;
    return tFloor < 20.0f * scene.scale;  // the mesh floor's half extent along the view
}

bool reflectionSceneMirrorHit(const ReflectionScene& scene, int x, int y, int width, int height) {
    if (!reflectionSceneFloorPixel(scene, x, y, width, height)) return false;
    const vec3 d = reflectionSceneRay(scene, x, y, width, height);
    const vec3 o = kReflectionCamera * scene.scale;
    const vec3 onFloor = o + d * (-o.y / d.y);
    return std::isfinite(nearestBall(scene, onFloor, vec3(d.x, -d.y, d.z)));
}

double reflectionSceneFloorError(const ReflectionScene& scene, const content::ImageRgbaF& image, const content::ImageRgbaF& reference,
                                 const std::function<bool(int x, int y)>& include) {
    if (image.pixels.size() != reference.pixels.size() || image.pixels.empty()) return -1.0;
    double error = 0.0, total = 0.0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            if (!reflectionSceneFloorPixel(scene, x, y, image.width, image.height) || (include && !include(x, y))) continue;
            const std::size_t i = 4 * (std::size_t(y) * std::size_t(image.width) + std::size_t(x));
            for (std::size_t c = 0; c < 3; ++c) {
                error += std::abs(double(image.pixels[i + c]) - double(reference.pixels[i + c]));
                total += double(reference.pixels[i + c]);
            }
        }
    return total > 0.0 ? error / total : -1.0;
}

void buildReflectionScene(runtime::Engine& engine, const ReflectionScene& scene) {
    auto& r = engine.registry();
    const float k = scene.scale;
    ecs::Camera camera{kReflectionFov, 0.05f * k, 4.0f, 0.01f, 100.0f};
    camera.screenSpaceReflections = true;
    r.create(ecs::Name{"Camera"},
             ecs::Transform{kReflectionCamera * k, glm::angleAxis(scene.yaw, vec3(0, 1, 0)) * glm::angleAxis(kReflectionPitch, vec3(1, 0, 0))}, camera);
    const MeshHandle sphere = *engine.assets().loadMesh("builtin:sphere", {});
    if (!scene.mirrored) {
        ecs::Material floor;
        floor.baseColorFactor = vec4(0.95f, 0.95f, 0.95f, 1.0f);
        floor.metallic = 1.0f;
        floor.roughness = scene.roughness;
        if (scene.sdfFloor) {
            ecs::SdfShape plane;
            plane.primitive = ecs::SdfPrimitive::Plane;
            r.create(ecs::Name{"Floor"}, ecs::Transform{}, plane, floor);
        } else {
            r.create(ecs::Name{"Floor"}, ecs::Transform{vec3(0.0f), quat(1, 0, 0, 0), vec3(40.0f * k, 1.0f, 40.0f * k)},
                     ecs::MeshRenderer{*engine.assets().loadMesh("builtin:plane", {})}, floor);
        }
    }
    const vec3 glow[] = {vec3(1.0f, 0.0f, 0.0f), vec3(0.0f, 1.0f, 0.0f), vec3(0.0f, 0.0f, 1.0f)};
    if (scene.pole) {
        ecs::Material m;
        m.baseColorFactor = vec4(0.0f, 0.0f, 0.0f, 1.0f);
        m.emissive = glow[1];
        m.emissiveStrength = 1000.0f;
        const float y = scene.mirrored ? -0.6f : 0.6f;
        r.create(ecs::Transform{vec3(0.2f, y, 0.5f) * k, quat(1, 0, 0, 0), vec3(0.06f, 1.2f, 0.06f) * k},
                 ecs::MeshRenderer{*engine.assets().loadMesh("builtin:cube", {})}, m);
    }
    for (int i = 0; i < 3 && !scene.pole; ++i) {
        ecs::Material m;
        m.metallic = 0.0f;
        m.roughness = 0.5f;
        m.baseColorFactor = scene.lit ? vec4(kBalls[i].colour, 1.0f) : vec4(0.0f, 0.0f, 0.0f, 1.0f);
        if (!scene.lit) {
            m.emissive = glow[i];
            m.emissiveStrength = 1000.0f;
        }
        vec3 centre = kBalls[i].centre;
        if (scene.mirrored) centre.y = -centre.y;
        if (scene.sdfSpheres) {
            ecs::SdfShape ball;
            ball.primitive = ecs::SdfPrimitive::Sphere;
            ball.size = vec3(kBalls[i].radius * k);
            r.create(ecs::Transform{centre * k}, ball, m);
        } else {
            r.create(ecs::Transform{centre * k, quat(1, 0, 0, 0), vec3(kBalls[i].radius * k)}, ecs::MeshRenderer{sphere}, m);
        }
    }
    if (scene.lit) {
        ecs::Light sun;
        sun.type = ecs::LightType::Directional;
        sun.intensity = 4000.0f;
        r.create(ecs::Name{"Sun"}, ecs::Transform{vec3(0.0f), glm::normalize(quat(0.85f, -0.42f, 0.3f, 0.1f))}, sun);
        ecs::Environment sky;
        sky.intensity = 1500.0f;
        r.create(ecs::Name{"Sky"}, sky);
    }
}

ecs::Entity buildAntiAliasingScene(runtime::Engine& engine, ecs::AntiAliasing antiAliasing, const AntiAliasingScene& scene) {
    auto& r = engine.registry();
    ecs::Camera camera{0.8f};
    camera.antiAliasing = antiAliasing;
    r.create(ecs::Transform{vec3(0.0f), glm::angleAxis(scene.cameraYaw, vec3(0, 1, 0))}, camera);
    ecs::Material glow;
    glow.baseColorFactor = vec4(0.0f, 0.0f, 0.0f, 1.0f);
    glow.metallic = 0.0f;
    glow.emissive = vec3(1.0f);
    glow.emissiveStrength = 40.0f;
    const MeshHandle plane = engine.assets().addMesh(content::makePlane(0.5f, 1), "bench:aa-plane");
    const quat facing = glm::angleAxis(1.5707963f, vec3(1, 0, 0));
    if (scene.subpixelLights) {
        // 13 x 7 lights 42 cm apart over the whole view (most of them beside the square), each row and column
        // shifted a little so that they sit at every sub-pixel position.
        ecs::Material light = glow;
        light.emissiveStrength = 2000.0f;
        for (int j = -3; j <= 3; ++j)
            for (int i = -6; i <= 6; ++i)
                r.create(ecs::Transform{vec3(0.42f * float(i) + 0.031f * float(j), 0.42f * float(j) + 0.017f * float(i), -4.0f), facing, vec3(0.02f)},
                         ecs::MeshRenderer{plane, false}, light);
    } else if (scene.bars) {
        // The bars: 1 cm x 3 m, 12 cm apart, tilted 0.1 rad so that they cross pixel rows too.
        ecs::Material bar = glow;
        bar.emissiveStrength = 20.0f;
        for (int i = -12; i <= 12; ++i)
            r.create(ecs::Transform{vec3(0.12f * float(i), 0.0f, -4.0f), glm::angleAxis(0.1f, vec3(0, 0, 1)) * facing, vec3(0.01f, 1.0f, 3.0f)},
                     ecs::MeshRenderer{plane, false}, bar);
    }
    if (scene.sdfSquare) {
        ecs::SdfShape box;
        box.primitive = ecs::SdfPrimitive::Box;
        box.size = vec3(0.45f, 0.45f, 0.005f);
        box.rounding = 0.0f;
        box.castsShadows = false;
        return r.create(ecs::Transform{vec3(scene.squareX, 0.0f, -2.0f), glm::angleAxis(0.3f, vec3(0, 0, 1))}, box, glow);
    }
    return r.create(ecs::Transform{vec3(scene.squareX, 0.0f, -2.0f), glm::angleAxis(0.3f, vec3(0, 0, 1)) * facing, vec3(0.9f)},
                    ecs::MeshRenderer{plane, false}, glow);
}

namespace {
// The mean RGB of each factor x factor block of `big` (RGBA pixels, row-major), each value times `scale`.
template <class Image>
std::vector<double> blockMeans(const Image& big, int factor, double scale) {
    const int w = big.width / factor, h = big.height / factor;
    std::vector<double> out(std::size_t(w) * std::size_t(h) * 3, 0.0);
    const double weight = scale / double(factor * factor);
    for (int y = 0; y < h * factor; ++y)
        for (int x = 0; x < w * factor; ++x)
            for (int c = 0; c < 3; ++c)
                out[3 * (std::size_t(y / factor) * std::size_t(w) + std::size_t(x / factor)) + std::size_t(c)] +=
                    double(big.pixels[4 * (std::size_t(y) * std::size_t(big.width) + std::size_t(x)) + std::size_t(c)]) * weight;
    return out;
}
}  // namespace

std::vector<double> boxFilterDisplay(const content::ImageRgba8& big, int factor) { return blockMeans(big, factor, 1.0 / 255.0); }

std::vector<double> boxFilterRadianceToDisplay(const content::ImageRgbaF& big, int factor, float exposure) {
    std::vector<double> linear = blockMeans(big, factor, 1.0);
    for (std::size_t p = 0; p < linear.size() / 3; ++p) {
        const glm::dvec3 t = render::reference::tonemapAcesFitted(glm::dvec3(linear[3 * p], linear[3 * p + 1], linear[3 * p + 2]) * double(exposure));
        for (int c = 0; c < 3; ++c) {
            linear[3 * p + std::size_t(c)] = content::linearToSrgb(std::clamp(t[c], 0.0, 1.0));
        }
    }
    return linear;
}

double meanDisplayError(const content::ImageRgba8& image, const std::vector<double>& reference) {
    if (image.pixels.size() / 4 * 3 != reference.size() || reference.empty()) return -1.0;
    double sum = 0.0;
    for (std::size_t p = 0; p < reference.size() / 3; ++p)
        for (std::size_t c = 0; c < 3; ++c) sum += std::abs(image.pixels[4 * p + c] / 255.0 - reference[3 * p + c]);
    return sum / double(reference.size());
}

}  // namespace facet::bench
