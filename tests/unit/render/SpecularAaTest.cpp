// Geometric specular anti-aliasing: a flat surface is untouched (its normal does not vary), a dense normal map
// seen from afar sparkles less (neighbouring pixels differ less) with it on.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <facet/ecs/Components.hpp>
#include <facet/runtime/SceneRenderer.hpp>

#include "GlTestContext.hpp"
#include "RenderScene.hpp"

using namespace facet;

namespace {
class SpecularAaTest : public test::GlTest {};

content::ImageRgbaF renderPlane(bool bumpy, bool antiAliased) {
    runtime::Engine engine;
    auto& r = engine.registry();
    r.create(ecs::Transform{vec3(0, 1.0f, 6), glm::angleAxis(-0.2f, vec3(1, 0, 0))}, ecs::Camera{0.6f, 0.05f});
    ecs::Material m;
    m.metallic = 1.0f;
    m.roughness = 0.08f;
    if (bumpy) {
        // 256^2 random tilts of up to ~35 degrees: far more normal detail than pixels cover at this distance.
        std::mt19937 rng(4);
        std::uniform_real_distribution<float> u(-0.35f, 0.35f);
        content::ImageRgba8 normals{256, 256, {}};
        for (int i = 0; i < 256 * 256; ++i) {
            const vec3 n = glm::normalize(vec3(u(rng), u(rng), 0.6f));
            for (float c : {n.x, n.y, n.z}) normals.pixels.push_back(std::uint8_t(std::lround((c * 0.5f + 0.5f) * 255.0f)));
            normals.pixels.push_back(255);
        }
        m.normalTexture = engine.assets().addTexture(normals, content::ColorSpace::Linear, "test:random normals");
        m.normalTransform.scale = vec2(8.0f);
    }
    r.create(ecs::Transform{vec3(0), quat(1, 0, 0, 0), vec3(8, 1, 8)}, ecs::MeshRenderer{*engine.assets().loadMesh("builtin:plane", {})}, m);
    ecs::Light light;
    light.intensity = 200.0f;
    r.create(ecs::Transform{vec3(0, 2, -3)}, light);
    render::RendererSettings settings = test::sized(160, 90);
    settings.specularAntiAliasing = antiAliased;
    runtime::SceneRenderOptions options;
    options.readHdr = true;
    options.ev100Override = 6.0f;
    return test::renderScene(engine, settings, options).hdr;
}

// Mean |L(x) - L(x+1)| over the lower half of the image (the plane), relative to the mean L there.
double sparkle(const content::ImageRgbaF& hdr) {
    double diff = 0.0, sum = 0.0;
    int n = 0;
    for (int y = hdr.height / 2; y < hdr.height; ++y)
        for (int x = 0; x + 1 < hdr.width; ++x) {
            const float* a = &hdr.pixels[(std::size_t(y) * hdr.width + x) * 4];
            const float* b = a + 4;
            EXPECT_TRUE(std::isfinite(a[1]));
            diff += std::abs(double(a[1]) - double(b[1]));
            sum += a[1];
            ++n;
        }
    return diff / std::max(sum, 1e-12);
}
}  // namespace

TEST_F(SpecularAaTest, FlatSurfacesAreUnchanged) {
    const content::ImageRgbaF off = renderPlane(false, false), on = renderPlane(false, true);
    ASSERT_EQ(off.pixels.size(), on.pixels.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < off.pixels.size(); ++i)
        worst = std::max(worst, std::abs(double(off.pixels[i]) - double(on.pixels[i])) / std::max(double(off.pixels[i]), 1e-3));
    EXPECT_LT(worst, 1e-3);
}

TEST_F(SpecularAaTest, DenseNormalMapsSparkleLess) {
    const double off = sparkle(renderPlane(true, false)), on = sparkle(renderPlane(true, true));
    std::printf("neighbour difference / mean over the bumpy plane: %.3f without, %.3f with specular AA\n", off, on);
    EXPECT_LT(on, 0.65 * off);  // measured 0.578 (1.648 -> 0.953)
}
