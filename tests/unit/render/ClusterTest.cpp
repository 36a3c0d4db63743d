// Clustered light culling: the GPU lists against the CPU implementation of the same tests, conservativeness
// against the exact per-point test, overflow accounting, and forward+ rendering the same frame as forward.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include <facet/bench/BenchScenes.hpp>
#include <facet/ecs/Components.hpp>
#include <facet/render/GpuLayouts.hpp>
#include <facet/render/RendererDiagnostics.hpp>
#include <facet/render/extract/ExtractRenderWorld.hpp>
#include <facet/render/internal/clusters/ClusterCulling.hpp>
#include <facet/runtime/SceneRenderer.hpp>

#include "GlTestContext.hpp"
#include "RenderScene.hpp"
#include "ImageCompare.hpp"

using namespace facet;
namespace cl = render::clusters;

namespace {
class ClusterTest : public test::GlTest {};

using bench::buildLightField;

render::RenderWorld extractField(runtime::Engine& engine, float aspect) {
    engine.update(0.0);
    render::ExtractSettings es;
    es.aspect = aspect;
    return render::extractRenderWorld(engine.registry(), es);
}
}  // namespace

TEST_F(ClusterTest, GpuListsMatchTheCpuCullingAndAreConservative) {
    runtime::Engine engine;
    buildLightField(engine, 300, 7);
    const int width = 320, height = 180;
    const render::RenderWorld world = extractField(engine, float(width) / float(height));
    render::ShaderLibrary shaders;
    render::FrameUniforms frame{};
    frame.view = world.camera.view;
    frame.projection = world.camera.projection;
    frame.viewProjection = world.camera.projection * world.camera.view;
    frame.counts = glm::uvec4(std::uint32_t(world.lights.size()), 0, 0, 0);
    auto frameBuffer = render::gl::Buffer::create(sizeof frame, &frame, false);
    std::vector<render::GpuLight> packed;
    for (const render::RenderLight& l : world.lights) packed.push_back(render::packLight(l));
    auto lights = render::gl::Buffer::create(packed.size() * sizeof(render::GpuLight), packed.data(), false);
    render::gl::bindUniformBuffer(render::ubo::Frame, frameBuffer);
    render::gl::bindStorageBuffer(render::ssbo::Lights, lights);

    cl::ClusterCulling culling;
    render::ClusterSettings settings;
    settings.tileSize = 32;
    settings.slices = 16;
    culling.prepare(world, width, height, settings);
    ASSERT_TRUE(culling.cull(shaders));
    const auto gpu = culling.readLists();
    const auto cpu = cl::cullOnCpu(culling.grid(), world.camera, world.lights, culling.sets());
    ASSERT_EQ(gpu.size(), cpu.size());
    std::size_t listed = 0, mismatched = 0;
    for (std::size_t c = 0; c < gpu.size(); ++c) {
        std::vector<std::uint32_t> g = gpu[c];
        std::sort(g.begin(), g.end());
        listed += g.size();
        std::vector<std::uint32_t> diff;
        std::set_symmetric_difference(g.begin(), g.end(), cpu[c].begin(), cpu[c].end(), std::back_inserter(diff));
        mismatched += diff.size();
    }
    ASSERT_GT(listed, 500u);
    // fp32 on both sides; a light exactly on a cluster boundary may land either way.
    std::printf("froxel lists, GPU vs CPU mirror: %zu of %zu entries differ\n", mismatched, listed);
    EXPECT_LE(double(mismatched), 0.001 * double(listed)) << mismatched << " of " << listed << " (measured 0 of 5061)";

    // Conservative: sample points inside each cluster's frustum slice; every light that reaches one of them
    // must be listed there. Count listed lights that reach none of the samples (false positives, an upper
    // bound at this sampling density).
    const cl::Grid& grid = culling.grid();
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::size_t missing = 0, reachedListed = 0;
    for (std::uint32_t z = 0; z < grid.slices; ++z)
        for (std::uint32_t y = 0; y < grid.tilesY; ++y)
            for (std::uint32_t x = 0; x < grid.tilesX; ++x) {
                const auto& list = gpu[grid.index(x, y, z)];
                std::vector<bool> reached(list.size(), false);
                const float ratio = grid.farPlane / grid.nearPlane;
                for (int s = 0; s < 64; ++s) {
                    const float px = std::min((float(x) + u(rng)) * float(grid.tileSize), float(width) - 1e-3f);
                    const float py = std::min((float(y) + u(rng)) * float(grid.tileSize), float(height) - 1e-3f);
                    const float d = grid.nearPlane * std::pow(ratio, (float(z) + u(rng)) / float(grid.slices));
                    const float ndcX = px / float(width) * 2 - 1, ndcY = py / float(height) * 2 - 1;
                    const vec3 p(ndcX * d / world.camera.projection[0][0], ndcY * d / world.camera.projection[1][1], -d);
                    for (std::uint32_t i : culling.sets().ranged) {
                        if (!cl::lightReaches(world.lights[i], world.camera.view, p)) continue;
                        auto it = std::find(list.begin(), list.end(), i);
                        if (it == list.end()) ++missing;
                        else reached[std::size_t(it - list.begin())] = true;
                    }
                }
                reachedListed += std::size_t(std::count(reached.begin(), reached.end(), true));
            }
    EXPECT_EQ(missing, 0u) << "a light reaching a point of a cluster is missing from its list";
    std::printf("cluster lists: %zu entries over %u clusters; false positives (reach no sampled point) %.1f%%\n", listed,
                grid.count(), 100.0 * (1.0 - double(reachedListed) / double(listed)));
    EXPECT_EQ(culling.readCounters().droppedEntries, 0u);
}

TEST_F(ClusterTest, SurfaceListsHoldEveryLightReachingTheirPixels) {
    runtime::Engine engine;
    buildLightField(engine, 600, 11);
    const int width = 317, height = 181;  // partial tiles on the right and top edges
    for (render::RenderPath path : {render::RenderPath::ForwardPlus, render::RenderPath::Deferred}) {
        SCOPED_TRACE(int(path));
        render::RendererSettings settings = test::sized(width, height, path);
        auto renderer = render::Renderer::create(settings);
        ASSERT_TRUE(renderer);
        ASSERT_TRUE(runtime::renderFrames(engine, **renderer, {}));
        const render::RenderWorld world = extractField(engine, float(width) / float(height));
        const auto gpu = render::diagnostics::readSurfaceLightLists(**renderer);
        const std::vector<float> topDown = (*renderer)->readDepth();
        const int tile = settings.clusters.surfaceTileSize, tilesX = (width + tile - 1) / tile;
        ASSERT_EQ(gpu.size(), std::size_t(tilesX) * std::size_t((height + tile - 1) / tile));
        // Conservative against the exact test over every ranged light (not only the froxels'): each pixel's
        // surface point, and every light reaching it must be in its tile's list.
        const cl::LightSets sets = cl::splitLights(world.lights);
        std::size_t pixels = 0, missing = 0, exact = 0, evaluated = 0, fallbacks = 0;
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x) {
                const float d = topDown[std::size_t(y) * width + std::size_t(x)];
                if (d <= 0.0f) continue;
                const int glY = height - 1 - y;
                const vec3 p = cl::surfacePoint(world.camera.projection, width, height, x, glY, d);
                const auto& list = gpu[std::size_t(glY / tile) * std::size_t(tilesX) + std::size_t(x / tile)];
                if (list.size() == 1 && list.front() == cl::kSurfaceFallback) {
                    ++fallbacks;
                    continue;
                }
                for (std::uint32_t i : sets.ranged) {
                    if (!cl::lightReaches(world.lights[i], world.camera.view, p)) continue;
                    ++exact;
                    missing += !std::binary_search(list.begin(), list.end(), i);
                }
                evaluated += list.size();
                ++pixels;
            }
        ASSERT_GT(pixels, 20000u);
        ASSERT_GT(exact, 10000u);
        EXPECT_EQ(missing, 0u) << "a light reaching a pixel's surface point is missing from its tile's list";
        EXPECT_EQ(fallbacks, 0u) << "no tile of this field has more than 256 candidates";
        // Against the CPU mirror of the same culling (bottom row first there).
        std::vector<float> bottomUp(topDown.size());
        for (int y = 0; y < height; ++y)
            std::copy_n(&topDown[std::size_t(height - 1 - y) * width], width, &bottomUp[std::size_t(y) * width]);
        const cl::Grid grid = cl::makeGrid(width, height, settings.clusters, world.camera, world.lights, sets);
        const auto cpuBottomUp = cl::cullSurfacesOnCpu(grid, tile, world.camera, world.lights,
                                                       cl::cullOnCpu(grid, world.camera, world.lights, sets), bottomUp);
        ASSERT_EQ(cpuBottomUp.size(), gpu.size());
        std::size_t listed = 0, mismatched = 0;
        for (std::size_t ty = 0; ty < gpu.size() / std::size_t(tilesX); ++ty)
            for (std::size_t tx = 0; tx < std::size_t(tilesX); ++tx) {
                const auto& g = gpu[ty * std::size_t(tilesX) + tx];
                const auto& c = cpuBottomUp[ty * std::size_t(tilesX) + tx];
                std::vector<std::uint32_t> diff;
                std::set_symmetric_difference(g.begin(), g.end(), c.begin(), c.end(), std::back_inserter(diff));
                listed += g.size();
                mismatched += diff.size();
            }
        // fp32 on both sides; a light whose range ends exactly at a surface point may land either way.
        EXPECT_LE(double(mismatched), 0.001 * double(listed)) << mismatched << " of " << listed << " (measured 2 of 6936)";
        // The surface lists' point: evaluations per pixel close to the exact count (measured 1.66x here).
        EXPECT_LE(double(evaluated) / double(exact), 1.8);
        std::printf("surface lists (%s, 600 lights, %dx%d, %d px tiles): %.2f evaluations per pixel for %.2f exact (%.2fx); "
                    "GPU vs CPU mirror %zu of %zu entries differ\n", path == render::RenderPath::Deferred ? "deferred" : "forward+",
                    width, height, tile, double(evaluated) / double(pixels), double(exact) / double(pixels),
                    double(evaluated) / double(exact), mismatched, listed);
    }
    render::RendererSettings bad = test::sized(width, height, render::RenderPath::ForwardPlus);
    bad.clusters.surfaceTileSize = 4;
    auto refused = render::Renderer::create(bad);
    ASSERT_FALSE(refused);
    EXPECT_NE(refused.error().toString().find("surfaceTileSize"), std::string::npos) << refused.error().toString();
}

TEST_F(ClusterTest, TilesWithTooManyCandidatesShadeFromTheirFroxelLists) {
    // 400 lights crowded over one spot: the tiles there have more candidates than the surface culling holds (256) and
    // fall back to their froxel lists (counted, nothing lost), so forward+ and deferred still render what
    // forward renders.
    runtime::Engine engine;
    auto& r = engine.registry();
    r.create(ecs::Transform{vec3(0, 2, 4), glm::angleAxis(-0.5f, vec3(1, 0, 0))}, ecs::Camera{0.9f, 0.1f});
    r.create(ecs::Transform{vec3(0), quat(1, 0, 0, 0), vec3(10, 1, 10)},
             ecs::MeshRenderer{*engine.assets().loadMesh("builtin:plane", {}), false}, ecs::Material{});
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (int i = 0; i < 400; ++i) {
        ecs::Light l;
        l.range = 1.5f;
        l.intensity = 0.05f;
        l.castsShadows = false;
        r.create(ecs::Transform{vec3(0.2f * u(rng), 0.3f + 0.1f * u(rng), 0.2f * u(rng))}, l);
    }
    const auto reference = test::renderScene(engine, test::sized(160, 90, render::RenderPath::Forward)).color;
    for (render::RenderPath path : {render::RenderPath::ForwardPlus, render::RenderPath::Deferred}) {
        SCOPED_TRACE(int(path));
        render::RendererSettings settings = test::sized(160, 90, path);
        settings.gpuTimings = render::RendererSettings::GpuTimings::Blocking;  // this frame's counters
        settings.clusters.maxLightsPerCluster = 512;  // the froxels hold all 400; the surface culling holds 256
        auto renderer = render::Renderer::create(settings);
        ASSERT_TRUE(renderer);
        runtime::SceneRenderOptions options;
        options.frames = 2;  // the first frame overflows the froxels' initial index pool, which then grows
        auto result = runtime::renderFrames(engine, **renderer, options);
        ASSERT_TRUE(result);
        EXPECT_EQ(result->frames.back().clusterDroppedEntries, 0u);
        EXPECT_GT(result->frames.back().surfaceFallbackTiles, 0u);
        const auto lists = render::diagnostics::readSurfaceLightLists(**renderer);
        auto isFallback = [](const std::vector<std::uint32_t>& l) { return l.size() == 1 && l.front() == cl::kSurfaceFallback; };
        EXPECT_TRUE(std::any_of(lists.begin(), lists.end(), isFallback));
        // The CPU mirror marks the same tiles (its candidate filter and cap are the shader's).
        const render::RenderWorld world = extractField(engine, 160.0f / 90.0f);
        const cl::LightSets sets = cl::splitLights(world.lights);
        const cl::Grid grid = cl::makeGrid(160, 90, settings.clusters, world.camera, world.lights, sets);
        const std::vector<float> topDown = (*renderer)->readDepth();
        std::vector<float> bottomUp(topDown.size());
        for (int y = 0; y < 90; ++y) std::copy_n(&topDown[std::size_t(89 - y) * 160], 160, &bottomUp[std::size_t(y) * 160]);
        const auto cpu = cl::cullSurfacesOnCpu(grid, grid.surfaceTile, world.camera, world.lights,
                                               cl::cullOnCpu(grid, world.camera, world.lights, sets), bottomUp);
        ASSERT_EQ(cpu.size(), lists.size());
        for (std::size_t i = 0; i < cpu.size(); ++i) EXPECT_EQ(isFallback(cpu[i]), isFallback(lists[i])) << "tile " << i;
        const auto cmp = test::compareImages((*renderer)->readColor(), reference, {});
        EXPECT_TRUE(cmp.match) << cmp.message;
    }
}

TEST_F(ClusterTest, OverflowingClustersAreCountedNotSilent) {
    runtime::Engine engine;
    buildLightField(engine, 200, 11);
    render::RendererSettings settings = test::sized(160, 90, render::RenderPath::ForwardPlus);
    settings.clusters.maxLightsPerCluster = 2;
    const runtime::SceneRenderResult result = test::renderScene(engine, settings);
    ASSERT_FALSE(result.frames.empty());
    const render::FrameStats& s = result.frames.back();
    EXPECT_GT(s.clustersOverflowing, 0u);
    EXPECT_GT(s.clusterDroppedEntries, 0u);
    EXPECT_LE(s.clusterEntries, s.clusters * 2u);
}

namespace {
content::ImageRgba8 renderPath(runtime::Engine& engine, render::RenderPath path, int w, int h, bool prepass = false) {
    render::RendererSettings settings = test::sized(w, h, path);
    settings.depthPrepass = prepass;
    return test::renderScene(engine, settings).color;
}
}  // namespace

TEST_F(ClusterTest, EveryPathRendersWhatForwardRenders) {
    // The showcase (IBL, sky, emission, procedural textures), a 400-light field, and the materials scene (every
    // texture map, alpha mask and blend, double-sided): forward+ and deferred against the forward reference.
    runtime::Engine showcase;
    ASSERT_TRUE(showcase.loadScene("showcase"));
    runtime::Engine field;
    buildLightField(field, 400, 5);
    runtime::Engine materials;
    ASSERT_TRUE(materials.loadScene(std::string(FACET_SOURCE_DIR) + "/tests/scenes/materials.json"));
    const std::pair<const char*, runtime::Engine*> scenes[] = {{"showcase", &showcase}, {"light field", &field}, {"materials", &materials}};
    for (const auto& [name, engine] : scenes) {
        SCOPED_TRACE(name);
        const auto reference = renderPath(*engine, render::RenderPath::Forward, 320, 180);
        for (render::RenderPath path : {render::RenderPath::ForwardPlus, render::RenderPath::Deferred}) {
            SCOPED_TRACE(path == render::RenderPath::Deferred ? "deferred" : "forward+");
            const auto other = renderPath(*engine, path, 320, 180);
            const auto cmp = test::compareImages(other, reference, {});
            EXPECT_TRUE(cmp.match) << cmp.message;
            // Forward+ evaluates the same lights in the same order: identical. Deferred rebuilds positions and
            // normals from the G-buffer (8-bit albedo, RG16 normals): measured at most 2/255 on every scene.
            EXPECT_LE(cmp.maxError * 255.0, path == render::RenderPath::Deferred ? 3.0 : 0.0) << cmp.message;
            std::printf("%s, %s vs forward: %s\n", name, path == render::RenderPath::Deferred ? "deferred" : "forward+",
                        cmp.message.c_str());
        }
        // The depth prepass (EQUAL test afterwards, masked draws excluded from it) changes nothing visible.
        for (render::RenderPath path : {render::RenderPath::Forward, render::RenderPath::ForwardPlus}) {
            const auto cmp = test::compareImages(renderPath(*engine, path, 320, 180, true), reference, {});
            EXPECT_TRUE(cmp.match) << "with depth prepass: " << cmp.message;
        }
    }
}
