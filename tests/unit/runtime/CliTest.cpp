// The `facet` executable end to end: exit codes, messages that name file and field, and no output file on error.
#include <gtest/gtest.h>

#include <cstdio>
#include <sys/wait.h>

#include <facet/content/Image.hpp>
#include <OpenImageIO/imageio.h>

#include "GlTestContext.hpp"
#include "TempDir.hpp"

namespace {

struct CliRun {
    int exitCode;
    std::string output;  // stdout and stderr together
};

CliRun runFacet(const std::string& args) {
    facet::test::pinTestPlatform();
    const std::string command = std::string(FACET_CLI_PATH) + " " + args + " 2>&1";
    FILE* pipe = ::popen(command.c_str(), "r");
    std::string out;
    char buf[4096];
    while (pipe && std::fgets(buf, sizeof buf, pipe)) out += buf;
    const int status = pipe ? ::pclose(pipe) : -1;
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

bool contains(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }

}  // namespace

TEST(CliTest, HelpForEverySubcommand) {
    for (const char* cmd : {"--help", "render --help", "info --help", "scenes --help", "convert --help"}) {
        const CliRun r = runFacet(cmd);
        EXPECT_EQ(r.exitCode, 0) << cmd;
        EXPECT_TRUE(contains(r.output, "usage: facet")) << cmd << ": " << r.output;
    }
    EXPECT_EQ(runFacet("").exitCode, 2);
    EXPECT_EQ(runFacet("frobnicate").exitCode, 2);
}

TEST(CliTest, ScenesListsTheShowcase) {
    const CliRun r = runFacet("scenes");
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_TRUE(contains(r.output, "showcase")) << r.output;
}

TEST(CliTest, InfoReportsTheContext) {
    const CliRun r = runFacet("info --headless");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "platform:")) << r.output;
    EXPECT_TRUE(contains(r.output, "4.5")) << r.output;
}

TEST(CliTest, RendersPngOfTheRequestedSizeAndPrintsTimings) {
    facet::test::TempDir dir;
    const auto out = dir / "frame.png";
    const CliRun r = runFacet("render showcase -o " + out.string() + " --size 64x36 --frames 2 --headless");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "GL renderer:")) << r.output;
    EXPECT_TRUE(contains(r.output, "gpu opaque")) << r.output;
    auto in = OIIO::ImageInput::open(out.string());
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().width, 64);
    EXPECT_EQ(in->spec().height, 36);
}

TEST(CliTest, RendersLinearExr) {
    facet::test::TempDir dir;
    const auto out = dir / "frame.exr";
    const CliRun r = runFacet("render -o " + out.string() + " --size 32x18 --hdr-bits 32 --headless");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    auto in = OIIO::ImageInput::open(out.string());
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().format, OIIO::TypeDesc::FLOAT);
}

struct BadCase {
    const char* name;
    const char* scene;       // file contents
    const char* mustMention; // besides the file name
};

class CliBadSceneTest : public ::testing::TestWithParam<BadCase> {};

TEST_P(CliBadSceneTest, ExitsNonZeroNamesFileAndFieldAndWritesNothing) {
    facet::test::TempDir dir;
    const auto scene = dir / "broken.json";
    facet::test::writeText(scene, GetParam().scene);
    const auto out = dir / "out.png";
    const CliRun r = runFacet("render " + scene.string() + " -o " + out.string() + " --size 32x18 --headless");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_TRUE(contains(r.output, scene.string() + ": ")) << r.output;
    EXPECT_TRUE(contains(r.output, GetParam().mustMention)) << r.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << "no output may be written on error";
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CliBadSceneTest,
    ::testing::Values(
        BadCase{"malformed", R"({"version": 1, "entities": [)", "malformed JSON"},
        BadCase{"unknown_component", R"({"version": 1, "entities": [{"components": {"Wobble": {}}}]})",
                "/entities/0/components/Wobble"},
        BadCase{"wrong_type", R"({"version": 1, "entities": [{"components": {"Camera": {"iso": true}}}]})",
                "/entities/0/components/Camera/iso"},
        BadCase{"missing_mesh", R"({"version": 1, "entities": [{"components": {"MeshRenderer": {"mesh": "missing.obj"}}}]})",
                "/entities/0/components/MeshRenderer/mesh"}),
    [](const auto& param) { return std::string(param.param.name); });

TEST(CliTest, BadOptionsAreUsageErrorsNamingTheOption) {
    facet::test::TempDir dir;
    const auto out = (dir / "x.png").string();
    struct Case {
        std::string args, option;
    };
    for (const Case& c : {Case{"render -o " + (dir / "x.bmp").string(), "--output"},
                          Case{"render -o " + out + " --size 0x10", "--size"},
                          Case{"render -o " + out + " --size 99999x10", "--size"},
                          Case{"render -o " + out + " --frames -3", "--frames"},
                          Case{"render -o " + out + " --exposure nan", "--exposure"},
                          Case{"render -o " + out + " --tonemap filmic", "--tonemap"},
                          Case{"render -o " + out + " --path deferred_maybe", "--path"},
                          Case{"render -o " + out + " --bogus", "--bogus"}, Case{"render", "--output"},
                          Case{"render -o /nonexistent/dir/x.png", "--output"}}) {
        const CliRun r = runFacet(c.args);
        EXPECT_EQ(r.exitCode, 2) << c.args << ": " << r.output;
        EXPECT_TRUE(contains(r.output, c.option)) << c.args << ": " << r.output;
    }
    EXPECT_FALSE(std::filesystem::exists(out));
    const CliRun missing = runFacet("render /nonexistent/scene.json -o " + out + " --headless");
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_TRUE(contains(missing.output, "/nonexistent/scene.json: file not found")) << missing.output;
}

TEST(CliTest, RendersAGltfModelWithADefaultCameraAndLights) {
    facet::test::TempDir dir;
    const auto out = dir / "box.png";
    const std::string model = std::string(FACET_TEST_ASSETS_DIR) + "/gltf/BoxTextured/glTF-Binary/BoxTextured.glb";
    const CliRun r = runFacet("render " + model + " -o " + out.string() + " --size 64x36 --headless");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "lights 3")) << "the default rig: " << r.output;
    EXPECT_TRUE(std::filesystem::exists(out));
    const CliRun bad = runFacet("render " + std::string(FACET_TEST_ASSETS_DIR) +
                                "/malformed/assimp/RecursiveNodes/RecursiveNodes.gltf -o " + out.string() + "x.png --headless");
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_TRUE(contains(bad.output, "RecursiveNodes.gltf: nodes/0: node graph is cyclic")) << bad.output;
}

TEST(CliTest, ConvertsTheShowcaseToGlbAndRendersIt) {
    facet::test::TempDir dir;
    const auto glb = dir / "showcase.glb";
    const CliRun r = runFacet("convert showcase -o " + glb.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    ASSERT_TRUE(std::filesystem::exists(glb));
    const CliRun render = runFacet("render " + glb.string() + " -o " + (dir / "x.png").string() + " --size 32x18 --headless");
    EXPECT_EQ(render.exitCode, 0) << render.output;
    EXPECT_TRUE(contains(render.output, "lights 5")) << "the showcase's own lights survive: " << render.output;
    EXPECT_EQ(runFacet("convert showcase -o " + (dir / "x.fbx").string()).exitCode, 2);
    // A model converted to JSON becomes a scene that references it; rendering that scene shows the model.
    const CliRun json = runFacet("convert " + glb.string() + " -o " + (dir / "back.json").string());
    ASSERT_EQ(json.exitCode, 0) << json.output;
    EXPECT_TRUE(contains(json.output, "references showcase.glb")) << json.output;
    const CliRun again = runFacet("render " + (dir / "back.json").string() + " -o " + (dir / "y.png").string() + " --size 32x18 --headless");
    EXPECT_EQ(again.exitCode, 0) << again.output;
    EXPECT_TRUE(contains(again.output, "draws 30")) << again.output;
    std::filesystem::create_directory(dir / "sub");
    const CliRun outside = runFacet("convert " + glb.string() + " -o " + (dir / "sub" / "x.json").string());
    EXPECT_EQ(outside.exitCode, 1) << outside.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "sub" / "x.json"));
}

TEST(CliTest, BenchImportReportsEveryPhase) {
    const std::string model = std::string(FACET_TEST_ASSETS_DIR) + "/gltf/BoxTextured/glTF-Binary/BoxTextured.glb";
    const CliRun r = runFacet("bench import " + model + " --runs 2");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    for (const char* phase : {"parse", "image decode", "meshes", "topology", "full import", "tinygltf alone", "ratio", "GPU first frame"})
        EXPECT_TRUE(contains(r.output, phase)) << phase << ": " << r.output;
    EXPECT_EQ(runFacet("bench import /nonexistent.glb").exitCode, 1);
    EXPECT_EQ(runFacet("bench frobnicate").exitCode, 2);
}

TEST(CliTest, BenchLightsTabulatesEveryPath) {
    const CliRun r = runFacet("bench lights --size 64x36 --lights 32 --frames 2");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    for (const char* column : {"forward ", "forward_plus", "deferred", "evals/pixel", "exact/pixel", "faster than forward"})
        EXPECT_TRUE(contains(r.output, column)) << column << ": " << r.output;
    EXPECT_EQ(runFacet("bench lights --lights 0").exitCode, 2);
    EXPECT_EQ(runFacet("bench lights --paths sideways").exitCode, 2);
    EXPECT_EQ(runFacet("bench ibl --hdr").exitCode, 2) << "missing value";
    EXPECT_EQ(runFacet("bench ibl --hdr /nonexistent.hdr").exitCode, 1);
}
