// facet_golden_compare ACTUAL.png GOLDEN.json: compares a frame a program wrote (a game's --capture) with the
// golden described by GOLDEN.json (beside its .png; "driver" and "tolerance" as in GoldenSpec.hpp). Exit
// status: 0 match, 1 mismatch (a diff image is written beside ACTUAL), 2 usage or unreadable files, 77 when
// the GL driver is not the one the golden was made on (ctest's SKIP_RETURN_CODE); the driver is
// $FACET_GL_RENDERER, as `facet info` prints it.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <facet/content/Image.hpp>

#include "GoldenSpec.hpp"
#include "ImageCompare.hpp"

int main(int argc, char** argv) {
    using namespace facet;
    if (argc != 3) {
        std::fprintf(stderr, "usage: facet_golden_compare ACTUAL.png GOLDEN.json\n");
        return 2;
    }
    const std::filesystem::path actualPath = argv[1];
    auto check = test::loadGoldenCheck(argv[2]);
    if (!check) {
        std::fprintf(stderr, "facet_golden_compare: %s\n", check.error().toString().c_str());
        return 2;
    }
    const char* renderer = std::getenv("FACET_GL_RENDERER");
    if (!renderer || std::string(renderer).find(check->driver) == std::string::npos) {
        std::printf("facet_golden_compare: skipped: the golden was made on %s, this driver is %s\n", check->driver.c_str(),
                    renderer ? renderer : "(unknown: set FACET_GL_RENDERER)");
        return 77;
    }
    auto actual = content::readImageRgba8(actualPath);
    auto golden = content::readImageRgba8(check->image);
    if (!actual || !golden) {
        std::fprintf(stderr, "facet_golden_compare: %s\n", (!actual ? actual : golden).error().toString().c_str());
        return 2;
    }
    const test::CompareResult r = test::compareImages(*actual, *golden, check->tolerance);
    std::printf("facet_golden_compare: %s against %s: %s\n", actualPath.c_str(), check->image.c_str(), r.message.c_str());
    if (!r.match) {
        const std::filesystem::path diff = std::filesystem::path(actualPath).replace_extension(".diff.png");
        test::writeDiffImage(*actual, *golden, diff);
        std::printf("facet_golden_compare: difference x8 in %s\n", diff.c_str());
    }
    return r.match ? 0 : 1;
}
