// Image-based lighting against independent references: the split-sum DFG table (visible-normal Monte Carlo on
// the GPU) against a deterministic quadrature over the half-vector distribution, itself checked against closed
// forms; SH irradiance against brute-force integration of each HDR environment; white furnaces of metals and
// dielectrics against the quadrature's directional albedo.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include <facet/content/AssetCache.hpp>
#include <facet/ecs/Components.hpp>
#include <facet/render/BrdfReference.hpp>
#include <facet/render/extract/ExtractRenderWorld.hpp>
#include <facet/render/internal/ibl/BakeCache.hpp>
#include <facet/render/internal/ibl/EnvironmentLighting.hpp>
#include <facet/runtime/SceneRenderer.hpp>

#include "GlTestContext.hpp"
#include "RenderScene.hpp"
#include "TempDir.hpp"

using namespace facet;
namespace fs = std::filesystem;

namespace {
class IblTest : public test::GlTest {};

// Measured worst error of the GPU DFG table against the quadrature: 0.00098 (fp16 storage, 1024 VNDF samples).
constexpr double kDfgTableBound = 0.0012;
// Measured worst relative error of a white-furnace pixel against the quadrature's albedo: 0.0065 (copper without
// compensation at roughness 1, where the table's 0.001 is 0.65% of an albedo of 0.15 in blue).
constexpr double kFurnaceBound = 0.008;
constexpr double kDeferredFurnaceBound = 0.012;  // measured 0.95%: the G-buffer's 8-bit sRGB albedo

using render::ibl::fibonacciSphere;

using render::ibl::luminance;
}  // namespace

namespace {
// Closed form of the single-scattering albedo at alpha = 1, where D = 1/pi and the height-correlated V =
// 1 / (2 (n.l + n.v)): E(1) = integral over the hemisphere of n.l / (2 pi (n.l + n.v)) = 1 - n.v ln(1 + 1/n.v).
double albedoAtRoughnessOne(double NoV) { return 1.0 - NoV * std::log(1.0 + 1.0 / NoV); }

// B at alpha = 1 and n.v = 1 as a one-dimensional integral: v = n, so v.h = cos(theta_h) = sqrt((1 + mu) / 2)
// for n.l = mu, and B = integral_0^1 mu / (1 + mu) (1 - sqrt((1 + mu) / 2))^5 dmu (Simpson, 20000 intervals).
double fresnelTermAtRoughnessOneNormalIncidence() {
    const int n = 20000;
    auto f = [](double mu) { return mu / (1.0 + mu) * std::pow(1.0 - std::sqrt((1.0 + mu) / 2.0), 5.0); };
    double sum = f(0.0) + f(1.0);
    for (int i = 1; i < n; ++i) sum += f(double(i) / n) * (i % 2 ? 4.0 : 2.0);
    return sum / (3.0 * n);
}
}  // namespace

TEST(DfgReferenceTest, QuadratureMeetsTheClosedFormsAtRoughnessOneAndTheMirrorLimit) {
    // Roughness 1: A + B against the closed form at every n.v, B against the 1-D integral at normal incidence.
    double worstOne = 0.0;
    for (double NoV : {0.02, 0.1, 0.25, 0.5, 0.75, 1.0}) {
        const glm::dvec2 q = render::reference::splitSumDfg(NoV, 1.0);
        worstOne = std::max(worstOne, std::abs(q.x + q.y - albedoAtRoughnessOne(NoV)));
        EXPECT_NEAR(q.x + q.y, albedoAtRoughnessOne(NoV), 1e-5) << "n.v " << NoV;  // measured 5.1e-6 at n.v 0.02
    }
    const glm::dvec2 normal = render::reference::splitSumDfg(1.0, 1.0);
    EXPECT_NEAR(normal.x + normal.y, 1.0 - std::log(2.0), 2e-6) << "1 - ln 2 at n.v = 1";
    EXPECT_NEAR(normal.y, fresnelTermAtRoughnessOneNormalIncidence(), 2e-6);
    // Mirror limit (roughness 0 clamps to 0.045, alpha = 0.002): G2 -> 1 and v.h -> n.v, so A + B -> 1 and
    // B -> (1 - n.v)^5, Schlick's Fresnel of the mirror direction. What separates them is GGX's heavy tail: a
    // fraction alpha^2 / (alpha^2 + tan^2 t) of the projected microfacet area tilts by more than t, and only
    // half vectors tilted by half the view's elevation b can send light below the horizon or change v.h by
    // much, so both differences stay below 2 alpha^2 / (alpha^2 + tan^2(b / 2)).
    double worstMirror = 0.0;
    for (double NoV : {0.1, 0.3, 0.6, 1.0}) {
        const glm::dvec2 q = render::reference::splitSumDfg(NoV, 0.0);
        const double alpha2 = std::pow(render::reference::kMinPerceptualRoughness, 4.0);
        const double halfElevation = 0.5 * std::asin(NoV), tail = 2.0 * alpha2 / (alpha2 + std::pow(std::tan(halfElevation), 2.0));
        worstMirror = std::max({worstMirror, std::abs(q.x + q.y - 1.0), std::abs(q.y - std::pow(1.0 - NoV, 5.0))});
        EXPECT_NEAR(q.x + q.y, 1.0, tail) << "n.v " << NoV;
        EXPECT_NEAR(q.y, std::pow(1.0 - NoV, 5.0), tail) << "n.v " << NoV;
    }
    // The white metal's albedo at normal incidence that docs/architecture.md quotes (three digits).
    const double quoted[] = {0.996, 0.916, 0.627, 0.307};
    for (int k = 0; k < 4; ++k) {
        const glm::dvec2 q = render::reference::splitSumDfg(1.0, 0.25 * (k + 1));
        std::printf("E(1) at n.v = 1, roughness %.2f: %.5f\n", 0.25 * (k + 1), q.x + q.y);
        EXPECT_NEAR(q.x + q.y, quoted[k], 5e-4) << "roughness " << 0.25 * (k + 1);
    }
    std::printf("DFG quadrature: worst |E - closed form| %.2e at roughness 1, %.2e in the mirror limit\n", worstOne, worstMirror);
}

TEST_F(IblTest, DfgTableMatchesTheQuadrature) {
    render::ShaderLibrary shaders;
    const int size = 64;
    auto lut = render::ibl::bakeDfgLut(shaders, size, 1024);
    ASSERT_TRUE(lut) << lut.error().toString();
    const std::vector<float> texels = lut->readRgbaF(0);
    double worst = 0.0;
    for (int j = 0; j < size; j += 3)
        for (int i = 0; i < size; i += 3) {
            const double NoV = double(i) / (size - 1), roughness = double(j) / (size - 1);
            const glm::dvec2 ref = render::reference::splitSumDfg(NoV, roughness, 512, 128);
            const float* t = &texels[(std::size_t(j) * size + std::size_t(i)) * 4];
            const double c = render::reference::diffuseFresnelWeight(NoV, 256, 128);
            worst = std::max({worst, std::abs(t[0] - ref.x), std::abs(t[1] - ref.y), std::abs(t[2] - c)});
            ASSERT_NEAR(t[0], ref.x, kDfgTableBound) << "A at n.v " << NoV << " roughness " << roughness;
            ASSERT_NEAR(t[1], ref.y, kDfgTableBound) << "B at n.v " << NoV << " roughness " << roughness;
            ASSERT_NEAR(t[2], c, kDfgTableBound) << "C at n.v " << NoV << " roughness " << roughness;
        }
    std::printf("DFG table (VNDF Monte Carlo, 1024 samples, fp16) vs quadrature: worst absolute error %.5f over 484 texels\n", worst);
}

namespace {
// The diffuse irradiance shading reads (environment.glsl's diffuseIrradiance) at `directions`, evaluated on the
// GPU from `baked`'s SH, or from its irradiance cube where the bake kept one.
std::vector<vec3> shadedIrradiance(const render::ibl::BakedEnvironment& baked, const std::vector<vec3>& directions) {
    render::ShaderLibrary shaders;
    auto e = render::ibl::evaluateDiffuseIrradiance(shaders, baked.sh, baked.irradiance ? &baked.irradiance : nullptr, directions);
    EXPECT_TRUE(e) << e.error().toString();
    return e ? *e : std::vector<vec3>{};
}
}  // namespace

TEST_F(IblTest, DiffuseIrradianceMatchesBruteForceOnEveryHdrAndIsNeverNegative) {
    const fs::path dir = fs::path(FACET_TEST_ASSETS_DIR) / "hdri";
    const std::vector<vec3> normals = fibonacciSphere(256);
    std::size_t environments = 0, keptCube = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
        if (entry.path().extension() != ".hdr") continue;
        SCOPED_TRACE(entry.path().filename().string());
        content::AssetCache assets;
        auto map = assets.loadTexture(entry.path().filename().string(), dir, content::ColorSpace::Linear);
        ASSERT_TRUE(map);
        const content::TextureAsset* t = assets.texture(*map);
        ASSERT_FALSE(t->pixelsFloat.empty());
        render::RenderEnvironment env;
        env.map = *map;
        render::ShaderLibrary shaders;
        auto baked = render::ibl::bakeEnvironment(env, assets, shaders);
        ASSERT_TRUE(baked) << baked.error().toString();

        // Brute force: E(n) = sum over equirect texels of L * max(0, n . w) * dOmega, with the exact texel solid
        // angle (2pi / W) (cos theta0 - cos theta1) and the mapping of equirect_to_cube.comp.
        const int w = t->image.width, h = t->image.height;
        std::vector<vec3> dirs(std::size_t(w) * std::size_t(h));
        std::vector<float> solidAngle(static_cast<std::size_t>(h));
        for (int y = 0; y < h; ++y) {
            const double t0 = M_PI * y / h, t1 = M_PI * (y + 1) / h;
            solidAngle[std::size_t(y)] = float(2.0 * M_PI / w * (std::cos(t0) - std::cos(t1)));
            const float theta = float(M_PI * (y + 0.5) / h);
            for (int x = 0; x < w; ++x) {
                const float phi = float(2.0 * M_PI * ((x + 0.5) / w - 0.5));  // u = 0.5 + atan(d.x, -d.z) / 2pi
                dirs[std::size_t(y) * w + x] = vec3(std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi));
            }
        }
        // The exact band-2 projection of the same image in double precision: what 9 coefficients can represent
        // at best (their band limit), apart from the error the GPU bake adds.
        std::array<glm::dvec3, 9> exact{};
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const std::size_t i = std::size_t(y) * w + x;
                const std::array<float, 9> basis = render::ibl::shBasis(dirs[i]);
                const float* px = &t->pixelsFloat[i * 4];
                for (std::size_t k = 0; k < 9; ++k)
                    exact[k] += glm::dvec3(px[0], px[1], px[2]) * double(basis[k] * solidAngle[std::size_t(y)]);
            }
        std::array<vec4, 9> exactIrradiance{};
        for (int k = 0; k < 9; ++k) exactIrradiance[std::size_t(k)] = vec4(vec3(exact[std::size_t(k)]), 0.0f);
        render::ibl::windowShIrradiance(exactIrradiance);
        const std::vector<vec3> shaded = shadedIrradiance(*baked, normals);
        ASSERT_EQ(shaded.size(), normals.size());
        double sumShaded = 0.0, worstShaded = 0.0, sumSh = 0.0, sumBand = 0.0, sumBakeVsExact = 0.0, sumWant = 0.0;
        float lowest = std::numeric_limits<float>::max();
        for (std::size_t j = 0; j < normals.size(); ++j) {
            const vec3& n = normals[j];
            glm::dvec3 e(0.0);
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) {
                    const std::size_t i = std::size_t(y) * w + x;
                    const float c = glm::dot(n, dirs[i]);
                    if (c <= 0.0f) continue;
                    const float* px = &t->pixelsFloat[i * 4];
                    e += glm::dvec3(px[0], px[1], px[2]) * double(c * solidAngle[std::size_t(y)]);
                }
            const double want = luminance(vec3(e));
            lowest = std::min({lowest, shaded[j].r, shaded[j].g, shaded[j].b});
            const double rel = std::abs(luminance(shaded[j]) - want) / want;
            sumShaded += rel;
            worstShaded = std::max(worstShaded, rel);
            const double sh = luminance(glm::max(render::ibl::evaluateShIrradiance(baked->sh, n), vec3(0.0f)));
            const double band = luminance(glm::max(render::ibl::evaluateShIrradiance(exactIrradiance, n), vec3(0.0f)));
            sumSh += std::abs(sh - want) / want;
            sumBand += std::abs(band - want) / want;
            sumBakeVsExact += std::abs(sh - band);
            sumWant += want;
        }
        const double count = double(normals.size());
        const double meanShaded = sumShaded / count, meanSh = sumSh / count, bandLimit = sumBand / count;
        std::printf("%s: diffuse irradiance as shaded (%s) vs brute force over %zu normals: mean relative error %.2f%%, "
                    "worst %.2f%%. SH: %.2f%% (exact band-2 projection %.2f%%; GPU projection vs exact %.2f%% of mean "
                    "irradiance; the bake's estimate against its cube %.2f%%); window %.4f; bake %.1f ms\n",
                    entry.path().filename().c_str(), baked->irradiance ? "irradiance cube" : "SH", normals.size(),
                    meanShaded * 100.0, worstShaded * 100.0, meanSh * 100.0, bandLimit * 100.0,
                    sumBakeVsExact / sumWant * 100.0, baked->shError * 100.0, baked->shWindow, baked->bakeMs);
        // Measured: 0.09% (potsdamer_platz) to 0.54% (studio_small_03, from its irradiance cube).
        EXPECT_LE(meanShaded, 0.007) << "what shading reads, against brute force";
        EXPECT_GE(lowest, 0.0f) << "irradiance is never negative";
        // What 9 coefficients can represent at best, per environment (docs/architecture.md quotes these).
        const std::map<std::string, double> bandLimits = {{"st_fagans_interior_512.hdr", 0.0154}, {"potsdamer_platz_512.hdr", 0.0177},
                                                          {"empty_warehouse_01_512.hdr", 0.0248}, {"studio_small_03_512.hdr", 0.2818}};
        ASSERT_TRUE(bandLimits.contains(entry.path().filename().string()));
        EXPECT_NEAR(bandLimit, bandLimits.at(entry.path().filename().string()), 0.0005);
        // The SH bake adds (almost) nothing to what 9 coefficients can represent (measured at most 0.16% of
        // the mean irradiance) ...
        EXPECT_LE(sumBakeVsExact / sumWant, 0.0025);
        EXPECT_LE(meanSh, bandLimit + 0.0025);
        // ... and the bake's own estimate of the SH error (against its cube) is what decides: close to the truth
        // (measured within 1.3% of it relative, 0.06 points on the studio's 28.2%).
        EXPECT_NEAR(baked->shError, meanSh, 0.02 * meanSh + 0.0003);
        EXPECT_EQ(bool(baked->irradiance), baked->shError > render::IblSettings{}.shMaxError);
        if (baked->irradiance) ++keptCube;
        ++environments;
    }
    EXPECT_EQ(environments, 4u);
    EXPECT_GE(keptCube, 1u) << "studio_small_03's softboxes are beyond 9 coefficients";
}

TEST_F(IblTest, SmoothEnvironmentsKeepOnlyTheShAndTheCubeIsOptional) {
    // A sky without a sun: its irradiance is smooth, 9 coefficients represent it and no cube memory is kept.
    content::AssetCache assets;
    render::ShaderLibrary shaders;
    render::RenderEnvironment sky;
    sky.zenith = vec3(0.2f, 0.4f, 1.0f);
    sky.horizon = vec3(0.8f, 0.9f, 1.0f);
    sky.ground = vec3(0.3f, 0.25f, 0.2f);
    sky.sunRadiance = 0.0f;
    auto smooth = render::ibl::bakeEnvironment(sky, assets, shaders);
    ASSERT_TRUE(smooth) << smooth.error().toString();
    std::printf("sunless sky: SH error against the quadrature cube %.3f%%\n", smooth->shError * 100.0);
    EXPECT_LT(smooth->shError, 0.015f);
    EXPECT_FALSE(smooth->irradiance);
    // Forcing either representation: SH never bakes the cube; Cube keeps it and shading reads it, which then
    // agrees with the SH to their (small) difference on this sky.
    render::IblSettings shOnly, cubeOnly;
    shOnly.diffuse = render::DiffuseIrradiance::SphericalHarmonics;
    cubeOnly.diffuse = render::DiffuseIrradiance::Cube;
    auto sh = render::ibl::bakeEnvironment(sky, assets, shaders, shOnly);
    auto cube = render::ibl::bakeEnvironment(sky, assets, shaders, cubeOnly);
    ASSERT_TRUE(sh && cube);
    EXPECT_FALSE(sh->irradiance);
    ASSERT_TRUE(cube->irradiance);
    EXPECT_EQ(cube->bytes, smooth->bytes + render::ibl::cubeMapBytes(cubeOnly.irradianceSize, 1));
    const std::vector<vec3> normals = fibonacciSphere(64);
    const std::vector<vec3> fromSh = shadedIrradiance(*sh, normals), fromCube = shadedIrradiance(*cube, normals);
    ASSERT_EQ(fromSh.size(), fromCube.size());
    double sumRel = 0.0;
    for (std::size_t i = 0; i < normals.size(); ++i) {
        const double rel = std::abs(luminance(fromCube[i]) - luminance(fromSh[i])) / luminance(fromCube[i]);
        EXPECT_LE(rel, 0.05) << "direction " << i;
        sumRel += rel;
    }
    EXPECT_NEAR(sumRel / double(normals.size()), smooth->shError, 0.002) << "what the bake estimated";
    // A size that is not a multiple of 8 is refused with the setting's name, not rendered wrong.
    render::IblSettings bad = cubeOnly;
    bad.irradianceSize = 12;
    auto refused = render::ibl::bakeEnvironment(sky, assets, shaders, bad);
    ASSERT_FALSE(refused);
    EXPECT_NE(refused.error().toString().find("irradianceSize"), std::string::npos);
}

TEST_F(IblTest, WindowingRemovesNegativeIrradianceFromASun) {
    // Radiance SH of a single bright direction (a sun) plus a dim uniform sky: unwindowed, its band-2
    // reconstruction is negative on the far side.
    std::array<vec4, 9> c{};
    const vec3 s = glm::normalize(vec3(0.3f, 0.8f, -0.5f));
    const std::array<float, 9> y = render::ibl::shBasis(s);
    for (std::size_t k = 0; k < 9; ++k) c[k] = vec4(vec3(1000.0f * y[k]), 0.0f);
    c[0] += vec4(vec3(0.282095f * 4.0f * kPi * 0.01f), 0.0f);
    std::array<vec4, 9> unwindowed = c;
    const float kA[9] = {kPi, 2 * kPi / 3, 2 * kPi / 3, 2 * kPi / 3, kPi / 4, kPi / 4, kPi / 4, kPi / 4, kPi / 4};
    for (int k = 0; k < 9; ++k) unwindowed[std::size_t(k)] *= kA[k];
    float lowest = std::numeric_limits<float>::max();
    for (const vec3& n : fibonacciSphere(4096)) lowest = std::min(lowest, render::ibl::evaluateShIrradiance(unwindowed, n).r);
    EXPECT_LT(lowest, 0.0f) << "the test needs ringing to remove";
    const float strength = render::ibl::windowShIrradiance(c);
    EXPECT_GT(strength, 0.0f);
    for (const vec3& n : fibonacciSphere(4096)) EXPECT_GE(render::ibl::evaluateShIrradiance(c, n).r, -1e-3f);
    EXPECT_GT(render::ibl::evaluateShIrradiance(c, s).r, render::ibl::evaluateShIrradiance(c, -s).r);
}

namespace {
// One sphere of radius 1 at the origin seen from +Z at 3 m (vertical field of view 0.8 rad) under a uniform
// white environment of radiance 1, HDR radiance read back.
content::ImageRgbaF renderFurnaceSphere(float roughness, float metallic, const vec3& baseColor, bool compensation, int size,
                                        render::RenderPath path) {
    runtime::Engine engine;
    auto& r = engine.registry();
    const ecs::Entity camera = r.create();
    r.emplace<ecs::Transform>(camera, ecs::Transform{vec3(0, 0, 3)});
    r.emplace<ecs::Camera>(camera, ecs::Camera{0.8f, 0.1f});
    const ecs::Entity sphere = r.create();
    r.emplace<ecs::Transform>(sphere, ecs::Transform{});
    r.emplace<ecs::MeshRenderer>(sphere, ecs::MeshRenderer{*engine.assets().loadMesh("builtin:sphere", {})});
    ecs::Material m;
    m.baseColorFactor = vec4(baseColor, 1.0f);
    m.metallic = metallic;
    m.roughness = roughness;
    r.emplace<ecs::Material>(sphere, m);
    ecs::Environment env;
    env.zenith = env.horizon = env.ground = vec3(1.0f);
    r.emplace<ecs::Environment>(r.create(), env);
    runtime::SceneRenderOptions options;
    options.readHdr = true;
    options.ev100Override = 0.0f;
    render::RendererSettings settings = test::sized(size, size, path);
    settings.multiscatterCompensation = compensation;
    return test::renderScene(engine, settings, options).hdr;
}

// n.v where the centre of pixel (x, y) of the furnace view meets the unit sphere (exact ray-sphere intersection,
// not the mesh), or a negative value where it misses.
double sphereNoV(int x, int y, int size) {
    const double tanHalf = std::tan(0.4);
    const glm::dvec3 eye(0, 0, 3);
    const glm::dvec3 dir = glm::normalize(glm::dvec3(((x + 0.5) / size * 2 - 1) * tanHalf, (1 - (y + 0.5) / size * 2) * tanHalf, -1));
    const double b = glm::dot(eye, dir), c = glm::dot(eye, eye) - 1.0, disc = b * b - c;
    if (disc <= 0.0) return -1.0;
    const glm::dvec3 n = eye + dir * (-b - std::sqrt(disc));
    return glm::dot(n, -dir);
}

// A quadrature's value at n.v, linearly interpolated from 129 nodes (smooth in n.v away from grazing, which the
// furnace's pixels stay clear of).
template <class T>
class OfNoV {
public:
    template <class Quadrature>
    explicit OfNoV(Quadrature quadrature) {
        for (int i = 0; i <= kNodes; ++i) nodes_[std::size_t(i)] = quadrature(double(i) / kNodes);
    }
    T operator()(double NoV) const {
        const double t = std::clamp(NoV, 0.0, 1.0) * kNodes;
        const int i = std::min(int(t), kNodes - 1);
        return glm::mix(nodes_[std::size_t(i)], nodes_[std::size_t(i + 1)], t - i);
    }

private:
    static constexpr int kNodes = 128;
    std::array<T, kNodes + 1> nodes_{};
};
}  // namespace

TEST_F(IblTest, WhiteFurnacesMatchTheQuadratureAlbedoForMetalsAndDielectrics) {
    // Under uniform radiance 1 the reflected radiance is the material's directional albedo. The references are
    // built from the quadrature's (A, B), not from the GPU table the shading reads:
    //   metal:      E_ss(f0) = f0 A + B, times the compensation 1 + f0 (1 / (A + B) - 1) when on;
    //   dielectric: E_spec = E_ss(0.04) (x compensation), plus the diffuse lobe's baseColor (1 - 0.04) C(n.v),
    //               C the quadrature of its Fresnel weight (the glTF BRDF's, which is not energy-conserving: a
    //               white dielectric reflects 1.00-1.05 here, more with the compensation's extra specular).
    struct Case {
        const char* name;
        float metallic;
        vec3 baseColor;
        bool compensation;
    };
    const vec3 copper(0.95f, 0.64f, 0.54f);
    const Case cases[] = {{"white metal", 1.0f, vec3(1.0f), true},         {"copper", 1.0f, copper, true},
                          {"copper, compensation off", 1.0f, copper, false}, {"white dielectric", 0.0f, vec3(1.0f), true},
                          {"white dielectric, compensation off", 0.0f, vec3(1.0f), false},
                          {"grey dielectric", 0.0f, vec3(0.5f), true}};
    const int size = 64;
    // The diffuse Fresnel weight C(n.v) of the quadrature.
    const OfNoV<double> diffuseWeight([](double NoV) { return render::reference::diffuseFresnelWeight(NoV, 256, 128); });
    double worstOverall = 0.0;
    // Every roughness on forward; roughness 1 on forward+ and deferred (the same shading, deferred's from a
    // G-buffer whose 8-bit sRGB albedo adds up to 0.5% of its own).
    const std::pair<render::RenderPath, std::vector<float>> runs[] = {
        {render::RenderPath::Forward, {0.0f, 0.25f, 0.5f, 0.75f, 1.0f}},
        {render::RenderPath::ForwardPlus, {1.0f}},
        {render::RenderPath::Deferred, {1.0f}}};
    for (const auto& [path, roughnesses] : runs)
    for (float roughness : roughnesses) {
        // (A, B) of the quadrature at this roughness.
        const OfNoV<glm::dvec2> dfg([roughness](double NoV) { return render::reference::splitSumDfg(NoV, roughness, 512, 128); });
        for (const Case& c : cases) {
            SCOPED_TRACE(std::string(c.name) + ", roughness " + std::to_string(roughness) + ", path " + std::to_string(int(path)));
            const content::ImageRgbaF hdr = renderFurnaceSphere(roughness, c.metallic, c.baseColor, c.compensation, size, path);
            const glm::dvec3 f0 = c.metallic > 0.5f ? glm::dvec3(c.baseColor) : glm::dvec3(0.04);
            double worst = 0.0, sumWant = 0.0;
            int count = 0;
            for (int y = 0; y < size; ++y)
                for (int x = 0; x < size; ++x) {
                    const double NoV = sphereNoV(x, y, size);
                    // Pixels well inside the silhouette, where the mesh's facets and n.v -> 0 do not matter.
                    if (NoV < 0.35) continue;
                    const glm::dvec2 ab = dfg(NoV);
                    const glm::dvec3 compensation = c.compensation ? render::reference::energyCompensation(f0, ab) : glm::dvec3(1.0);
                    const glm::dvec3 spec = (f0 * ab.x + ab.y) * compensation;
                    const glm::dvec3 want = spec + (c.metallic > 0.5f ? glm::dvec3(0.0) : glm::dvec3(c.baseColor) * (1.0 - f0) * diffuseWeight(NoV));
                    const float* px = &hdr.pixels[(std::size_t(y) * size + std::size_t(x)) * 4];
                    for (int ch = 0; ch < 3; ++ch) {
                        ASSERT_TRUE(std::isfinite(px[ch]));
                        worst = std::max(worst, std::abs(px[ch] - want[ch]) / want[ch]);
                    }
                    sumWant += want.g;
                    ++count;
                }
            ASSERT_GT(count, 300);
            std::printf("white furnace (path %d), %-36s roughness %.2f: albedo %.4f, worst relative error %.4f over %d pixels\n",
                        int(path), c.name, roughness, sumWant / count, worst, count);
            EXPECT_LE(worst, path == render::RenderPath::Deferred ? kDeferredFurnaceBound : kFurnaceBound);
            worstOverall = std::max(worstOverall, worst);
        }
    }
    std::printf("white furnaces: worst relative error %.4f\n", worstOverall);
}

namespace {
// A rough white mesh sphere (left) and SDF sphere (right) under `env` (optionally a map loaded by `setup`), HDR.
content::ImageRgbaF renderDiffuseSpheres(const ecs::Environment& env, render::RendererSettings settings,
                                         const std::filesystem::path& map = {}) {
    runtime::Engine engine;
    auto& r = engine.registry();
    const ecs::Entity camera = r.create();
    r.emplace<ecs::Transform>(camera, ecs::Transform{vec3(0, 0, 4)});
    r.emplace<ecs::Camera>(camera, ecs::Camera{0.8f, 0.1f});
    ecs::Material m;
    m.baseColorFactor = vec4(1.0f);
    m.metallic = 0.0f;
    m.roughness = 1.0f;
    const ecs::Entity mesh = r.create();
    r.emplace<ecs::Transform>(mesh, ecs::Transform{vec3(-1.1f, 0, 0)});
    r.emplace<ecs::MeshRenderer>(mesh, ecs::MeshRenderer{*engine.assets().loadMesh("builtin:sphere", {})});
    r.emplace<ecs::Material>(mesh, m);
    const ecs::Entity sdf = r.create();
    r.emplace<ecs::Transform>(sdf, ecs::Transform{vec3(1.1f, 0, 0)});
    ecs::SdfShape sphere;
    sphere.size = vec3(1.0f);
    r.emplace<ecs::SdfShape>(sdf, sphere);
    r.emplace<ecs::Material>(sdf, m);
    ecs::Environment e = env;
    if (!map.empty()) {
        auto handle = engine.assets().loadTexture(map.filename().string(), map.parent_path(), content::ColorSpace::Linear);
        EXPECT_TRUE(handle);
        if (handle) e.map = *handle;
    }
    r.emplace<ecs::Environment>(r.create(), e);
    runtime::SceneRenderOptions options;
    options.readHdr = true;
    options.ev100Override = 0.0f;
    return test::renderScene(engine, settings, options).hdr;
}

// Mean relative difference of the green channel over pixels where `a` is lit (the spheres; the background is
// the environment itself in both).
double meanRelativeDifference(const content::ImageRgbaF& a, const content::ImageRgbaF& b) {
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 1; i < a.pixels.size() && i < b.pixels.size(); i += 4) {
        if (!(a.pixels[i] > 1e-4f)) continue;
        sum += std::abs(double(a.pixels[i]) - double(b.pixels[i])) / double(a.pixels[i]);
        ++n;
    }
    return n ? sum / double(n) : 1.0;
}
}  // namespace

TEST_F(IblTest, EveryPathShadesWithTheIrradianceCubeTheBakeKept) {
    // On a smooth (sunless) sky the cube and the SH agree, so a cube that shading did not read (unbound unit,
    // missing variant) would show; on studio_small_03 they must not agree, and Automatic must be the cube.
    ecs::Environment smooth;
    smooth.sunRadiance = 0.0f;
    const fs::path studio = fs::path(FACET_TEST_ASSETS_DIR) / "hdri" / "studio_small_03_512.hdr";
    for (render::RenderPath path : {render::RenderPath::Forward, render::RenderPath::ForwardPlus, render::RenderPath::Deferred}) {
        SCOPED_TRACE(int(path));
        render::RendererSettings sh = test::sized(96, 48, path), cube = sh, automatic = sh;
        sh.ibl.diffuse = render::DiffuseIrradiance::SphericalHarmonics;
        cube.ibl.diffuse = render::DiffuseIrradiance::Cube;
        const double smoothDiff = meanRelativeDifference(renderDiffuseSpheres(smooth, cube), renderDiffuseSpheres(smooth, sh));
        const content::ImageRgbaF studioCube = renderDiffuseSpheres({}, cube, studio);
        std::printf("path %d: cube vs SH on a sunless sky, mean relative difference over lit pixels %.2f%%\n", int(path),
                    smoothDiff * 100.0);
        EXPECT_LT(smoothDiff, 0.01);
        EXPECT_EQ(renderDiffuseSpheres({}, automatic, studio).pixels, studioCube.pixels) << "Automatic keeps the cube for the studio";
        if (path == render::RenderPath::Forward) {
            const double studioDiff = meanRelativeDifference(studioCube, renderDiffuseSpheres({}, sh, studio));
            std::printf("studio_small_03: cube vs SH %.1f%%\n", studioDiff * 100.0);
            EXPECT_GT(studioDiff, 0.05);
        }
    }
}

TEST_F(IblTest, SecondStartLoadsTheBakeFromTheDiskCache) {
    test::TempDir dir;
    auto renderOnce = [&](bool expectCached) {
        runtime::Engine engine;
        EXPECT_TRUE(engine.loadScene("showcase"));
        render::RendererSettings settings = test::sized(64, 36);
        settings.ibl.cacheDirectory = dir / "ibl";
        auto result = test::renderScene(engine, settings);
        EXPECT_FALSE(result.frames.empty());
        EXPECT_EQ(!result.frames.empty() && result.frames.front().environmentFromCache, expectCached);
        return result.color;
    };
    const auto baked = renderOnce(false);
    ASSERT_EQ(std::distance(fs::directory_iterator(dir / "ibl"), fs::directory_iterator{}), 1);
    const fs::path file = fs::directory_iterator(dir / "ibl")->path();
    const auto loaded = renderOnce(true);
    EXPECT_EQ(loaded.pixels, baked.pixels) << "a cached bake renders the same frame, bit for bit";
    // A damaged file is a miss: baked again and rewritten, never an error.
    fs::resize_file(file, fs::file_size(file) / 2);
    renderOnce(false);
    renderOnce(true);
}

TEST_F(IblTest, TheDiskCacheKeepsTheIrradianceCube) {
    test::TempDir dir;
    content::AssetCache assets;
    const fs::path hdri = fs::path(FACET_TEST_ASSETS_DIR) / "hdri";
    auto map = assets.loadTexture("studio_small_03_512.hdr", hdri, content::ColorSpace::Linear);
    ASSERT_TRUE(map);
    render::RenderEnvironment env;
    env.map = *map;
    render::ShaderLibrary shaders;
    const render::IblSettings settings;
    auto baked = render::ibl::bakeEnvironment(env, assets, shaders, settings);
    ASSERT_TRUE(baked && baked->irradiance);
    const std::uint64_t key = render::ibl::bakeKey(env, assets, settings);
    const fs::path file = render::ibl::bakeCachePath(dir.path(), key);
    ASSERT_TRUE(render::ibl::storeBake(file, key, *baked));
    auto loaded = render::ibl::loadBake(file, key, settings);
    ASSERT_TRUE(loaded && loaded->irradiance);
    EXPECT_EQ(loaded->shError, baked->shError);
    EXPECT_EQ(loaded->bytes, baked->bytes);
    EXPECT_EQ(loaded->irradiance.readRgbaF(0), baked->irradiance.readRgbaF(0)) << "half floats round-trip exactly";
    // Another cube size is another key, and a file of the old size is not taken for it.
    render::IblSettings other = settings;
    other.irradianceSize = 16;
    EXPECT_NE(render::ibl::bakeKey(env, assets, other), key);
    EXPECT_FALSE(render::ibl::loadBake(file, key, other));
}
