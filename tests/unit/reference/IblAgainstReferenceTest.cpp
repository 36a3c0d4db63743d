// Image-based lighting alone against the reference tracer: one sphere, no lights, under an HDR environment, so
// nothing but the sphere's own horizon occludes the environment and the reference's answer is the exact
// integral of the environment against the BRDF. The real-time frame's split-sum prefilter and irradiance are
// what differ. Multiple scattering is off in both, so the comparison isolates single scattering.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include <facet/content/ImageMetrics.hpp>
#include <facet/content/ProceduralMesh.hpp>
#include <facet/ecs/Components.hpp>
#include <facet/reference/PathTracer.hpp>
#include <facet/render/extract/ExtractRenderWorld.hpp>
#include <facet/runtime/SceneRenderer.hpp>

#include "GlTestContext.hpp"
#include "RenderScene.hpp"

using namespace facet;

namespace {

class IblAgainstReferenceTest : public test::GlTest {};

constexpr int kSize = 96;
constexpr float kFov = 0.6f, kDistance = 3.6f;

struct SphereErrors {
    double ratio = 0.0;          // real-time sum over the reference's, inside the sphere
    double meanRelative = 0.0;   // mean relative luminance error there
};

// Pixels whose centre and 8 neighbours' centres see the unit sphere at the origin from (0, 0, kDistance).
std::vector<std::uint8_t> sphereMask() {
    std::vector<std::uint8_t> mask(std::size_t(kSize) * kSize, 0);
    const double t = std::tan(0.5 * kFov);
    auto hit = [&](int x, int y) {
        const glm::dvec3 d = glm::normalize(glm::dvec3(((x + 0.5) / kSize * 2.0 - 1.0) * t, (1.0 - (y + 0.5) / kSize * 2.0) * t, -1.0));
        const glm::dvec3 o(0.0, 0.0, kDistance);
        const double b = glm::dot(o, d), c = glm::dot(o, o) - 1.0;
        return b * b - c >= 0.0;
    };
    for (int y = 1; y + 1 < kSize; ++y)
        for (int x = 1; x + 1 < kSize; ++x) {
            bool all = true;
            for (int j = -1; all && j <= 1; ++j)
                for (int i = -1; all && i <= 1; ++i) all = hit(x + i, y + j);
            mask[std::size_t(y) * kSize + std::size_t(x)] = all ? 1 : 0;
        }
    return mask;
}

// One sphere at the origin under an HDR environment, no lights; its material set per case. One renderer per
// environment, so the bake is made once.
class SphereUnderEnvironment {
public:
    SphereUnderEnvironment(const std::string& hdr, render::RenderPath path) {
        auto& r = engine_.registry();
        r.create(ecs::Transform{vec3(0, 0, kDistance)}, ecs::Camera{kFov, 0.1f, 2.0f, 1.0f / 60.0f, 100.0f});
        const MeshHandle sphere = engine_.assets().addMesh(content::makeUvSphere(1.0f, 256, 128), "test:fine-sphere");
        sphere_ = r.create(ecs::Transform{}, ecs::MeshRenderer{sphere, false}, ecs::Material{});
        ecs::Environment env;
        auto map = engine_.assets().loadTexture(hdr, std::filesystem::path(FACET_TEST_ASSETS_DIR) / "hdri", content::ColorSpace::Linear);
        EXPECT_TRUE(map) << hdr;
        if (map) env.map = *map;
        r.create(env);
        render::RendererSettings settings = test::sized(kSize, kSize, path);
        settings.multiscatterCompensation = false;
        auto renderer = render::Renderer::create(settings);
        EXPECT_TRUE(renderer) << renderer.error().toString();
        if (renderer) renderer_ = std::move(*renderer);
        mask_ = sphereMask();
    }

    SphereErrors errors(float metallic, float roughness) {
        ecs::Material m;
        m.baseColorFactor = vec4(0.9f, 0.9f, 0.9f, 1.0f);
        m.metallic = metallic;
        m.roughness = roughness;
        engine_.registry().get<ecs::Material>(sphere_) = m;
        SphereErrors out;
        if (!renderer_) return out;
        runtime::SceneRenderOptions options;
        options.readHdr = true;
        const auto gl = runtime::renderFrames(engine_, *renderer_, options);  // the first frame's update, as below
        EXPECT_TRUE(gl) << gl.error().toString();
        render::ExtractSettings es;
        es.aspect = 1.0f;
        const render::RenderWorld world = render::extractRenderWorld(engine_.registry(), es);
        reference::ReferenceSettings rs;
        rs.width = rs.height = kSize;
        rs.samplesPerPixel = 64;
        rs.multipleScattering = false;
        core::JobSystem jobs(2);
        const auto ref = reference::renderReference(world, engine_.assets(), rs, &jobs);
        EXPECT_TRUE(ref);
        if (!ref || !gl) return out;
        auto lum = [](const float* p) { return 0.2126 * double(p[0]) + 0.7152 * double(p[1]) + 0.0722 * double(p[2]); };
        double sg = 0.0, sr = 0.0;
        for (std::size_t i = 0; i < mask_.size(); ++i) {
            if (!mask_[i]) continue;
            sg += lum(&gl->hdr.pixels[4 * i]);
            sr += lum(&ref->radiance.pixels[4 * i]);
        }
        const auto e = content::compareImages(gl->hdr, ref->radiance, "real-time", "reference", &mask_);
        EXPECT_TRUE(e);
        out.ratio = sg / sr;
        out.meanRelative = e ? e->meanRelativeLuminance : 1.0;
        return out;
    }

private:
    runtime::Engine engine_;
    ecs::Entity sphere_;
    std::unique_ptr<render::Renderer> renderer_;
    std::vector<std::uint8_t> mask_;
};

}  // namespace

TEST_F(IblAgainstReferenceTest, SpheresReflectTheEnvironmentAsTheReferenceIntegratesIt) {
    // The real-time sum over the sphere against the reference's, per environment and material (grey 0.9), on
    // forward for every case and on forward+ and deferred for potsdamer_platz (the same shading; deferred's
    // inputs come from the G-buffer). Measured (forward; potsdamer / studio / warehouse):
    //   metal, roughness 0.05: 0.9995 / 0.9880 / 1.0128     dielectric, roughness 0.3: 1.0010 / 1.0071 / 0.9957
    //   metal, roughness 0.3:  0.9957 / 0.9957 / 1.0150     dielectric, roughness 1.0: 1.0003 / 1.0049 / 0.9970
    //   metal, roughness 0.6:  0.9939 / 1.0201 / 1.0328
    //   metal, roughness 1.0:  1.0123 / 1.2080 / 1.0040
    // Before the dominant direction and the (1 - F) diffuse weight: rough metals 1.027 / 1.455 / 1.209 at 1.0 and
    // 0.991 / 1.048 / 1.094 at 0.6; dielectrics 0.978-0.981 at 0.3 and 1.026-1.036 at 1.0. What is left at
    // roughness 1 under the studio (small bright softboxes) is the split sum's lobe shape, which no lookup
    // direction fixes. The mean relative luminance error per pixel under potsdamer_platz (the least noisy
    // reference at 64 samples per pixel) was 0.081-0.118.
    struct Case {
        float metallic, roughness;
        double bound;  // on |ratio - 1|
    };
    const Case cases[] = {{1.0f, 0.05f, 0.02}, {1.0f, 0.3f, 0.025}, {1.0f, 0.6f, 0.045}, {1.0f, 1.0f, 0.02}, {0.0f, 0.3f, 0.012}, {0.0f, 1.0f, 0.012}};
    struct Run {
        const char* hdr;
        render::RenderPath path;
    };
    const Run runs[] = {{"potsdamer_platz_512.hdr", render::RenderPath::Forward},
                        {"studio_small_03_512.hdr", render::RenderPath::Forward},
                        {"empty_warehouse_01_512.hdr", render::RenderPath::Forward},
                        {"potsdamer_platz_512.hdr", render::RenderPath::ForwardPlus},
                        {"potsdamer_platz_512.hdr", render::RenderPath::Deferred}};
    for (const Run& run : runs) {
        SphereUnderEnvironment scene(run.hdr, run.path);
        const bool studio = std::string(run.hdr).starts_with("studio");
        for (const Case& c : cases) {
            SCOPED_TRACE(std::string(run.hdr) + " path " + std::to_string(int(run.path)) + " metallic " + std::to_string(c.metallic) +
                         " roughness " + std::to_string(c.roughness));
            const SphereErrors e = scene.errors(c.metallic, c.roughness);
            const bool splitSumLimit = studio && c.metallic > 0.5f && c.roughness == 1.0f;
            EXPECT_LT(std::abs(e.ratio - 1.0), splitSumLimit ? 0.23 : c.bound) << "real-time over reference " << e.ratio;
            if (!std::string(run.hdr).starts_with("potsdamer")) continue;
            EXPECT_LT(e.meanRelative, 0.13);
        }
    }
}
