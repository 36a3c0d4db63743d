#pragma once
// Command-line parsing for `facet`. Each subcommand's options are validated here, before any file is read or any
// context is created, and errors name the option.
#include <optional>
#include <string>
#include <vector>

#include <facet/core/Error.hpp>
#include <facet/render/Renderer.hpp>
#include <facet/runtime/GlContext.hpp>

namespace facet::cli {

struct RenderOptions {
    std::string scene = "showcase";
    std::string output;
    int width = 1280;
    int height = 720;
    int frames = 1;
    std::optional<float> ev100;
    int hdrBits = 16;
    bool hdrOutput = false;  // the output's extension (any case) is .exr or .hdr: the HDR buffer is written
    bool stats = false;
    bool cache = true;  // IBL bake cache (--no-cache)
    bool allowOutsideContentRoot = false;  // --allow-outside-content-root
    bool depthPrepass = false;
    bool specularAntiAliasing = false;
    render::RenderPath path = render::RenderPath::Forward;  // --stats: per-pass GPU/CPU times, culled passes, CPU stages, GPU memory
    render::DebugView debugView = render::DebugView::None;
    render::Tonemapper tonemapper = render::Tonemapper::AcesFitted;
    runtime::ContextKind context = runtime::ContextKind::Auto;
    bool help = false;
};

struct InfoOptions {
    runtime::ContextKind context = runtime::ContextKind::Auto;
    bool help = false;
};

core::Expected<RenderOptions> parseRenderOptions(const std::vector<std::string>& args);
core::Expected<InfoOptions> parseInfoOptions(const std::vector<std::string>& args);

// "WxH" with each side in [1, 16384].
core::Expected<std::pair<int, int>> parseSize(const std::string& text);
// Value parsers of the bench commands' options: each prints the error naming `option` and returns false when
// the value is invalid.
bool parseSizeOption(const std::string& text, int& width, int& height);
bool parseIntOption(const std::string& option, const std::string& text, int lo, int hi, int& out);
// Prints that `option` of `facet bench <command>` is unknown or lacks its value; returns the exit status 2.
int unknownBenchOption(const std::string& option, const char* command);

}  // namespace facet::cli
