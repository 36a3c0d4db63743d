// The editor's picking cost: one click builds a reference::RayQuery (an Embree BVH over the render world's
// triangles, the SDF trees as they are) and casts one ray. Scenes: the showcase, and a grid of N UV spheres
// (64x32 segments, 4,032 triangles each), so the cost per million triangles can be read off.
// Run: build/bench/tests/facet_pick_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <cmath>

#include <facet/content/BuiltinScenes.hpp>
#include <facet/ecs/Components.hpp>
#include <facet/ecs/Hierarchy.hpp>
#include <facet/reference/RayQuery.hpp>
#include <facet/render/extract/ExtractRenderWorld.hpp>

using namespace facet;

namespace {

void pickLoop(benchmark::State& state, const ecs::Registry& r, const content::AssetCache& assets) {
    const render::RenderWorld world = render::extractRenderWorld(r, {});
    std::size_t hits = 0;
    for (auto _ : state) {
        const reference::RayQuery query(world, assets);
        const auto hit = query.cast(glm::dvec3(0.0), glm::dvec3(0.0, 0.0, -1.0));  // from the camera down -Z
        hits += hit.has_value();
        benchmark::DoNotOptimize(hit);
    }
    std::size_t triangles = 0;
    for (std::size_t i = 0; i < world.draws.size(); ++i)
        if (const content::MeshAsset* m = assets.mesh(world.draws.mesh[i])) triangles += m->data.triangleCount();
    state.counters["Mtriangles"] = double(triangles) / 1e6;
    state.counters["hit"] = double(hits) / double(std::max<std::int64_t>(state.iterations(), 1));
}

void BM_Pick_Showcase(benchmark::State& state) {
    ecs::Registry r;
    content::AssetCache assets;
    if (auto loaded = content::loadBuiltinScene("showcase", r, assets); !loaded) {
        state.SkipWithError(loaded.error().toString().c_str());
        return;
    }
    ecs::updateWorldTransforms(r);
    pickLoop(state, r, assets);
}

// N UV spheres in a grid 10 m ahead of a camera at (0, 0, 5) looking down -Z; false when the mesh fails.
bool sphereGrid(ecs::Registry& r, content::AssetCache& assets, int n, benchmark::State& state) {
    const auto sphere = assets.loadMesh("builtin:sphere", {});
    if (!sphere) {
        state.SkipWithError(sphere.error().toString().c_str());
        return false;
    }
    const int side = int(std::ceil(std::sqrt(double(n))));
    for (int i = 0; i < n; ++i) {
        const ecs::Entity e = r.create();
        r.emplace<ecs::Transform>(e, ecs::Transform{glm::vec3(float(i % side) * 2.5f, float(i / side) * 2.5f, -10.0f)});
        r.emplace<ecs::MeshRenderer>(e, ecs::MeshRenderer{*sphere});
    }
    const ecs::Entity camera = r.create();
    r.emplace<ecs::Transform>(camera, ecs::Transform{glm::vec3(0.0f, 0.0f, 5.0f)});
    r.emplace<ecs::Camera>(camera);
    ecs::updateWorldTransforms(r);
    return true;
}

void BM_Pick_SphereGrid(benchmark::State& state) {
    ecs::Registry r;
    content::AssetCache assets;
    if (sphereGrid(r, assets, int(state.range(0)), state)) pickLoop(state, r, assets);
}

// A cast alone, on a query built once (the editor keeps it while the scene's draws do not change).
void BM_Pick_CastOnly_SphereGrid(benchmark::State& state) {
    ecs::Registry r;
    content::AssetCache assets;
    if (!sphereGrid(r, assets, 1000, state)) return;
    const render::RenderWorld world = render::extractRenderWorld(r, {});
    const reference::RayQuery query(world, assets);
    std::size_t hits = 0;
    for (auto _ : state) {
        const auto hit = query.cast(glm::dvec3(0.0), glm::dvec3(0.0, 0.0, -1.0));  // the first sphere, 15 m ahead
        hits += hit.has_value();
        benchmark::DoNotOptimize(hit);
    }
    state.counters["hit"] = double(hits) / double(std::max<std::int64_t>(state.iterations(), 1));
}

}  // namespace

BENCHMARK(BM_Pick_Showcase)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Pick_CastOnly_SphereGrid)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Pick_SphereGrid)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);
