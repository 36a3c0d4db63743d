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
#include "ibl/EnvironmentLighting.hpp"

using namespace facet;
namespace fs = std::filesystem;

namespace {
class IblTest : public test::GlTest {};

using render::ibl::fibonacciSphere;

float luminance(const vec3& c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }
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

TEST_F(IblTest, ShIrradianceMatchesBruteForceOnEveryHdrAndIsNeverNegative) {
    const fs::path dir = fs::path(FACET_SHARED_ASSETS_DIR) / "hdri";
    const std::vector<vec3> normals = fibonacciSphere(256);
    std::size_t environments = 0;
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
        // The exact band-2 projection of the same image in double precision: separates what 9 coefficients cannot
        // represent (the band limit) from the error the GPU bake adds.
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
        double sumRel = 0.0, worstRel = 0.0, sumAbs = 0.0, sumWant = 0.0, sumExactRel = 0.0, sumBakeVsExact = 0.0;
        float lowest = std::numeric_limits<float>::max();
        for (const vec3& n : normals) {
            glm::dvec3 e(0.0);
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) {
                    const std::size_t i = std::size_t(y) * w + x;
                    const float c = glm::dot(n, dirs[i]);
                    if (c <= 0.0f) continue;
                    const float* px = &t->pixelsFloat[i * 4];
                    e += glm::dvec3(px[0], px[1], px[2]) * double(c * solidAngle[std::size_t(y)]);
                }
            const vec3 sh = render::ibl::evaluateShIrradiance(baked->sh, n);
            lowest = std::min({lowest, sh.r, sh.g, sh.b});
            const double want = luminance(vec3(e)), got = luminance(sh);
            const double rel = std::abs(got - want) / want;
            sumRel += rel;
            const double exactGot = luminance(render::ibl::evaluateShIrradiance(exactIrradiance, n));
            sumExactRel += std::abs(exactGot - want) / want;
            sumBakeVsExact += std::abs(got - exactGot);
            sumAbs += std::abs(got - want);
            sumWant += want;
            worstRel = std::max(worstRel, rel);
        }
        const double meanRel = sumRel / double(normals.size());
        const double normalised = sumAbs / sumWant;
        const double bandLimit = sumExactRel / double(normals.size());
        const double bakeError = sumBakeVsExact / sumWant;
        std::printf("%s: SH irradiance vs brute force over %zu normals: mean relative error %.2f%% (exact band-2 "
                    "projection: %.2f%%), worst %.2f%%, mean error / mean irradiance %.2f%%; GPU bake vs exact "
                    "projection %.2f%% of mean irradiance; window %.4f; bake %.1f ms\n",
                    entry.path().filename().c_str(), normals.size(), meanRel * 100.0, bandLimit * 100.0,
                    worstRel * 100.0, normalised * 100.0, bakeError * 100.0, baked->shWindow, baked->bakeMs);
        // The bake must add (almost) nothing to what 9 coefficients can represent ...
        EXPECT_LE(bakeError, 0.005);
        EXPECT_LE(meanRel, bandLimit + 0.0025);
        // ... and where the band limit allows it, the bound holds (see the issue note for the others).
        if (bandLimit <= 0.0175) {
            EXPECT_LE(meanRel, 0.02);
        }
        EXPECT_GE(lowest, 0.0f) << "windowing keeps irradiance non-negative";
        ++environments;
    }
    EXPECT_EQ(environments, 4u);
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
