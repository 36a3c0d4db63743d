#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include <facet/content/Image.hpp>
#include <facet/core/File.hpp>

#include "Options.hpp"

namespace facet::cli {
namespace {

core::Expected<long> parseInteger(const std::string& option, const std::string& text, long lo, long hi) {
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || errno == ERANGE)
        return core::fail("", option, "expected an integer, got '" + text + "'");
    if (v < lo || v > hi)
        return core::fail("", option, std::to_string(v) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
}

core::Expected<float> parseNumber(const std::string& option, const std::string& text) {
    char* end = nullptr;
    const float v = std::strtof(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(v)) return core::fail("", option, "expected a finite number, got '" + text + "'");
    return v;
}

bool isImageExtension(const std::string& ext, bool& hdr) {
    hdr = ext == ".exr" || ext == ".hdr";
    return hdr || ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".tga";
}

}  // namespace

core::Expected<std::pair<int, int>> parseSize(const std::string& text) {
    const auto x = text.find('x');
    if (x == std::string::npos) return core::fail("", "--size", "expected WIDTHxHEIGHT, got '" + text + "'");
    auto w = parseInteger("--size", text.substr(0, x), 1, content::kMaxImageDimension);
    if (!w) return std::unexpected(w.error());
    auto h = parseInteger("--size", text.substr(x + 1), 1, content::kMaxImageDimension);
    if (!h) return std::unexpected(h.error());
    return std::pair<int, int>{int(*w), int(*h)};
}

core::Expected<RenderOptions> parseRenderOptions(const std::vector<std::string>& args) {
    RenderOptions o;
    bool sceneSet = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        auto value = [&]() -> core::Expected<std::string> {
            if (i + 1 >= args.size()) return core::fail("", a, "needs a value");
            return args[++i];
        };
        if (a == "-h" || a == "--help") {
            o.help = true;
        } else if (a == "-o" || a == "--output") {
            auto v = value();
            if (!v) return std::unexpected(v.error());
            o.output = *v;
        } else if (a == "--size") {
            auto v = value();
            if (!v) return std::unexpected(v.error());
            auto s = parseSize(*v);
            if (!s) return std::unexpected(s.error());
            o.width = s->first;
            o.height = s->second;
        } else if (a == "--frames") {
            auto v = value();
            if (!v) return std::unexpected(v.error());
            auto n = parseInteger(a, *v, 1, 100000);
            if (!n) return std::unexpected(n.error());
            o.frames = int(*n);
        } else if (a == "--exposure") {
            auto v = value();
            if (!v) return std::unexpected(v.error());
            auto n = parseNumber(a, *v);
            if (!n) return std::unexpected(n.error());
            if (std::abs(*n) > 64.0f) return core::fail("", a, "EV100 must be within [-64, 64]");
            o.ev100 = *n;
        } else if (a == "--hdr-bits") {
            auto v = value();
            if (!v) return std::unexpected(v.error());
            if (*v != "16" && *v != "32") return core::fail("", a, "expected 16 or 32, got '" + *v + "'");
            o.hdrBits = std::stoi(*v);
        } else if (a == "--debug-view") {
            auto v = value();
            if (!v) return std::unexpected(v.error());
            if (*v == "none") o.debugView = render::DebugView::None;
            else if (*v == "lambert") o.debugView = render::DebugView::Lambert;
            else return core::fail("", a, "expected none or lambert, got '" + *v + "'");
        } else if (a == "--tonemap") {
            auto v = value();
            if (!v) return std::unexpected(v.error());
            if (*v == "aces") o.tonemapper = render::Tonemapper::AcesFitted;
            else if (*v == "neutral") o.tonemapper = render::Tonemapper::PbrNeutral;
            else if (*v == "agx") o.tonemapper = render::Tonemapper::AgX;
            else return core::fail("", a, "expected aces, neutral or agx, got '" + *v + "'");
        } else if (a == "--path") {
            auto v = value();
            if (!v) return std::unexpected(v.error());
            if (*v == "forward") o.path = render::RenderPath::Forward;
            else if (*v == "forward_plus") o.path = render::RenderPath::ForwardPlus;
            else if (*v == "deferred") o.path = render::RenderPath::Deferred;
            else return core::fail("", a, "expected forward, forward_plus or deferred, got '" + *v + "'");
        } else if (a == "--specular-aa") {
            o.specularAntiAliasing = true;
        } else if (a == "--depth-prepass") {
            o.depthPrepass = true;
        } else if (a == "--no-cache") {
            o.cache = false;
        } else if (a == "--allow-outside-content-root") {
            o.allowOutsideContentRoot = true;
        } else if (a == "--stats") {
            o.stats = true;
        } else if (a == "--headless") {
            o.context = runtime::ContextKind::Headless;
        } else if (a == "--window") {
            o.context = runtime::ContextKind::Window;
        } else if (!a.empty() && a[0] == '-') {
            return core::fail("", a, "unknown option (see facet render --help)");
        } else if (!sceneSet) {
            o.scene = a;
            sceneSet = true;
        } else {
            return core::fail("", a, "unexpected argument: only one SCENE may be given");
        }
    }
    if (o.help) return o;
    if (o.output.empty()) return core::fail("", "--output", "missing: facet render [SCENE] -o OUT.png");
    const std::string ext = core::lowerExtension(o.output);
    if (!isImageExtension(ext, o.hdrOutput))
        return core::fail("", "--output", "unsupported extension '" + ext + "' (use .png, .jpg, .tga, .exr or .hdr)");
    const auto dir = std::filesystem::path(o.output).parent_path();
    std::error_code ec;
    if (!dir.empty() && !std::filesystem::is_directory(dir, ec))
        return core::fail("", "--output", "directory '" + dir.string() + "' does not exist");
    return o;
}

core::Expected<InfoOptions> parseInfoOptions(const std::vector<std::string>& args) {
    InfoOptions o;
    for (const std::string& a : args) {
        if (a == "-h" || a == "--help") o.help = true;
        else if (a == "--headless") o.context = runtime::ContextKind::Headless;
        else if (a == "--window") o.context = runtime::ContextKind::Window;
        else return core::fail("", a, "unknown option (see facet info --help)");
    }
    return o;
}

bool parseSizeOption(const std::string& text, int& width, int& height) {
    auto size = parseSize(text);
    if (!size) {
        std::fprintf(stderr, "facet: error: --size: %s\n", size.error().message.c_str());
        return false;
    }
    std::tie(width, height) = *size;
    return true;
}

bool parseIntOption(const std::string& option, const std::string& text, int lo, int hi, int& out) {
    char* end = nullptr;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || v < lo || v > hi) {
        std::fprintf(stderr, "facet: error: %s: expected an integer from %d to %d, got '%s'\n", option.c_str(), lo, hi, text.c_str());
        return false;
    }
    out = int(v);
    return true;
}

int unknownBenchOption(const std::string& option, const char* command) {
    std::fprintf(stderr, "facet: error: %s: unknown option or missing value (see facet bench %s --help)\n", option.c_str(), command);
    return 2;
}

}  // namespace facet::cli
