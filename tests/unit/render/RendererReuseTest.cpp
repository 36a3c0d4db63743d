// One renderer, one scene after another (each in its own engine and asset cache): the second scene renders what
// a fresh renderer renders. Asset handles are per cache and a new cache starts at 0 again, so GPU copies and
// shadow casters keyed by handle alone drew the first scene's meshes for the second's (found by the soak test).
#include <gtest/gtest.h>

#include <facet/render/gl/Gl.hpp>
#include <facet/runtime/SceneRenderer.hpp>

#include "GlTestContext.hpp"
#include "ImageCompare.hpp"
#include "RenderScene.hpp"

using namespace facet;

class RendererReuseTest : public test::GlTest {};

TEST_F(RendererReuseTest, ASecondSceneRendersAsOnAFreshRenderer) {
    const std::string materials = std::string(FACET_SOURCE_DIR) + "/tests/scenes/materials.json";
    for (render::RenderPath path : {render::RenderPath::Forward, render::RenderPath::Deferred}) {
        SCOPED_TRACE(int(path));
        const render::RendererSettings settings = test::sized(160, 90, path);
        runtime::Engine second;
        ASSERT_TRUE(second.loadScene(materials));
        const content::ImageRgba8 fresh = test::renderScene(second, settings).color;

        auto renderer = render::Renderer::create(settings);
        ASSERT_TRUE(renderer);
        {
            runtime::Engine first;
            ASSERT_TRUE(first.loadScene("showcase"));
            ASSERT_TRUE(runtime::renderFrames(first, **renderer, {}));
        }
        runtime::Engine again;
        ASSERT_TRUE(again.loadScene(materials));
        auto reused = runtime::renderFrames(again, **renderer, {});
        ASSERT_TRUE(reused);
        const auto cmp = test::compareImages(reused->color, fresh, {});
        EXPECT_TRUE(cmp.match) << cmp.message;
        EXPECT_EQ(cmp.maxError, 0.0) << cmp.message;
    }
}
