// Content benchmarks: mesh topology (welding + OpenMesh adjacency) per million triangles, and glTF import.
// Run: build/bench/tests/facet_content_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <filesystem>

#include <facet/content/GltfImporter.hpp>
#include <facet/content/MeshTopology.hpp>
#include <facet/content/ProceduralMesh.hpp>

using namespace facet;

namespace {

void BM_Topology_DenseSphere(benchmark::State& state) {
    const content::MeshData sphere = content::makeUvSphere(1.0f, int(state.range(0)), int(state.range(0) / 2));
    for (auto _ : state) benchmark::DoNotOptimize(content::computeTopology(sphere));
    // Time per iteration divided by this is the cost per million triangles.
    state.counters["Mtriangles"] = double(sphere.triangleCount()) / 1e6;
}

void BM_Import_BoxTextured(benchmark::State& state) {
    const std::filesystem::path file =
        std::filesystem::path(FACET_TEST_ASSETS_DIR) / "gltf/BoxTextured/glTF-Binary/BoxTextured.glb";
    for (auto _ : state) {
        ecs::Registry r;
        content::AssetCache assets;
        auto result = content::importGltf(file, r, assets);
        if (!result) state.SkipWithError(result.error().toString().c_str());
        benchmark::DoNotOptimize(result);
    }
}

}  // namespace

BENCHMARK(BM_Topology_DenseSphere)->Arg(256)->Arg(1024)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Import_BoxTextured)->Unit(benchmark::kMicrosecond);
