// The frame graph culls what nobody reads and pools transient textures; the renderer declares only the passes
// and compiles only the shader variants a scene needs.
#include <gtest/gtest.h>

#include <algorithm>

#include <facet/ecs/Components.hpp>
#include <facet/render/RendererDiagnostics.hpp>
#include <facet/render/internal/graph/FrameGraph.hpp>
#include <facet/runtime/SceneRenderer.hpp>

#include "GlTestContext.hpp"

using namespace facet;
using render::graph::FrameGraph;
using render::graph::PassBuilder;
using render::graph::PassResources;
using render::graph::TextureId;

namespace {
class FrameGraphTest : public test::GlTest {};

const render::graph::TextureDesc kSmall{16, 16, render::gl::Format::Rgba16F};
}  // namespace

namespace {
core::Expected<void> ok() { return {}; }
}  // namespace

TEST_F(FrameGraphTest, CullsPassesWhoseOutputsNobodyReadsAndPoolsTransients) {
    render::graph::TexturePool pool;
    render::graph::PassTimers timers;
    render::gl::Texture2D output = render::gl::Texture2D::create(16, 16, render::gl::Format::Rgba8);
    std::vector<std::string> ran;
    const render::gl::Texture2D* firstFrameTexture = nullptr;
    for (int frame = 0; frame < 2; ++frame) {
        FrameGraph g(pool, timers);
        TextureId out = g.importTexture("output", output);
        TextureId a, b;
        g.addPass("makes a", [&](PassBuilder& p) { a = p.writeColor(p.createTexture("a", kSmall)); },
                  [&](const PassResources& r) {
                      ran.push_back("makes a");
                      if (frame == 0) firstFrameTexture = &r.texture(a);
                      else EXPECT_EQ(&r.texture(a), firstFrameTexture) << "the pool reuses last frame's texture";
                      return ok();
                  });
        g.addPass("debug view", [&](PassBuilder& p) { (void)p.writeColor(p.createTexture("debug", kSmall)); },
                  [&](const PassResources&) {
                      ran.push_back("debug view");
                      return ok();
                  });
        g.addPass("uses a", [&](PassBuilder& p) { p.read(a); b = p.writeColor(p.createTexture("b", kSmall)); },
                  [&](const PassResources&) {
                      ran.push_back("uses a");
                      return ok();
                  });
        g.addPass("final", [&](PassBuilder& p) { p.read(b); out = p.writeColor(out); }, [&](const PassResources& r) {
            ran.push_back("final");
            EXPECT_TRUE(r.framebuffer());
            return ok();
        });
        g.markOutput(out);
        ASSERT_TRUE(g.compile());
        const auto records = g.execute();
        ASSERT_TRUE(records);
        ASSERT_EQ(records->size(), 4u);
        EXPECT_TRUE((*records)[1].culled) << "nobody reads the debug target";
        EXPECT_FALSE((*records)[0].culled || (*records)[2].culled || (*records)[3].culled);
        pool.endFrame();
    }
    EXPECT_EQ(ran, (std::vector<std::string>{"makes a", "uses a", "final", "makes a", "uses a", "final"}));
    // "a" and "b" overlap in "uses a", so they need two textures; the culled debug target none.
    EXPECT_EQ(pool.textureCount(), 2u);
    EXPECT_EQ(pool.bytes(), 2 * render::graph::bytesOf(kSmall));
}

TEST_F(FrameGraphTest, TransientsWithDisjointLifetimesShareOneTexture) {
    render::graph::TexturePool pool;
    render::graph::PassTimers timers;
    render::gl::Texture2D output = render::gl::Texture2D::create(16, 16, render::gl::Format::Rgba8);
    FrameGraph g(pool, timers);
    TextureId out = g.importTexture("output", output);
    TextureId a, b, c;
    const render::gl::Texture2D *ta = nullptr, *tc = nullptr;
    g.addPass("a", [&](PassBuilder& p) { a = p.writeColor(p.createTexture("a", kSmall)); }, [&](const PassResources& r) {
        ta = &r.texture(a);
        return ok();
    });
    g.addPass("b", [&](PassBuilder& p) { p.read(a); b = p.writeColor(p.createTexture("b", kSmall)); }, [](const PassResources&) { return ok(); });
    g.addPass("c", [&](PassBuilder& p) { p.read(b); c = p.writeColor(p.createTexture("c", kSmall)); }, [&](const PassResources& r) {
        tc = &r.texture(c);
        return ok();
    });
    g.addPass("out", [&](PassBuilder& p) { p.read(c); out = p.writeColor(out); }, [](const PassResources&) { return ok(); });
    g.markOutput(out);
    ASSERT_TRUE(g.compile());
    ASSERT_TRUE(g.execute());
    EXPECT_EQ(ta, tc) << "a is dead once b is written, so c reuses its texture";
    EXPECT_EQ(pool.textureCount(), 2u);
}

TEST_F(FrameGraphTest, UsingAVersionALaterWriteReplacedIsRefusedWhenTheGraphIsBuilt) {
    render::graph::TexturePool pool;
    render::graph::PassTimers timers;
    render::gl::Texture2D target = render::gl::Texture2D::create(16, 16, render::gl::Format::Rgba8);
    FrameGraph g(pool, timers);
    const TextureId first = g.importTexture("hdr", target);
    TextureId second;
    g.addPass("opaque", [&](PassBuilder& p) { second = p.writeColor(first); }, [](const PassResources&) { return ok(); });
    EXPECT_EQ(second.index, first.index);
    EXPECT_EQ(second.version, first.version + 1);
    g.addPass("sky", [&](PassBuilder& p) { (void)p.writeColor(p.read(first)); }, [](const PassResources&) { return ok(); });
    g.markOutput(second);
    const auto compiled = g.compile();
    ASSERT_FALSE(compiled) << "the sky pass read the hdr target as it was before the opaque pass";
    EXPECT_NE(compiled.error().message.find("pass 'sky' uses version 0 of 'hdr'"), std::string::npos) << compiled.error().toString();

    // Reading a created texture no pass has written, and using a texture handle's index as a buffer, are refused too.
    FrameGraph h(pool, timers);
    h.addPass("reads nothing written", [&](PassBuilder& p) { p.read(p.createTexture("t", kSmall)); }, [](const PassResources&) { return ok(); });
    const auto unwritten = h.compile();
    ASSERT_FALSE(unwritten);
    EXPECT_NE(unwritten.error().message.find("reads 't' before any pass wrote it"), std::string::npos) << unwritten.error().toString();
    FrameGraph k(pool, timers);
    const TextureId t = k.importTexture("t", target);
    k.addPass("confused", [&](PassBuilder& p) { p.read(render::graph::BufferId{t.index, 0}); }, [](const PassResources&) { return ok(); });
    const auto confused = k.compile();
    ASSERT_FALSE(confused);
    EXPECT_NE(confused.error().message.find("uses texture 't' as a buffer"), std::string::npos) << confused.error().toString();
}

TEST_F(FrameGraphTest, BufferWritesKeepTheirProducersAndAFailingPassStopsTheFrameNamingIt) {
    render::graph::TexturePool pool;
    render::graph::PassTimers timers;
    render::gl::Texture2D target = render::gl::Texture2D::create(16, 16, render::gl::Format::Rgba8);
    render::gl::Buffer listsBuffer = render::gl::Buffer::create(64, nullptr, true);
    render::gl::Buffer unreadBuffer = render::gl::Buffer::create(64, nullptr, true);
    std::vector<std::string> ran;
    FrameGraph g(pool, timers);
    TextureId out = g.importTexture("output", target);
    render::graph::BufferId lists = g.importBuffer("lists", listsBuffer);
    const render::graph::BufferId unread = g.importBuffer("unread", unreadBuffer);
    g.addPass("culling", [&](PassBuilder& p) { lists = p.write(lists); }, [&](const PassResources& r) {
        EXPECT_EQ(&r.buffer(lists), &listsBuffer);
        ran.push_back("culling");
        return ok();
    });
    g.addPass("unread culling", [&](PassBuilder& p) { (void)p.write(unread); }, [&](const PassResources&) {
        ran.push_back("unread culling");
        return ok();
    });
    g.addPass("shading", [&](PassBuilder& p) { p.read(lists); out = p.writeColor(out); }, [&](const PassResources&) -> core::Expected<void> {
        ran.push_back("shading");
        return core::fail("", "", "shader variant failed to build");
    });
    g.addPass("after", [&](PassBuilder& p) { out = p.writeColor(p.read(out)); }, [&](const PassResources&) {
        ran.push_back("after");
        return ok();
    });
    g.markOutput(out);
    ASSERT_TRUE(g.compile());
    const auto records = g.execute();
    ASSERT_FALSE(records);
    EXPECT_EQ(records.error().field, "pass shading");
    EXPECT_EQ(ran, (std::vector<std::string>{"culling", "shading"})) << "the buffer's writer lives, the unread one is culled, nothing runs after the failure";
}

TEST_F(FrameGraphTest, PersistentTexturesKeepTheirContentsAcrossFramesUntilUndeclared) {
    render::graph::TexturePool pool;
    render::graph::PassTimers timers;
    render::gl::Texture2D target = render::gl::Texture2D::create(16, 16, render::gl::Format::Rgba8);
    const render::gl::Texture2D* history = nullptr;
    auto frame = [&](const render::graph::TextureDesc& desc, bool& isNew) {
        FrameGraph g(pool, timers);
        TextureId out = g.importTexture("output", target);
        TextureId h = g.persistentTexture("taa history", desc);
        g.addPass("resolve", [&](PassBuilder& p) { p.read(h); h = p.write(h); out = p.writeColor(out); }, [&](const PassResources& r) {
            isNew = r.isNew(h);
            history = &r.texture(h);
            return ok();
        });
        g.markOutput(out);
        EXPECT_TRUE(g.compile());
        EXPECT_TRUE(g.execute());
        pool.endFrame();
    };
    bool isNew = false;
    frame(kSmall, isNew);
    EXPECT_TRUE(isNew) << "made this frame: no history yet";
    const render::gl::Texture2D* first = history;
    frame(kSmall, isNew);
    EXPECT_FALSE(isNew);
    EXPECT_EQ(history, first) << "the same texture, with last frame's contents";
    EXPECT_EQ(pool.persistentCount(), 1u);
    frame({32, 16, kSmall.format}, isNew);
    EXPECT_TRUE(isNew) << "a new size remakes it";
    EXPECT_EQ(pool.bytes(), render::graph::bytesOf({32, 16, kSmall.format}));
    for (int idle = 1; idle < 3; ++idle) pool.endFrame();
    EXPECT_EQ(pool.persistentCount(), 1u) << "kept through 2 frames without a declaration";
    pool.endFrame();
    EXPECT_EQ(pool.persistentCount(), 0u) << "freed after 3, as transients are";
    (void)pool.persistent("dof history", kSmall);
    pool.releasePersistent("dof history");
    EXPECT_EQ(pool.persistentCount(), 0u) << "or when its feature lets it go";
}

TEST_F(FrameGraphTest, TheBlackboardHoldsOneEntryPerType) {
    render::graph::Blackboard board;
    struct Lists {
        render::graph::BufferId froxels;
    };
    EXPECT_EQ(board.find<Lists>(), nullptr);
    board.put(Lists{{3, 1}});
    board.put(Lists{{3, 2}});
    ASSERT_NE(board.find<Lists>(), nullptr);
    EXPECT_EQ(board.get<Lists>().froxels.version, 2u) << "a put replaces";
}

namespace {
struct SceneRun {
    render::FrameStats stats;
    std::vector<std::string> variants;
};

SceneRun renderScene(bool rich) {
    runtime::Engine engine;
    auto& r = engine.registry();
    r.create(ecs::Transform{vec3(0, 0, 4)}, ecs::Camera{});
    ecs::Material opaque;
    r.create(ecs::Transform{}, ecs::MeshRenderer{*engine.assets().loadMesh("builtin:sphere", {})}, opaque);
    ecs::Light point;
    point.castsShadows = rich;  // the plain scene has no shadow-casting light: no prepass, no stencil pass
    r.create(ecs::Transform{vec3(2, 2, 2)}, point);
    if (rich) {
        ecs::Material glass;
        glass.alphaMode = ecs::AlphaMode::Blend;
        glass.baseColorFactor.a = 0.5f;
        r.create(ecs::Transform{vec3(1, 0, 0)}, ecs::MeshRenderer{*engine.assets().loadMesh("builtin:cube", {})}, glass);
        ecs::Light spot;
        spot.type = ecs::LightType::Spot;
        r.create(ecs::Transform{vec3(0, 3, 0)}, spot);
        r.create(ecs::Environment{});
    }
    render::RendererSettings settings;
    settings.width = 64;
    settings.height = 36;
    auto renderer = render::Renderer::create(settings);
    EXPECT_TRUE(renderer);
    auto result = runtime::renderFrames(engine, **renderer, {});
    EXPECT_TRUE(result) << result.error().toString();
    return {result->frames.back(), render::diagnostics::shaders(**renderer).variantKeys()};
}

bool anyVariantWith(const std::vector<std::string>& keys, const std::string& define) {
    return std::any_of(keys.begin(), keys.end(), [&](const std::string& k) { return k.find(define + ";") != std::string::npos; });
}
std::vector<std::string> passNames(const render::FrameStats& s) {
    std::vector<std::string> names;
    for (const auto& p : s.passes) names.push_back(p.name);
    return names;
}
}  // namespace

TEST_F(FrameGraphTest, ASceneRunsAndCompilesOnlyWhatItUses) {
    const SceneRun plain = renderScene(false);
    EXPECT_EQ(passNames(plain.stats), (std::vector<std::string>{"opaque", "tonemap"}));
    for (const char* define : {"HAS_IBL", "HAS_SPOT_LIGHTS", "HAS_DIRECTIONAL_LIGHTS", "HAS_OCCLUSION_MAP", "HAS_SHADOW_MASK"})
        EXPECT_FALSE(anyVariantWith(plain.variants, define)) << define;
    for (const std::string& k : plain.variants) EXPECT_FALSE(k.starts_with("shadow_")) << k;
    EXPECT_EQ(plain.stats.memory.shadows, 0u);
    EXPECT_EQ(plain.stats.memory.targets, 64u * 36u * (8u + 4u + 4u)) << "depth without stencil";
    EXPECT_TRUE(anyVariantWith(plain.variants, "HAS_POINT_LIGHTS"));
    for (const std::string& k : plain.variants)  // the DFG table serves every material; no environment bake ran
        if (k.starts_with("ibl/")) {
            EXPECT_EQ(k, "ibl/dfg.comp;|");
        }
    EXPECT_EQ(plain.stats.memory.environment, 64u * 64u * 8u) << "only the DFG table";

    const SceneRun rich = renderScene(true);
    // Shadow-casting lights: depth first, then the stencil volumes, then shading that reads their mask.
    EXPECT_EQ(passNames(rich.stats),
              (std::vector<std::string>{"depth prepass", "shadow volumes", "opaque", "sky", "transparent", "tonemap"}));
    EXPECT_TRUE(anyVariantWith(rich.variants, "HAS_SHADOW_MASK"));
    EXPECT_EQ(rich.stats.shadows.shadowedLights, 2u);
    EXPECT_GT(rich.stats.memory.shadows, 0u);
    EXPECT_EQ(rich.stats.memory.targets, 64u * 36u * (8u + 8u + 4u)) << "depth with stencil";
    EXPECT_TRUE(anyVariantWith(rich.variants, "HAS_IBL"));
    EXPECT_TRUE(anyVariantWith(rich.variants, "HAS_SPOT_LIGHTS"));
    EXPECT_GT(rich.stats.memory.environment, plain.stats.memory.environment);
    for (const auto& p : rich.stats.passes) EXPECT_GE(p.cpuMs, 0.0) << p.name;
}

TEST_F(FrameGraphTest, PooledTexturesUnusedForThreeFramesAreFreed) {
    // docs/architecture.md: transient textures are freed after 3 frames in which nobody acquired them.
    render::graph::TexturePool pool;
    const render::gl::Texture2D* t = pool.acquire(kSmall);
    ASSERT_NE(t, nullptr);
    pool.release(t);
    pool.endFrame();
    EXPECT_EQ(pool.textureCount(), 1u);
    for (int idle = 1; idle < 3; ++idle) {
        pool.endFrame();
        EXPECT_EQ(pool.textureCount(), 1u) << "kept after " << idle << " idle frames";
    }
    pool.endFrame();
    EXPECT_EQ(pool.textureCount(), 0u) << "freed after 3 idle frames";
    EXPECT_EQ(pool.bytes(), 0u);
}
