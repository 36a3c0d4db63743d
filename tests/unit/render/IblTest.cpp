// Image-based lighting against independent references: the split-sum DFG table against a visible-normal-sampled
// C++ estimate, SH irradiance against brute-force integration of each HDR environment, and a white furnace.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include <facet/content/AssetCache.hpp>
#include <facet/ecs/Components.hpp>
#include <facet/render/BrdfReference.hpp>
#include <facet/render/extract/ExtractRenderWorld.hpp>
#include <facet/runtime/SceneRenderer.hpp>

#include "GlTestContext.hpp"
#include "RenderScene.hpp"
#include "TempDir.hpp"
#include "ibl/BakeCache.hpp"
#include "ibl/EnvironmentLighting.hpp"

using namespace facet;
namespace fs = std::filesystem;

namespace {
class IblTest : public test::GlTest {};

using render::ibl::fibonacciSphere;

using render::ibl::luminance;
}  // namespace

TEST_F(IblTest, DfgTableMatchesAnIndependentReference) {
    render::ShaderLibrary shaders;
    const int size = 64;
    auto lut = render::ibl::bakeDfgLut(shaders, size, 1024);
    ASSERT_TRUE(lut) << lut.error().toString();
    const std::vector<float> texels = lut->readRgbaF(0);
    double worst = 0.0;
    for (int j = 1; j < size; j += 4)
        for (int i = 1; i < size; i += 4) {
            const double NoV = (i + 0.5) / size, roughness = (j + 0.5) / size;
            const glm::dvec2 ref = render::reference::splitSumDfg(NoV, roughness, 128);
            const float* t = &texels[(std::size_t(j) * size + std::size_t(i)) * 4];
            worst = std::max({worst, std::abs(t[0] - ref.x), std::abs(t[1] - ref.y)});
            ASSERT_NEAR(t[0], ref.x, 0.005) << "A at n.v " << NoV << " roughness " << roughness;
            ASSERT_NEAR(t[1], ref.y, 0.005) << "B at n.v " << NoV << " roughness " << roughness;
        }
    std::printf("DFG table vs VNDF reference: worst absolute error %.5f over 256 texels\n", worst);
    // Single-scattering energy loss of a white metal (E(1) = A + B), the loss multiscatter compensation restores.
    for (double roughness : {0.0, 0.25, 0.5, 0.75, 1.0}) {
        const glm::dvec2 ref = render::reference::splitSumDfg(1.0, roughness, 128);
        std::printf("  roughness %.2f: E(1) at n.v = 1 is %.4f (energy loss without compensation %.1f%%)\n", roughness,
                    ref.x + ref.y, (1.0 - ref.x - ref.y) * 100.0);
    }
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
        EXPECT_LE(meanShaded, 0.02) << "the issue's bound, for what shading reads";
        EXPECT_GE(lowest, 0.0f) << "irradiance is never negative";
        // The SH bake adds (almost) nothing to what 9 coefficients can represent ...
        EXPECT_LE(sumBakeVsExact / sumWant, 0.005);
        EXPECT_LE(meanSh, bandLimit + 0.0025);
        // ... and the bake's own estimate of the SH error (against its cube) is what decides: close to the truth.
        EXPECT_NEAR(baked->shError, meanSh, 0.25 * meanSh + 0.002);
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
// One sphere of radius 1 at the origin seen from +Z at 3 m under a uniform white environment of radiance 1.
content::ImageRgbaF renderFurnaceSphere(float roughness, float metallic, int size) {
    runtime::Engine engine;
    auto& r = engine.registry();
    const ecs::Entity camera = r.create();
    r.emplace<ecs::Transform>(camera, ecs::Transform{vec3(0, 0, 3)});
    r.emplace<ecs::Camera>(camera, ecs::Camera{0.8f, 0.1f});
    const ecs::Entity sphere = r.create();
    r.emplace<ecs::Transform>(sphere, ecs::Transform{});
    r.emplace<ecs::MeshRenderer>(sphere, ecs::MeshRenderer{*engine.assets().loadMesh("builtin:sphere", {})});
    ecs::Material m;
    m.baseColorFactor = vec4(1.0f);
    m.metallic = metallic;
    m.roughness = roughness;
    r.emplace<ecs::Material>(sphere, m);
    ecs::Environment env;
    env.zenith = env.horizon = env.ground = vec3(1.0f);
    r.emplace<ecs::Environment>(r.create(), env);
    runtime::SceneRenderOptions options;
    options.readHdr = true;
    options.ev100Override = 0.0f;
    return test::renderScene(engine, test::sized(size, size), options).hdr;
}
}  // namespace

TEST_F(IblTest, WhiteFurnaceMetalSpheresReflectAllEnergyAtEveryRoughness) {
    const int size = 64;
    // The sphere's silhouette: radius 1 at distance 3 subtends asin(1/3); keep pixels well inside it, where the
    // mesh's facets and the silhouette's n.v -> 0 do not matter.
    const float focal = 1.0f / std::tan(0.4f);
    const float silhouette = std::tan(std::asin(1.0f / 3.0f)) * focal;  // in NDC
    for (float roughness : {0.0f, 0.25f, 0.5f, 0.75f, 1.0f}) {
        SCOPED_TRACE(roughness);
        const content::ImageRgbaF hdr = renderFurnaceSphere(roughness, 1.0f, size);
        double sum = 0.0, worst = 0.0;
        int count = 0;
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                const float nx = (x + 0.5f) / size * 2 - 1, ny = (y + 0.5f) / size * 2 - 1;
                if (std::sqrt(nx * nx + ny * ny) > 0.8f * silhouette) continue;
                const float v = hdr.pixels[(std::size_t(y) * size + std::size_t(x)) * 4 + 1];
                ASSERT_TRUE(std::isfinite(v));
                sum += v;
                worst = std::max(worst, double(std::abs(v - 1.0f)));
                ++count;
            }
        ASSERT_GT(count, 100);
        std::printf("white furnace, metal F0 = 1, roughness %.2f: mean radiance %.4f, worst |L - 1| %.4f over %d pixels\n",
                    roughness, sum / count, worst, count);
        EXPECT_LE(worst, 0.03);
    }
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
