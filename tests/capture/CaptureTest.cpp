// Golden frame captures. Each tests/golden/<name>.json describes one capture (support/GoldenSpec.hpp: scene,
// size, frames, exposure, tone curve, the render paths that must all match it, the driver it was made on,
// tolerance); <name>.png beside it is the expected image. The scene is rendered headless through the same path
// as `facet render` and compared with OpenImageIO. On failure the actual image and an amplified diff are
// written to <build>/test-output/.
//
// Goldens are written only by `--update-goldens`, which only the update-goldens build target passes: under
// ctest these tests can only compare. An update prints, per golden, how far the new frame is from the old one
// (and appends it to <build>/test-output/golden-updates.txt for the commit message), then still checks every
// other path against the new frame.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include <facet/render/gl/Gl.hpp>
#include <facet/runtime/SceneRenderer.hpp>

#include "GlTestContext.hpp"
#include "GoldenSpec.hpp"
#include "ImageCompare.hpp"
#include "TestNames.hpp"

using namespace facet;

namespace {

const std::filesystem::path kOutputDir = FACET_TEST_OUTPUT_DIR;
bool gUpdating = false;  // --update-goldens

render::RenderPath parsePath(const std::string& name) {
    return name == "deferred" ? render::RenderPath::Deferred
           : name == "forward_plus" ? render::RenderPath::ForwardPlus
                                    : render::RenderPath::Forward;
}

render::Tonemapper parseTonemap(const std::string& name) {
    return name == "neutral" ? render::Tonemapper::PbrNeutral : name == "agx" ? render::Tonemapper::AgX : render::Tonemapper::AcesFitted;
}

// Records what an update changed, for the commit message that must give the reason.
void reportUpdate(const test::GoldenSpec& spec, const std::string& summary) {
    std::printf("updated %s: %s\n", spec.image.c_str(), summary.c_str());
    std::filesystem::create_directories(kOutputDir);
    std::ofstream(kOutputDir / "golden-updates.txt", std::ios::app) << spec.name << ": " << summary << "\n";
}

}  // namespace

class CaptureTest : public test::GlTest, public ::testing::WithParamInterface<std::string> {};
class CaptureSelfTestGl : public test::GlTest {};

TEST_P(CaptureTest, MatchesGolden) {
    ASSERT_EQ(std::getenv("FACET_UPDATE_GOLDENS"), nullptr)
        << "FACET_UPDATE_GOLDENS is not read: goldens are written only by the update-goldens target";
    auto loaded = test::loadGoldenSpec(GetParam());
    ASSERT_TRUE(loaded) << loaded.error().toString();
    const test::GoldenSpec& spec = *loaded;
    const std::string driver = render::gl::queryContextInfo().renderer;
    ASSERT_NE(driver.find(spec.driver), std::string::npos)
        << spec.name << " was made on " << spec.driver << " and cannot be checked on " << driver
        << " (the tests pin the EGL surfaceless platform unless FACET_TEST_EGL_PLATFORM says otherwise)";

    std::optional<content::ImageRgba8> golden;
    for (const std::string& pathName : spec.paths) {
        SCOPED_TRACE("path " + pathName);
        runtime::Engine engine;
        ASSERT_TRUE(engine.loadScene(spec.scene));
        render::RendererSettings settings;
        settings.width = spec.width;
        settings.height = spec.height;
        settings.path = parsePath(pathName);
        settings.tonemapper = parseTonemap(spec.tonemap);
        auto renderer = render::Renderer::create(settings);
        ASSERT_TRUE(renderer) << renderer.error().toString();
        runtime::SceneRenderOptions options;
        options.frames = spec.frames;
        options.ev100Override = spec.exposure;
        options.readHdr = true;
        auto result = runtime::renderFrames(engine, **renderer, options);
        ASSERT_TRUE(result) << result.error().toString();

        // The HDR buffer must be free of NaN and Inf everywhere.
        std::size_t bad = 0;
        for (float v : result->hdr.pixels) bad += !std::isfinite(v);
        EXPECT_EQ(bad, 0u) << "non-finite values in the HDR buffer";

        if (gUpdating && pathName == spec.paths.front()) {
            auto old = content::readImageRgba8(spec.image);
            const std::string summary = old ? "against the old golden: " + test::compareImages(result->color, *old, spec.tolerance).message
                                            : "new golden";
            ASSERT_TRUE(content::writeImage(spec.image, result->color));
            reportUpdate(spec, summary);
        }
        if (!golden) {
            auto read = content::readImageRgba8(spec.image);
            ASSERT_TRUE(read) << read.error().toString() << " (create it with the update-goldens target)";
            golden = std::move(*read);
        }
        const auto cmp = test::compareImages(result->color, *golden, spec.tolerance);
        if (!cmp.match) {
            std::filesystem::create_directories(kOutputDir);
            (void)content::writeImage(kOutputDir / (spec.name + "." + pathName + ".actual.png"), result->color);
            test::writeDiffImage(result->color, *golden, kOutputDir / (spec.name + "." + pathName + ".diff.png"));
        }
        std::printf("%s (%s): %s\n", spec.name.c_str(), pathName.c_str(), cmp.message.c_str());
        EXPECT_TRUE(cmp.match) << spec.name << " (" << pathName << "): " << cmp.message << "; actual and diff written to " << kOutputDir;
    }
}

INSTANTIATE_TEST_SUITE_P(Goldens, CaptureTest, ::testing::ValuesIn(test::goldenNames()),
                         [](const auto& param) { return test::caseName(param.param); });

TEST(CaptureSelfTest, ComparisonDetectsASinglePixelChangeAboveThreshold) {
    content::ImageRgba8 a{100, 10, std::vector<std::uint8_t>(4000, 100)};
    content::ImageRgba8 b = a;
    test::CompareTolerance strict{5.0 / 255.0, 0.0};
    EXPECT_TRUE(test::compareImages(a, b, strict).match);
    b.pixels[40] = 105;  // exactly 5/255: within threshold
    EXPECT_TRUE(test::compareImages(a, b, strict).match);
    b.pixels[40] = 107;  // 7/255: one failing pixel out of 1000 = 0.1%
    EXPECT_FALSE(test::compareImages(a, b, strict).match);
    EXPECT_TRUE(test::compareImages(a, b, {5.0 / 255.0, 0.1}).match) << test::compareImages(a, b, {5.0 / 255.0, 0.1}).message;
    b.pixels[80] = 0;
    EXPECT_FALSE(test::compareImages(a, b, {5.0 / 255.0, 0.1}).match) << "two pixels = 0.2% > 0.1%";
    // The few pixels allowed to fail may not be arbitrarily wrong.
    content::ImageRgba8 c = a;
    c.pixels[40] = 100 + 32;
    EXPECT_TRUE(test::compareImages(c, a, {5.0 / 255.0, 0.1, 32.0 / 255.0}).match);
    c.pixels[40] = 100 + 33;
    EXPECT_FALSE(test::compareImages(c, a, {5.0 / 255.0, 0.1, 32.0 / 255.0}).match) << "one pixel 33/255 off: over the cap";
    EXPECT_TRUE(test::compareImages(c, a, {5.0 / 255.0, 0.1, 1.0}).match) << "the same pixel without a cap";
    // An edge moved by one pixel is explained by the golden's neighbourhood, whatever its contrast.
    content::ImageRgba8 edge{100, 10, std::vector<std::uint8_t>(4000, 0)};
    for (int y = 0; y < 10; ++y)
        for (int x = 50; x < 100; ++x)
            for (int ch = 0; ch < 4; ++ch) edge.pixels[(std::size_t(y) * 100 + std::size_t(x)) * 4 + std::size_t(ch)] = 200;
    content::ImageRgba8 moved = edge;
    for (int ch = 0; ch < 4; ++ch) moved.pixels[(3 * 100 + 49) * 4 + ch] = 200;
    const test::CompareResult explained = test::compareImages(moved, edge, {5.0 / 255.0, 0.1, 16.0 / 255.0});
    EXPECT_TRUE(explained.match) << explained.message;
    EXPECT_EQ(explained.failingPixels, 1u);
    EXPECT_EQ(explained.unexplainedPixels, 0u);
    for (int ch = 0; ch < 4; ++ch) moved.pixels[(3 * 100 + 20) * 4 + ch] = 200;  // far from the edge: wrong
    EXPECT_FALSE(test::compareImages(moved, edge, {5.0 / 255.0, 0.1, 16.0 / 255.0}).match);
}

#include <facet/content/GltfExporter.hpp>

#include "RenderScene.hpp"
#include "TempDir.hpp"

// The showcase written to glTF and read back renders the same frame as the showcase itself: the exporter keeps
// hierarchy, transforms, meshes, materials (incl. emissive strength), lights and the physical camera.
TEST_F(CaptureSelfTestGl, ShowcaseThroughGlbRendersTheSameFrame) {
    auto renderScene = [](runtime::Engine& engine) { return test::renderScene(engine, test::sized(160, 90)).color; };
    runtime::Engine original;
    ASSERT_TRUE(original.loadScene("showcase"));
    test::TempDir dir;
    ASSERT_TRUE(content::exportGltf(dir / "showcase.glb", original.registry(), original.assets()));
    runtime::Engine reimported;
    ASSERT_TRUE(reimported.loadScene((dir / "showcase.glb").string()));
    const auto a = renderScene(original), b = renderScene(reimported);
    const auto cmp = test::compareImages(b, a, {});
    std::printf("showcase through .glb: %s\n", cmp.message.c_str());
    EXPECT_TRUE(cmp.match) << cmp.message;
    EXPECT_EQ(cmp.maxError, 0.0) << "measured: the same frame, bit for bit; " << cmp.message;
}

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--update-goldens") == 0) {
            gUpdating = true;
        } else {
            std::fprintf(stderr, "facet_capture_tests: unknown argument '%s' (gtest flags, or --update-goldens)\n", argv[i]);
            return 2;
        }
    }
    return RUN_ALL_TESTS();
}
