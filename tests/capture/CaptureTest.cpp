// Golden frame captures. Each tests/golden/<name>.json describes one capture (scene, size, frames, exposure,
// tonemap, the render paths that must all match it, tolerance); <name>.png beside it is the expected image. The scene is rendered headless through the same path
// as `facet render` and compared with OpenImageIO. On failure the actual image and an amplified diff are written
// to <build>/test-output/. Goldens are rewritten only when FACET_UPDATE_GOLDENS=1 (the update-goldens target).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include <facet/core/File.hpp>
#include <facet/runtime/SceneRenderer.hpp>

#include "GlTestContext.hpp"
#include "ImageCompare.hpp"

using namespace facet;

namespace {

const std::filesystem::path kSourceDir = FACET_SOURCE_DIR;
const std::filesystem::path kOutputDir = FACET_TEST_OUTPUT_DIR;

std::vector<std::string> goldenNames() {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(kSourceDir / "tests/golden"))
        if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
    std::sort(names.begin(), names.end());
    return names;
}

bool updating() {
    const char* v = std::getenv("FACET_UPDATE_GOLDENS");
    return v && std::string(v) == "1";
}

}  // namespace

class CaptureTest : public test::GlTest, public ::testing::WithParamInterface<std::string> {};
class CaptureSelfTestGl : public test::GlTest {};

TEST_P(CaptureTest, MatchesGolden) {
    const std::string name = GetParam();
    const auto specPath = kSourceDir / "tests/golden" / (name + ".json");
    auto specText = core::readFile(specPath);
    ASSERT_TRUE(specText) << specText.error().toString();
    const auto spec = nlohmann::json::parse(*specText);
    std::string scene = spec.at("scene").get<std::string>();
    if (scene.find('/') != std::string::npos)  // a path in the source tree, not a built-in name
        scene = (kSourceDir / scene).string();
    const int width = spec.at("size").at(0).get<int>(), height = spec.at("size").at(1).get<int>();
    test::CompareTolerance tolerance;
    tolerance.channelThreshold = spec.at("tolerance").at("channel").get<double>() / 255.0;
    tolerance.maxFailingPercent = spec.at("tolerance").at("maxFailingPercent").get<double>();

    // "paths" renders the scene on each listed path against the one golden (default: forward only); the
    // golden is written from the first.
    std::vector<std::string> paths{"forward"};
    if (spec.contains("paths")) paths = spec["paths"].get<std::vector<std::string>>();
    for (const std::string& pathName : paths) {
        SCOPED_TRACE("path " + pathName);
        runtime::Engine engine;
        ASSERT_TRUE(engine.loadScene(scene));
        render::RendererSettings settings;
        settings.width = width;
        settings.height = height;
        settings.path = pathName == "deferred"       ? render::RenderPath::Deferred
                        : pathName == "forward_plus" ? render::RenderPath::ForwardPlus
                                                     : render::RenderPath::Forward;
        if (spec.contains("tonemap")) {
            const std::string curve = spec["tonemap"].get<std::string>();
            settings.tonemapper = curve == "neutral" ? render::Tonemapper::PbrNeutral
                                  : curve == "agx"   ? render::Tonemapper::AgX
                                                     : render::Tonemapper::AcesFitted;
        }
        auto renderer = render::Renderer::create(settings);
        ASSERT_TRUE(renderer) << renderer.error().toString();
        runtime::SceneRenderOptions options;
        options.frames = spec.value("frames", 1);
        if (spec.contains("exposure")) options.ev100Override = spec["exposure"].get<float>();
        options.readHdr = true;
        auto result = runtime::renderFrames(engine, **renderer, options);
        ASSERT_TRUE(result) << result.error().toString();

        // The HDR buffer must be free of NaN and Inf everywhere.
        std::size_t bad = 0;
        for (float v : result->hdr.pixels) bad += !std::isfinite(v);
        EXPECT_EQ(bad, 0u) << "non-finite values in the HDR buffer";

        const auto goldenPath = kSourceDir / "tests/golden" / (name + ".png");
        if (updating()) {
            if (pathName != paths.front()) continue;
            ASSERT_TRUE(content::writeImage(goldenPath, result->color));
            std::printf("updated %s\n", goldenPath.c_str());
            continue;
        }
        auto golden = content::readImageRgba8(goldenPath);
        ASSERT_TRUE(golden) << golden.error().toString() << " (create it with the update-goldens target)";
        const auto cmp = test::compareImages(result->color, *golden, tolerance);
        if (!cmp.match) {
            std::filesystem::create_directories(kOutputDir);
            (void)content::writeImage(kOutputDir / (name + "." + pathName + ".actual.png"), result->color);
            test::writeDiffImage(result->color, *golden, kOutputDir / (name + "." + pathName + ".diff.png"));
        }
        EXPECT_TRUE(cmp.match) << name << " (" << pathName << "): " << cmp.message << "; actual and diff written to " << kOutputDir;
    }
}

INSTANTIATE_TEST_SUITE_P(Goldens, CaptureTest, ::testing::ValuesIn(goldenNames()),
                         [](const auto& param) {
                             std::string n = param.param;
                             for (char& c : n)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return n;
                         });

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
    EXPECT_TRUE(cmp.match) << cmp.message;
}
