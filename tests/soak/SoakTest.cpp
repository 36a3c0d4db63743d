// Soak: one renderer draws scene after scene, each loaded into a fresh engine, rendered for a while and unloaded
// (as the editor and a game switching levels do), for 10,000 frames in all ($FACET_SOAK_FRAMES overrides).
// After the first round (shader variants compiled, pools and caches filled) nothing may grow: the heap stays
// flat, resident memory within the driver's fluctuation, the GL objects alive in Facet's wrappers return to the same count after every scene,
// and KHR_debug reports no error and no warning. Label `soak`, outside the default run:
//   ctest --preset soak
#include <gtest/gtest.h>

#include <malloc.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <facet/render/gl/Gl.hpp>
#include <facet/runtime/SceneRenderer.hpp>

#include "GlTestContext.hpp"
#include "RenderScene.hpp"

using namespace facet;

namespace {

class SoakTest : public test::GlTest {};

// Bytes in use from malloc, every arena (the driver's buffer and texture storage on llvmpipe comes from it too).
std::size_t heapBytes() { return ::mallinfo2().uordblks; }

// Resident set size in bytes (/proc/self/statm: pages).
std::size_t residentBytes() {
    std::ifstream statm("/proc/self/statm");
    std::size_t size = 0, resident = 0;
    statm >> size >> resident;
    return resident * std::size_t(::sysconf(_SC_PAGESIZE));
}

int soakFrames() {
    const char* v = std::getenv("FACET_SOAK_FRAMES");
    return v && std::atoi(v) > 0 ? std::atoi(v) : 10000;
}

}  // namespace

TEST_F(SoakTest, SceneAfterSceneOnOneRendererNothingGrows) {
    const std::string source = FACET_SOURCE_DIR;
    const std::vector<std::string> scenes = {"showcase", "cages", source + "/tests/scenes/materials.json",
                                             source + "/tests/assets/gltf/BoxTextured/glTF-Binary/BoxTextured.glb",
                                             source + "/tests/scenes/hard_cases.json", source + "/tests/scenes/eight_lights.json"};
    const int framesPerScene = 50;
    const int total = soakFrames();
    render::RendererSettings settings = test::sized(96, 54, render::RenderPath::Deferred);
    settings.gpuTimings = render::RendererSettings::GpuTimings::Off;
    auto renderer = render::Renderer::create(settings);
    ASSERT_TRUE(renderer) << renderer.error().toString();

    // Compared at the same point of every round, after its last scene: between rounds the renderer still holds
    // the GPU copies of the scene it drew last (until a frame from another asset cache arrives).
    std::size_t baselineMemory = 0, baselineHeap = 0, peakMemory = 0, endMemory = 0, endHeap = 0;
    std::int64_t baselineObjects = -1;
    int frames = 0, loads = 0;
    while (frames < total) {
        for (const std::string& scene : scenes) {
            {
                runtime::Engine engine;
                ASSERT_TRUE(engine.loadScene(scene)) << scene;
                runtime::SceneRenderOptions options;
                options.frames = framesPerScene;
                auto rendered = runtime::renderFrames(engine, **renderer, options);
                ASSERT_TRUE(rendered) << scene << ": " << rendered.error().toString();
                frames += framesPerScene;
                ++loads;
            }  // unloaded
            const std::int64_t objects = render::gl::liveObjectCount();
            const std::size_t memory = residentBytes();
            if (loads == int(scenes.size())) {  // the first round done: the baseline
                baselineMemory = memory;
                baselineHeap = heapBytes();
                baselineObjects = objects;
            } else if (loads > int(scenes.size()) && scene == scenes.back()) {
                // The same point of the round each time: after the last scene.
                EXPECT_EQ(objects, baselineObjects) << "GL objects alive after round " << loads / int(scenes.size());
            }
            if (scene == scenes.back()) {
                endMemory = memory;
                endHeap = heapBytes();
                std::printf("soak: round %d: resident %.1f MiB, malloc in use %.1f MiB, %lld GL objects\n", loads / int(scenes.size()),
                            double(memory) / (1 << 20), double(endHeap) / (1 << 20), static_cast<long long>(objects));
            }
            peakMemory = std::max(peakMemory, memory);
            EXPECT_EQ(render::gl::takeErrorCount(), 0) << scene;
            EXPECT_EQ(render::gl::takeDebugWarningCount(), 0) << scene;
            if (frames >= total) break;
        }
    }
    std::printf("soak: %d frames, %d scene loads; after the first round resident %.1f MiB and malloc %.1f MiB, after the last "
                "%.1f and %.1f (resident peak %.1f); %lld GL objects alive after each round\n",
                frames, loads, double(baselineMemory) / (1 << 20), double(baselineHeap) / (1 << 20), double(endMemory) / (1 << 20),
                double(endHeap) / (1 << 20), double(peakMemory) / (1 << 20), static_cast<long long>(baselineObjects));
    ASSERT_GT(loads, int(scenes.size()) * 2) << "too few frames to compare rounds";
    // The heap is the leak measure: a mesh or texture kept per scene load would add its bytes 200 times (measured
    // over 10,000 frames: +1.0 MiB, all in the first rounds, then flat). Resident memory also holds what the driver
    // maps outside malloc and what malloc has freed but not returned, and moves by 30 MiB from round to round
    // (measured +29 MiB after the last round, peak +36, at a flat heap), so its bound only catches growth beyond.
    EXPECT_LT(double(endHeap) - double(baselineHeap), 4.0 * (1 << 20)) << "the heap grew";
    EXPECT_LT(double(endMemory) - double(baselineMemory), 48.0 * (1 << 20)) << "resident memory grew";
}
