// Batched mesh submission (render/src/passes/DrawBatches.hpp) through the public renderer: draws that share a
// mesh, state and textures become one instanced draw call whatever their materials; every instance still shades
// with its own transform and material; blended draws merge only while back-to-front order allows; anything a draw
// call holds constant (mirroring, double-sidedness, textures and their UV transforms) splits batches.
#include <gtest/gtest.h>

#include <facet/content/ProceduralMesh.hpp>
#include <facet/ecs/Components.hpp>
#include <facet/render/extract/ExtractRenderWorld.hpp>
#include <facet/runtime/SceneRenderer.hpp>

#include "GlTestContext.hpp"
#include "RenderScene.hpp"

using namespace facet;

namespace {

class DrawBatchTest : public test::GlTest {};

ecs::Entity addCamera(runtime::Engine& engine, const vec3& at) {
    return engine.registry().create(ecs::Transform{at}, ecs::Camera{0.9f, 0.1f, 2.0f, 1.0f / 60.0f, 100.0f});
}

ecs::Material emissiveOnly(const vec3& emission) {
    ecs::Material m;
    m.baseColorFactor = vec4(0.0f, 0.0f, 0.0f, 1.0f);
    m.metallic = 0.0f;
    m.emissive = emission;
    return m;
}

std::size_t lastFrameBatches(runtime::Engine& engine, const render::RendererSettings& settings) {
    const runtime::SceneRenderResult r = test::renderScene(engine, settings);
    return r.frames.empty() ? 0 : r.frames.back().drawBatches;
}

}  // namespace

TEST_F(DrawBatchTest, OneMeshWithAMaterialPerEntityIsOneDrawCallPerPass) {
    runtime::Engine engine;
    addCamera(engine, vec3(0, 0, 12));
    const MeshHandle cube = *engine.assets().loadMesh("builtin:cube", {});
    for (int i = 0; i < 300; ++i) {
        ecs::Material m;
        m.baseColorFactor = vec4(float(i % 7) / 7.0f, float(i % 5) / 5.0f, 0.5f, 1.0f);
        m.roughness = 0.2f + 0.002f * float(i);
        engine.registry().create(ecs::Transform{vec3(float(i % 20) - 10.0f, float(i / 20) - 7.0f, 0.0f), quat(1, 0, 0, 0), vec3(0.4f)},
                                 ecs::MeshRenderer{cube}, m);
    }
    EXPECT_EQ(lastFrameBatches(engine, test::sized(160, 90)), 1u);
    render::RendererSettings prepass = test::sized(160, 90);
    prepass.depthPrepass = true;
    EXPECT_EQ(lastFrameBatches(engine, prepass), 2u);  // the prepass's batch and the opaque pass's
    EXPECT_EQ(lastFrameBatches(engine, test::sized(160, 90, render::RenderPath::Deferred)), 1u);
}

// A mix-up between instance, draw record and material would show another cube's emission at a cube's centre.
// (readHdr gives scene radiance: the exposure the target was written with is divided out.)
TEST_F(DrawBatchTest, EveryInstanceShadesWithItsOwnTransformAndMaterial) {
    for (render::RenderPath path : {render::RenderPath::Forward, render::RenderPath::Deferred}) {
        SCOPED_TRACE(int(path));
        runtime::Engine engine;
        addCamera(engine, vec3(0, 0, 10));
        const MeshHandle cube = *engine.assets().loadMesh("builtin:cube", {});
        std::vector<vec3> centres, emissions;
        for (int y = 0; y < 3; ++y)
            for (int x = 0; x < 5; ++x) {
                const int i = y * 5 + x;
                centres.push_back(vec3(2.0f * float(x - 2), 2.0f * float(y - 1), -float(i % 4)));  // depths interleave
                emissions.push_back(vec3(1.0f + float(i), 20.0f - float(i), 0.5f + 0.25f * float(i)));
                engine.registry().create(ecs::Transform{centres.back()}, ecs::MeshRenderer{cube}, emissiveOnly(emissions.back()));
            }
        runtime::SceneRenderOptions options;
        options.readHdr = true;
        const render::RendererSettings settings = test::sized(320, 180, path);
        const runtime::SceneRenderResult r = test::renderScene(engine, settings, options);
        ASSERT_EQ(r.hdr.width, 320);
        ASSERT_EQ(r.frames.back().drawBatches, 1u);
        render::ExtractSettings es;
        es.aspect = 320.0f / 180.0f;
        const render::RenderWorld world = render::extractRenderWorld(engine.registry(), es);
        const mat4 viewProjection = world.camera.projection * world.camera.view;
        for (std::size_t i = 0; i < centres.size(); ++i) {
            const vec4 clip = viewProjection * vec4(centres[i] - world.origin, 1.0f);
            const int px = int((clip.x / clip.w * 0.5f + 0.5f) * 320.0f), py = int((0.5f - clip.y / clip.w * 0.5f) * 180.0f);
            ASSERT_TRUE(px >= 0 && px < 320 && py >= 0 && py < 180) << "cube " << i;
            const float* p = &r.hdr.pixels[(std::size_t(py) * 320 + std::size_t(px)) * 4];
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(p[c], emissions[i][c], 2e-3f * emissions[i][c]) << "cube " << i << " channel " << c;  // fp16 target
        }
    }
}

TEST_F(DrawBatchTest, BlendedDrawsMergeOnlyWhileBackToFrontOrderAllows) {
    auto build = [](runtime::Engine& engine, bool alternateMeshes) {
        addCamera(engine, vec3(0, 0, 10));
        const MeshHandle a = *engine.assets().loadMesh("builtin:cube", {});
        const MeshHandle b = alternateMeshes ? engine.assets().addMesh(content::makeCube(0.4f), "test:small-cube") : a;
        ecs::Material glass;
        glass.alphaMode = ecs::AlphaMode::Blend;
        glass.baseColorFactor = vec4(0.8f, 0.8f, 1.0f, 0.4f);
        for (int i = 0; i < 6; ++i)
            engine.registry().create(ecs::Transform{vec3(0.3f * float(i), 0.0f, -2.0f * float(i))}, ecs::MeshRenderer{i % 2 ? b : a}, glass);
    };
    runtime::Engine same, alternating;
    build(same, false);
    build(alternating, true);
    EXPECT_EQ(lastFrameBatches(same, test::sized(160, 90)), 1u);
    EXPECT_EQ(lastFrameBatches(alternating, test::sized(160, 90)), 6u);  // far to near alternates the mesh
}

TEST_F(DrawBatchTest, OpaqueDrawsOfOneKeyMergeAcrossDepthOrder) {
    runtime::Engine engine;
    addCamera(engine, vec3(0, 0, 10));
    const MeshHandle a = *engine.assets().loadMesh("builtin:cube", {});
    const MeshHandle b = engine.assets().addMesh(content::makeCube(0.4f), "test:small-cube");
    for (int i = 0; i < 10; ++i)
        engine.registry().create(ecs::Transform{vec3(0.0f, 0.0f, -float(i))}, ecs::MeshRenderer{i % 2 ? b : a}, ecs::Material{});
    EXPECT_EQ(lastFrameBatches(engine, test::sized(160, 90)), 2u);
}

TEST_F(DrawBatchTest, MirroringDoubleSidednessAndTextureTransformsSplitBatches) {
    runtime::Engine engine;
    addCamera(engine, vec3(0, 0, 10));
    const MeshHandle cube = *engine.assets().loadMesh("builtin:cube", {});
    content::ImageRgba8 image{2, 2, std::vector<std::uint8_t>(16, 200)};
    const TextureHandle texture = engine.assets().addTexture(image, content::ColorSpace::Srgb, "test:grey");
    auto& r = engine.registry();
    ecs::Material plain;
    r.create(ecs::Transform{vec3(-3, 0, 0)}, ecs::MeshRenderer{cube}, plain);
    r.create(ecs::Transform{vec3(-2, 0, 0)}, ecs::MeshRenderer{cube}, plain);                                      // batch 1
    r.create(ecs::Transform{vec3(-1, 0, 0), quat(1, 0, 0, 0), vec3(-1, 1, 1)}, ecs::MeshRenderer{cube}, plain);  // 2: mirrored
    ecs::Material twoSided = plain;
    twoSided.doubleSided = true;
    r.create(ecs::Transform{vec3(0, 0, 0)}, ecs::MeshRenderer{cube}, twoSided);  // 3
    ecs::Material textured = plain;
    textured.baseColorTexture = texture;
    r.create(ecs::Transform{vec3(1, 0, 0)}, ecs::MeshRenderer{cube}, textured);  // 4
    r.create(ecs::Transform{vec3(2, 0, 0)}, ecs::MeshRenderer{cube}, textured);  // same texture and transform: 4
    ecs::Material shifted = textured;
    shifted.baseColorTransform.offset = vec2(0.5f, 0.0f);
    r.create(ecs::Transform{vec3(3, 0, 0)}, ecs::MeshRenderer{cube}, shifted);  // 5: another UV transform
    EXPECT_EQ(lastFrameBatches(engine, test::sized(160, 90)), 5u);
}
