// The `facet` executable end to end: exit codes, messages that name file and field, and no output file on error.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include <sys/wait.h>
#include <OpenImageIO/imageio.h>

#include <facet/content/Image.hpp>
#include <facet/core/Version.hpp>

#include "GlTestContext.hpp"
#include "GoldenSpec.hpp"
#include "ImageCompare.hpp"
#include "TempDir.hpp"

namespace {

struct CliRun {
    int exitCode;
    std::string output;  // stdout and stderr together
};

// In sanitizer builds, the facet processes run with leak detection off: Mesa's GL driver keeps allocations for
// the process's life and is unloaded before LeakSanitizer runs, so its leaks show as <unknown module> and no
// suppression can name them. Address and undefined-behaviour checks stay on; leaks of Facet's own loading code
// are checked in-process by the content and core tests. (This process read ASAN_OPTIONS when it started.)
void quietDriverLeaks() {
#if defined(__SANITIZE_ADDRESS__)
    static const bool set = [] {
        const char* options = std::getenv("ASAN_OPTIONS");
        return ::setenv("ASAN_OPTIONS", (std::string(options ? options : "") + ":detect_leaks=0").c_str(), 1) == 0;
    }();
    (void)set;
#endif
}

CliRun runFacet(const std::string& args) {
    facet::test::pinTestPlatform();
    quietDriverLeaks();
    const std::string command = std::string(FACET_CLI_PATH) + " " + args + " 2>&1";
    FILE* pipe = ::popen(command.c_str(), "r");
    std::string out;
    char buf[4096];
    while (pipe && std::fgets(buf, sizeof buf, pipe)) out += buf;
    const int status = pipe ? ::pclose(pipe) : -1;
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

bool contains(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }

// The whitespace-separated words of each line of `text` that starts (after spaces) with `prefix`.
std::vector<std::vector<std::string>> rowsStartingWith(const std::string& text, const std::string& prefix) {
    std::vector<std::vector<std::string>> rows;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
        const std::size_t start = line.find_first_not_of(' ');
        if (start == std::string::npos || line.compare(start, prefix.size(), prefix) != 0) continue;
        std::istringstream words(line);
        rows.emplace_back();
        for (std::string w; words >> w;) rows.back().push_back(w);
    }
    return rows;
}

// A table cell as a number: finite, or the test fails (NaN, inf or text where a number belongs).
double number(const std::string& word) {
    char* end = nullptr;
    const double v = std::strtod(word.c_str(), &end);
    EXPECT_TRUE(end && end != word.c_str() && std::isfinite(v)) << "'" << word << "' is not a finite number";
    return v;
}

}  // namespace

TEST(CliTest, HelpForEverySubcommand) {
    for (const char* cmd :
         {"--help", "render --help", "info --help", "scenes --help", "convert --help", "compare --help", "bench draws --help"}) {
        const CliRun r = runFacet(cmd);
        EXPECT_EQ(r.exitCode, 0) << cmd;
        EXPECT_TRUE(contains(r.output, "usage: facet")) << cmd << ": " << r.output;
    }
    EXPECT_EQ(runFacet("").exitCode, 2);
    EXPECT_EQ(runFacet("frobnicate").exitCode, 2);
}

// The version has one home, project(VERSION) in the top-level CMakeLists.txt: the header and the command line
// both say what it says.
TEST(CliTest, VersionComesFromTheProjectVersion) {
    std::ifstream lists(std::string(FACET_SOURCE_DIR) + "/CMakeLists.txt");
    const std::string text((std::istreambuf_iterator<char>(lists)), std::istreambuf_iterator<char>());
    const std::size_t at = text.find("project(Facet VERSION ");
    ASSERT_NE(at, std::string::npos);
    const std::size_t begin = at + std::strlen("project(Facet VERSION ");
    const std::string projectVersion = text.substr(begin, text.find(' ', begin) - begin);
    EXPECT_EQ(projectVersion, facet::kVersionString);
    EXPECT_EQ(projectVersion, std::to_string(facet::kVersionMajor) + "." + std::to_string(facet::kVersionMinor) + "." +
                                  std::to_string(facet::kVersionPatch));
    const CliRun r = runFacet("--version");
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_EQ(r.output, "facet " + projectVersion + "\n");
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

TEST(CliTest, EffectSwitchesDecideWhichPassesRun) {
    // --dof on|half|fast|off picks the gather, the half-resolution gather, the blur pyramid or no pass; --ssr and --bloom on|off|flat their passes or none (--bloom reference: none, the glare is the CPU's).
    facet::test::TempDir dir;
    const std::string out = (dir / "x.png").string(), scenes = std::string(FACET_SOURCE_DIR) + "/tests/scenes/";
    struct Case {
        std::string scene, option;
        std::vector<std::string> present, absent;
    };
    for (const Case& c : {Case{"depth_of_field.json", "--dof on", {"dof gather"}, {"dof pyramid", "dof downsample"}},
                          Case{"depth_of_field.json", "--dof half", {"dof downsample", "dof gather", "dof upsample"}, {"dof copy"}},
                          Case{"depth_of_field.json", "--dof fast", {"dof pyramid", "dof blend"}, {"dof gather"}},
                          Case{"depth_of_field.json", "--dof off", {}, {"dof "}},
                          Case{"reflections.json", "--ssr on", {"ssr hi-z", "ssr trace", "ssr history"}, {}},
                          Case{"reflections.json", "--ssr off", {}, {"ssr "}},
                          Case{"reflections.json", "--ssr this-frame", {"ssr colour", "ssr trace", "ssr composite"}, {"ssr history"}},
                          Case{"bloom.json", "--bloom on", {"bloom chain", "bloom composite"}, {}},
                          Case{"bloom.json", "--bloom off", {}, {"bloom "}},
                          Case{"bloom.json", "--bloom flat", {"bloom chain", "bloom composite"}, {}},
                          Case{"bloom.json", "--bloom reference", {}, {"bloom "}},
                          Case{"bloom.json", "--aa fxaa", {"fxaa"}, {}},
                          Case{"bloom.json", "--aa none", {}, {"fxaa"}},
                          Case{"taa.json", "--aa taa", {"taa resolve", "taa output"}, {"fxaa"}},
                          Case{"taa.json", "--aa none", {}, {"taa "}},
                          Case{"auto_exposure.json", "--auto-exposure on", {"exposure histogram"}, {}},
                          Case{"auto_exposure.json", "--auto-exposure off", {}, {"exposure histogram"}},
                          Case{"auto_exposure.json", "--exposure 12", {}, {"exposure histogram"}}}) {
        SCOPED_TRACE(c.scene + " " + c.option);
        const CliRun r = runFacet("render " + scenes + c.scene + " -o " + out + " --size 64x36 --stats --headless " + c.option);
        ASSERT_EQ(r.exitCode, 0) << r.output;
        for (const std::string& pass : c.present) EXPECT_TRUE(contains(r.output, pass)) << pass << ": " << r.output;
        for (const std::string& pass : c.absent) EXPECT_FALSE(contains(r.output, pass)) << pass << ": " << r.output;
    }
}

TEST(CliTest, DofAccumulateWritesTheLensMeanAndRefusesSdfScenes) {
    // --dof accumulate: the mean of the lens grid's pinhole frames, which blurs what the pinhole frame keeps sharp;
    // a scene with SDF shapes (the cages) is refused with a message rather than rendered wrong.
    facet::test::TempDir dir;
    const std::string scene = std::string(FACET_SOURCE_DIR) + "/tests/scenes/depth_of_field.json";
    const std::string lens = (dir / "lens.png").string(), pinhole = (dir / "pinhole.png").string();
    const CliRun a = runFacet("render " + scene + " -o " + lens + " --size 64x36 --headless --dof accumulate --lens-grid 4");
    ASSERT_EQ(a.exitCode, 0) << a.output;
    const CliRun b = runFacet("render " + scene + " -o " + pinhole + " --size 64x36 --headless --dof off");
    ASSERT_EQ(b.exitCode, 0) << b.output;
    auto lensImage = facet::content::readImageRgba8(lens), pinholeImage = facet::content::readImageRgba8(pinhole);
    ASSERT_TRUE(lensImage && pinholeImage);
    ASSERT_EQ(lensImage->pixels.size(), pinholeImage->pixels.size());
    int differing = 0;
    for (std::size_t i = 0; i < lensImage->pixels.size(); ++i) differing += std::abs(int(lensImage->pixels[i]) - int(pinholeImage->pixels[i])) > 8;
    EXPECT_GT(differing, 40) << "the near sphere and glow blur";
    const CliRun sdf = runFacet("render cages -o " + (dir / "c.png").string() + " --size 64x36 --headless --dof accumulate");
    EXPECT_NE(sdf.exitCode, 0);
    EXPECT_TRUE(contains(sdf.output, "SDF shapes")) << sdf.output;
}

TEST(CliTest, RendersTheShowcaseGoldenFrame) {
    // What a user gets from `facet render` is the frame the capture test checks: the same golden, the same
    // tolerance, on every path.
    auto spec = facet::test::loadGoldenSpec("showcase_320x180");
    ASSERT_TRUE(spec) << spec.error().toString();
    auto golden = facet::content::readImageRgba8(spec->image);
    ASSERT_TRUE(golden) << golden.error().toString();
    facet::test::TempDir dir;
    for (const std::string& path : spec->paths) {
        const auto out = dir / (path + ".png");
        const CliRun r = runFacet("render " + spec->scene + " -o " + out.string() + " --size " + std::to_string(spec->width) + "x" +
                                  std::to_string(spec->height) + " --frames " + std::to_string(spec->frames) + " --path " + path +
                                  " --headless --no-cache");
        ASSERT_EQ(r.exitCode, 0) << r.output;
        auto frame = facet::content::readImageRgba8(out);
        ASSERT_TRUE(frame) << frame.error().toString();
        const auto cmp = facet::test::compareImages(*frame, *golden, spec->tolerance);
        EXPECT_TRUE(cmp.match) << path << ": " << cmp.message;
    }
}

TEST(CliTest, RendersLinearExr) {
    facet::test::TempDir dir;
    // The extension decides the format in any case (".Exr" was validated as HDR and then written as 8-bit).
    const auto mixedCase = dir / "frame.Exr";
    const CliRun mixed = runFacet("render -o " + mixedCase.string() + " --size 32x18 --hdr-bits 32 --headless");
    ASSERT_EQ(mixed.exitCode, 0) << mixed.output;
    auto mixedIn = OIIO::ImageInput::open(mixedCase.string());
    ASSERT_TRUE(mixedIn);
    EXPECT_EQ(mixedIn->spec().format, OIIO::TypeDesc::FLOAT) << "frame.Exr holds the HDR buffer";
    const auto out = dir / "frame.exr";
    const CliRun r = runFacet("render -o " + out.string() + " --size 32x18 --hdr-bits 32 --headless");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    auto in = OIIO::ImageInput::open(out.string());
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().format, OIIO::TypeDesc::FLOAT);
    // Linear radiance in nits: finite, never negative, and above 1 where the showcase's sky and emission are.
    auto hdr = facet::content::readImageRgbaF(out);
    ASSERT_TRUE(hdr) << hdr.error().toString();
    float brightest = 0.0f;
    for (float v : hdr->pixels) {
        ASSERT_TRUE(std::isfinite(v));
        ASSERT_GE(v, 0.0f);
        brightest = std::max(brightest, v);
    }
    EXPECT_GT(brightest, 1.0f) << "HDR values survive (not tonemapped, not clamped to 1)";
}

struct BadCase {
    const char* name;
    const char* scene;       // file contents
    const char* mustMention; // besides the file name
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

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
                          Case{"render -o " + out + " --dof blurry", "--dof"},
                          Case{"render -o " + out + " --ssr maybe", "--ssr"},
                          Case{"render -o " + out + " --bloom 0.5", "--bloom"},
                          Case{"render -o " + out + " --auto-exposure yes", "--auto-exposure"},
                          Case{"render -o " + out + " --ssr previous", "--ssr"},
                          Case{"render -o " + out + " --aa msaa", "--aa"},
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
    EXPECT_TRUE(contains(bad.output, "RecursiveNodes.gltf: /scenes/0/nodes/0: node 0 is listed as a root but is another node's child [node-scene-root]")) << bad.output;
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
    // A model outside the scene's directory: refused with what to do, unless asked for by --reference-outside;
    // the scene then loads only where the loader allows it.
    std::filesystem::create_directory(dir / "sub");
    const auto outsideScene = (dir / "sub" / "x.json").string();
    const CliRun outside = runFacet("convert " + glb.string() + " -o " + outsideScene);
    EXPECT_EQ(outside.exitCode, 1) << outside.output;
    EXPECT_TRUE(contains(outside.output, "--reference-outside")) << outside.output;
    EXPECT_FALSE(std::filesystem::exists(outsideScene));
    const CliRun referenced = runFacet("convert " + glb.string() + " -o " + outsideScene + " --reference-outside");
    ASSERT_EQ(referenced.exitCode, 0) << referenced.output;
    EXPECT_TRUE(contains(referenced.output, "references ../showcase.glb")) << referenced.output;
    const CliRun refusedLoad = runFacet("render " + outsideScene + " -o " + (dir / "z.png").string() + " --size 32x18 --headless");
    EXPECT_EQ(refusedLoad.exitCode, 1) << refusedLoad.output;
    EXPECT_TRUE(contains(refusedLoad.output, "escapes the content root")) << refusedLoad.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "z.png"));
    const CliRun allowedLoad = runFacet("render " + outsideScene + " -o " + (dir / "z.png").string() +
                                        " --size 32x18 --headless --allow-outside-content-root");
    EXPECT_EQ(allowedLoad.exitCode, 0) << allowedLoad.output;
    EXPECT_TRUE(contains(allowedLoad.output, "draws 30")) << "the model's meshes: " << allowedLoad.output;
}

TEST(CliTest, BenchImportReportsEveryPhase) {
    const std::string model = std::string(FACET_TEST_ASSETS_DIR) + "/gltf/BoxTextured/glTF-Binary/BoxTextured.glb";
    const CliRun r = runFacet("bench import " + model + " --runs 2");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    // Every phase a positive, finite time; the full import at least as long as any of its phases; the ratio
    // what the two times give.
    std::map<std::string, double> ms;
    for (const char* phase : {"parse", "image decode", "meshes", "scene", "topology", "full import", "tinygltf alone", "GPU first frame"}) {
        const auto rows = rowsStartingWith(r.output, phase);
        ASSERT_EQ(rows.size(), 1u) << phase << ": " << r.output;
        const auto words = std::size_t(std::count(phase, phase + std::strlen(phase), ' ') + 1);
        ASSERT_GT(rows[0].size(), words) << phase;
        ms[phase] = number(rows[0][words]);
        EXPECT_GT(ms[phase], 0.0) << phase;
    }
    for (const char* phase : {"parse", "image decode", "meshes", "scene", "topology"}) EXPECT_LE(ms[phase], ms["full import"]) << phase;
    const auto ratio = rowsStartingWith(r.output, "ratio");
    ASSERT_EQ(ratio.size(), 1u);
    EXPECT_NEAR(number(ratio[0][1]), ms["full import"] / ms["tinygltf alone"], 0.01 + 0.01 * ms["full import"] / ms["tinygltf alone"]);
    EXPECT_EQ(runFacet("bench import /nonexistent.glb").exitCode, 1);
    EXPECT_EQ(runFacet("bench frobnicate").exitCode, 2);
}

TEST(CliTest, EverySubcommandReportsABadOptionInOneStyle) {
    for (const char* command : {"render", "info", "scenes", "convert", "compare", "merge", "bench import", "bench lights",
                                "bench ibl", "bench shadows", "bench sdf", "bench draws", "bench dof"}) {
        const CliRun r = runFacet(std::string(command) + " --bogus");
        EXPECT_EQ(r.exitCode, 2) << command << ": " << r.output;
        EXPECT_TRUE(contains(r.output, "facet: error: --bogus: unknown option (see facet " + std::string(command) + " --help)"))
            << command << ": " << r.output;
    }
    const CliRun missing = runFacet("bench draws --frames");
    EXPECT_EQ(missing.exitCode, 2);
    EXPECT_TRUE(contains(missing.output, "--frames: needs a value")) << missing.output;
}

TEST(CliTest, CompareReportsTheErrorAndWritesTheDifference) {
    facet::test::TempDir dir;
    facet::content::ImageRgbaF reference{4, 2, std::vector<float>(32, 1.0f)}, test = reference, small{2, 2, std::vector<float>(16, 1.0f)};
    for (std::size_t i = 0; i < 32; i += 4) test.pixels[i] = test.pixels[i + 1] = test.pixels[i + 2] = 1.1f;
    const auto ref = (dir / "ref.exr").string(), out = (dir / "test.EXR").string(), tiny = (dir / "small.exr").string();
    ASSERT_TRUE(facet::content::writeImage(ref, reference, true));
    ASSERT_TRUE(facet::content::writeImage(out, test, true));
    ASSERT_TRUE(facet::content::writeImage(tiny, small, true));
    const auto diff = (dir / "diff.png").string();
    const CliRun r = runFacet("compare " + out + " " + ref + " -o " + diff);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const auto rows = rowsStartingWith(r.output, "mean relative luminance");
    ASSERT_EQ(rows.size(), 1u) << r.output;
    EXPECT_NEAR(number(rows[0][3]), 0.1, 1e-4);  // 1.1 against 1.0 (float EXR: exact enough)
    EXPECT_TRUE(std::filesystem::exists(diff));
    const CliRun mismatch = runFacet("compare " + tiny + " " + ref);
    EXPECT_EQ(mismatch.exitCode, 1);
    EXPECT_TRUE(contains(mismatch.output, tiny + ": size: 2x2 against")) << mismatch.output;
    // A mask that covers only column 0 of the 4x2 image: still 10% (every pixel is off by the same).
    facet::content::ImageRgba8 maskImage{4, 2, std::vector<std::uint8_t>(32, 0)};
    maskImage.pixels[0] = maskImage.pixels[16] = 255;
    const auto maskFile = (dir / "mask.png").string();
    ASSERT_TRUE(facet::content::writeImage(maskFile, maskImage));
    const CliRun masked = runFacet("compare " + out + " " + ref + " --mask " + maskFile);
    ASSERT_EQ(masked.exitCode, 0) << masked.output;
    EXPECT_NEAR(number(rowsStartingWith(masked.output, "mean relative luminance").at(0).at(3)), 0.1, 1e-4);
    EXPECT_EQ(runFacet("compare " + out + " " + ref + " --mask " + (dir / "missing.png").string()).exitCode, 1);
    EXPECT_EQ(runFacet("compare " + ref).exitCode, 2);
    EXPECT_EQ(runFacet("compare " + out + " " + ref + " -o d.bmp").exitCode, 2);
    // HDR-FLIP on request, with its map as the difference image; an identical pair reads 0.
    const CliRun flip = runFacet("compare " + out + " " + ref + " --metric flip -o " + diff);
    ASSERT_EQ(flip.exitCode, 0) << flip.output;
    const double flipMean = number(rowsStartingWith(flip.output, "HDR-FLIP mean").at(0).at(2));
    EXPECT_GT(flipMean, 0.0);
    EXPECT_LT(flipMean, 0.5);
    EXPECT_EQ(number(rowsStartingWith(runFacet("compare " + ref + " " + ref + " --metric flip").output, "HDR-FLIP mean").at(0).at(2)), 0.0);
    EXPECT_TRUE(rowsStartingWith(r.output, "HDR-FLIP").empty()) << "only on request: it costs an LDR-FLIP per exposure";
    EXPECT_EQ(runFacet("compare " + out + " " + ref + " --metric mse -o " + diff).exitCode, 0);
    EXPECT_EQ(runFacet("compare " + out + " " + ref + " --metric psnr").exitCode, 2);
    EXPECT_EQ(runFacet("compare " + out + " " + ref + " --metric flip --ppd 0").exitCode, 2);
}

TEST(CliTest, ReferenceRenderWritesRadianceAndItsStandardError) {
    facet::test::TempDir dir;
    const auto out = (dir / "ref.exr").string();
    const CliRun r = runFacet("render showcase --reference --spp 2 --size 32x18 --seed 3 -o " + out);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "2 samples per pixel")) << r.output;
    EXPECT_TRUE(contains(r.output, "noise: relative RMSE")) << r.output;
    const auto preview = (dir / "preview.png").string();
    const CliRun p = runFacet("render showcase --reference --spp 32 --size 16x9 --preview -o " + preview);
    EXPECT_EQ(p.exitCode, 0) << p.output;
    EXPECT_TRUE(std::filesystem::exists(preview));
    EXPECT_TRUE(contains(r.output, "1% needs about")) << r.output;
    ASSERT_TRUE(std::filesystem::exists(out));
    ASSERT_TRUE(std::filesystem::exists(dir / "ref.stderr.exr"));
    const auto radiance = facet::content::readImageRgbaF(out);
    ASSERT_TRUE(radiance);
    EXPECT_EQ(radiance->width, 32);
    double sum = 0.0;
    for (float v : radiance->pixels) {
        ASSERT_TRUE(std::isfinite(v));
        sum += v;
    }
    EXPECT_GT(sum, 0.0);
    const CliRun same = runFacet("compare " + out + " " + out);
    ASSERT_EQ(same.exitCode, 0) << same.output;
    EXPECT_EQ(number(rowsStartingWith(same.output, "RMSE").at(0).at(1)), 0.0);
    EXPECT_EQ(runFacet("render --reference --spp 0 -o " + out).exitCode, 2);
    EXPECT_EQ(runFacet("render --reference --tile 3/3 -o " + out).exitCode, 2);
    EXPECT_EQ(runFacet("render --reference --filter gauss -o " + out).exitCode, 2);
    EXPECT_EQ(runFacet("render showcase --reference --spp 1 --size 16x9 --filter blackman-harris -o " + (dir / "bh.exr").string()).exitCode, 0);

    // Two tiles merged are the whole render, to the bit.
    const std::string common = "render showcase --reference --spp 2 --size 32x18 --seed 3 -o ";
    ASSERT_EQ(runFacet(common + (dir / "t0.exr").string() + " --tile 0/2").exitCode, 0);
    ASSERT_EQ(runFacet(common + (dir / "t1.exr").string() + " --tile 1/2").exitCode, 0);
    const auto merged = (dir / "merged.exr").string();
    const CliRun merge = runFacet("merge -o " + merged + " " + (dir / "t0.exr").string() + " " + (dir / "t1.exr").string());
    ASSERT_EQ(merge.exitCode, 0) << merge.output;
    const auto whole = facet::content::readImageRgbaF(out), parts = facet::content::readImageRgbaF(merged);
    ASSERT_TRUE(whole && parts);
    EXPECT_EQ(whole->pixels, parts->pixels);
    EXPECT_EQ(runFacet("merge -o " + merged).exitCode, 2);
    EXPECT_EQ(runFacet("merge -o " + merged + " " + (dir / "missing.exr").string()).exitCode, 1);
}

TEST(CliTest, BenchDrawsSubmitsOneMeshAsOneBatchAtEveryCount) {
    const CliRun r = runFacet("bench draws --size 64x36 --counts 50,400 --frames 2 --paths forward,deferred --mesh tile");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    // Rows: entities, path, render cpu ms, submit ms, draw calls ms, extract ms, gpu ms, batches, submit us/entity.
    for (const char* count : {"50 ", "400 "}) {
        const auto rows = rowsStartingWith(r.output, count);
        ASSERT_EQ(rows.size(), 2u) << r.output;
        for (const auto& row : rows) {
            ASSERT_EQ(row.size(), 9u) << r.output;
            EXPECT_EQ(number(row[7]), 1.0) << "one mesh, one state: one instanced draw per pass";
            EXPECT_GT(number(row[3]), 0.0) << "submission costs something";
            EXPECT_LE(number(row[3]), number(row[2])) << "submission is part of the renderer's CPU time";
        }
    }
    EXPECT_EQ(runFacet("bench draws --mesh sphere").exitCode, 2);
    EXPECT_EQ(runFacet("bench draws --counts 0").exitCode, 2);
}

TEST(CliTest, BenchDofBeatsThePinholeAgainstTheReference) {
    const CliRun r = runFacet("bench dof --size 96x54 --frames 2 --spp 16");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const auto pinholes = rowsStartingWith(r.output, "pinhole");
    ASSERT_EQ(pinholes.size(), 2u) << r.output;
    // Rows: samples, max radius, dof ms, error [(default)]; per scene 3 radii x 6 counts.
    const auto rows = rowsStartingWith(r.output, "64 ");
    ASSERT_EQ(rows.size(), 6u) << r.output;
    for (std::size_t scene = 0; scene < 2; ++scene) {
        const double pinhole = number(pinholes[scene].at(4));
        const auto& wide = rows[scene * 3 + 2];
        ASSERT_EQ(wide.at(1), "12%") << r.output;
        EXPECT_LT(number(wide.at(3)), 0.5 * pinhole) << "with the edge's blur unclamped the gather halves the pinhole's error";
    }
}

TEST(CliTest, BenchSsrBeatsTheEnvironmentAloneOnTheMirror) {
    const CliRun r = runFacet("bench ssr --size 96x54 --frames 2 --spp 16");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const auto off = rowsStartingWith(r.output, "reflections off");
    ASSERT_EQ(off.size(), 3u) << r.output;
    // Rows: steps, levels, cutoff, resolution, filter, source, ssr ms, frame ms, error [(default)]; per floor 5
    // step counts, 2 level counts, 2 cutoffs, 2 half-resolution rows, 2 this-frame rows, 3 resolved rows.
    std::vector<std::vector<std::string>> defaults, thisFrame;
    for (const auto& row : rowsStartingWith(r.output, "32 ")) {
        if (row.size() < 9 || row[1] != "7" || row[2] != "0.6" || row[3] != "full" || row[4] != "-") continue;
        (row[5] == "previous" ? defaults : thisFrame).push_back(row);
    }
    ASSERT_EQ(defaults.size(), 3u) << r.output;
    ASSERT_EQ(thisFrame.size(), 3u) << r.output;
    // Measured: 0.0727 against 0.1083 (0.67x); this frame's colour the same.
    EXPECT_LT(number(defaults[0].at(8)), 0.75 * number(off[0].back())) << "the mirror floor's reflections cut the IBL's error";
    EXPECT_LT(number(thisFrame[0].at(8)), 0.75 * number(off[0].back())) << "from this frame's colour";
    for (const auto& row : defaults) EXPECT_GE(number(row.at(6)), 0.0);
}

TEST(CliTest, BenchAaPutsTaaBelowNoneAndFxaa) {
    const CliRun r = runFacet("bench aa --size 96x54 --frames 4");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    // Rows: name words, then errors after 1, 4, 8, 16 frames, motion, worst, aa ms [(default)].
    auto errorAfter16 = [&](const std::string& name) {
        for (const auto& row : rowsStartingWith(r.output, name))
            if (row.size() >= 7) return number(row[row.size() - (row.back() == "(default)" ? 4 : 3) - 1]);
        return -1.0;
    };
    const double none = errorAfter16("none "), fxaa = errorAfter16("fxaa "), taa = errorAfter16("taa 16, floor 0.1 ");
    ASSERT_GT(none, 0.0) << r.output;
    ASSERT_GT(taa, 0.0) << r.output;
    EXPECT_LT(fxaa, none);
    EXPECT_LT(taa, fxaa) << r.output;
}

TEST(CliTest, BenchBloomKeepsTheRadianceWhileTheGlareSpreads) {
    const CliRun r = runFacet("bench bloom --size 96x54 --frames 2");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    // Rows: spread, levels, karis, bloom ms, radiance kept, reach px, glare error [(default)]; 8 chain lengths for
    // the eye's spread with the Karis average off and on, and for the flat one.
    std::vector<std::vector<std::string>> eye, flat;
    for (const auto& row : rowsStartingWith(r.output, "eye "))
        if (row.size() >= 7 && row[2] == "off") eye.push_back(row);
    for (const auto& row : rowsStartingWith(r.output, "flat "))
        if (row.size() >= 7) flat.push_back(row);
    ASSERT_EQ(eye.size(), 8u) << r.output;
    ASSERT_EQ(flat.size(), 8u) << r.output;
    ASSERT_EQ(rowsStartingWith(r.output, "eye ").size(), 16u) << r.output;
    int widest = 0;
    for (std::size_t i = 0; i < eye.size(); ++i) {
        SCOPED_TRACE(eye[i][1]);
        EXPECT_GE(number(eye[i][3]), 0.0);
        // Measured at 96x54: 0.9994-1.0093 (eye), up to 1.0155 flat (the plane continues past the right border
        // and glows back in).
        EXPECT_NEAR(number(eye[i][4]), 1.0, 0.03);
        EXPECT_NEAR(number(flat[i][4]), 1.0, 0.03);
        widest = std::max(widest, int(number(eye[i][5])));
        // Measured: the eye's spread 0.06-0.18 of the reference's glare, flat 0.38-0.50.
        EXPECT_LT(number(eye[i][6]), 0.22);
        EXPECT_GT(number(flat[i][6]), 0.35);
    }
    EXPECT_GT(widest, int(number(eye[0][5]))) << "longer chains reach farther";
}

TEST(CliTest, BenchLightsTabulatesEveryPath) {
    const CliRun r = runFacet("bench lights --size 64x36 --lights 32 --frames 2");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    for (const char* column : {"evals/pixel", "exact/pixel", "faster than forward"})
        EXPECT_TRUE(contains(r.output, column)) << column << ": " << r.output;
    // Rows: lights, path, tile, slices, surface tile, gpu ms, culling ms, surface ms, evals/pixel, exact/pixel,
    // evals/exact. Forward evaluates every light; the clustered paths are conservative (never below exact),
    // cheaper than forward in evaluations, and every path sees the same exact count.
    const auto rows = rowsStartingWith(r.output, "32 ");
    ASSERT_EQ(rows.size(), 3u) << r.output;
    double exact = -1.0, forwardEvals = -1.0;
    for (const auto& row : rows) {
        ASSERT_GE(row.size(), 11u) << r.output;
        SCOPED_TRACE(row[1]);
        for (std::size_t c = 2; c < 11; ++c) EXPECT_GE(number(row[c]), 0.0) << "column " << c;
        EXPECT_GT(number(row[5]), 0.0) << "GPU ms per frame";
        const double evals = number(row[8]), exactHere = number(row[9]);
        if (exact < 0.0) exact = exactHere;
        EXPECT_EQ(exactHere, exact);
        EXPECT_GT(exactHere, 0.0);
        EXPECT_GE(evals, exactHere);
        EXPECT_NEAR(number(row[10]), evals / exactHere, 0.01 + 0.01 * evals / exactHere);
        if (row[1] == "forward") {
            forwardEvals = evals;
            EXPECT_EQ(evals, 32.0) << "forward evaluates every light";
        } else {
            EXPECT_LT(evals, forwardEvals) << "clustered lists evaluate fewer lights than forward";
            EXPECT_GT(number(row[6]), 0.0) << "culling costs something";
        }
    }
    EXPECT_EQ(runFacet("bench lights --lights 0").exitCode, 2);
    EXPECT_EQ(runFacet("bench lights --paths sideways").exitCode, 2);
    EXPECT_EQ(runFacet("bench ibl --hdr").exitCode, 2) << "missing value";
    EXPECT_EQ(runFacet("bench ibl --hdr /nonexistent.hdr").exitCode, 1);
}

TEST(CliTest, BenchShadowsNumbersAreConsistent) {
    const CliRun r = runFacet("bench shadows --size 64x36 --lights 1 --grid 2 --segments 8");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    // CPU extraction: positive times per frame and per million triangles on one thread and on the jobs.
    for (const char* row : {"1 thread", "job system"}) {
        const auto rows = rowsStartingWith(r.output, row);
        ASSERT_EQ(rows.size(), 1u) << row << ": " << r.output;
        const std::size_t first = std::string(row) == "1 thread" ? 2 : 4;
        ASSERT_GT(rows[0].size(), first + 2) << row;
        EXPECT_GE(number(rows[0][first]), 0.0) << row;
        EXPECT_GT(number(rows[0][first + 2]), 0.0) << row << ": ms per M triangles";
    }
    // GPU rows: scissor, volumes, frame ms, shadow pass ms, ms per light, fragments/pixel/light. The same volumes
    // rasterise the same fragments with the scissor on or off (it only skips pixels out of range: here none);
    // truncated volumes never rasterise more than infinite ones; a shadowed frame costs more than none.
    double noShadows = -1.0;
    std::map<std::string, double> fragments;
    for (const char* scissor : {"-", "on", "off"})
        for (const auto& row : rowsStartingWith(r.output, std::string(scissor) + " ")) {
            ASSERT_GE(row.size(), 6u) << r.output;
            if (row[1] == "no") {  // "-  no shadows  frame ms  -  -  -"
                noShadows = number(row[3]);
                continue;
            }
            EXPECT_GT(number(row[2]), 0.0) << "frame ms";
            EXPECT_GT(number(row[3]), 0.0) << "shadow pass ms";
            fragments[row[0] + " " + row[1]] = number(row[5]);
            EXPECT_GT(fragments[row[0] + " " + row[1]], 0.0);
        }
    EXPECT_GT(noShadows, 0.0) << r.output;
    ASSERT_EQ(fragments.size(), 4u) << r.output;
    EXPECT_EQ(fragments["on truncated"], fragments["off truncated"]);
    EXPECT_LE(fragments["on truncated"], fragments["on infinite"]);
}
