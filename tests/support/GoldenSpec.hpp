#pragma once
// A golden capture's description, tests/golden/<name>.json, beside its expected frame <name>.png:
//
//   "scene"     built-in scene name, or a path in the source tree (contains '/')
//   "size"      [width, height]
//   "frames"    frames rendered before the capture (default 1)
//   "exposure"  EV100 replacing the camera's (optional)
//   "tonemap"   "aces" (default), "neutral" or "agx"
//   "paths"     the render paths that must all match the one golden (required: every path that applies)
//   "driver"    a substring of GL_RENDERER of the driver the golden was made on (required, e.g. "llvmpipe")
//   "tolerance" {"channel": per-channel threshold /255, "maxFailingPercent": pixels allowed over it,
//                "maxError": cap /255 on any channel's difference anywhere}
//
// Used by the capture tests and by the CLI test that renders a golden through `facet render`.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <facet/core/Error.hpp>

#include "ImageCompare.hpp"

namespace facet::test {

struct GoldenSpec {
    std::string name;
    std::string scene;  // resolved: a built-in name or an absolute path
    int width = 0, height = 0;
    int frames = 1;
    std::optional<float> exposure;
    std::string tonemap = "aces";
    std::vector<std::string> paths;
    std::string driver;
    CompareTolerance tolerance;
    std::filesystem::path image;  // the expected frame
};

// The names of every golden in tests/golden/, sorted.
std::vector<std::string> goldenNames();
// Reads and checks tests/golden/<name>.json; an error names the file and the field.
core::Expected<GoldenSpec> loadGoldenSpec(const std::string& name);

// What every golden description holds, a capture's or a program's (tests/golden/examples/: a game's frame): the
// driver it was made on, the tolerance, and the image beside it.
struct GoldenCheck {
    std::string driver;
    CompareTolerance tolerance;
    std::filesystem::path image;
};
core::Expected<GoldenCheck> loadGoldenCheck(const std::filesystem::path& file);

}  // namespace facet::test
