#include <filesystem>

#include <facet/content/FileFormat.hpp>
#include <facet/content/Image.hpp>
#include <facet/core/File.hpp>

#include "OptionTable.hpp"
#include "Options.hpp"

namespace facet::cli {

core::Expected<RenderOptions> parseRenderOptions(const std::vector<std::string>& args) {
    RenderOptions o;
    using render::DebugView, render::Tonemapper;
    const OptionTable table =
        OptionTable("render", "")
            .value({"-o", "--output"}, intoString(o.output))
            .value({"--size"}, intoSize(o.width, o.height))
            .value({"--frames"}, intoInt(o.frames, 1, 100000))
            .value({"--exposure"}, [&](const std::string& v) -> core::Expected<void> {
                auto ev = finiteNumber(v, -64.0f, 64.0f);
                if (!ev) return std::unexpected(ev.error());
                o.ev100 = *ev;
                return {};
            })
            .value({"--hdr-bits"}, into(o.hdrBits, [](const std::string& v) { return oneOf<int>(v, {{"16", 16}, {"32", 32}}); }))
            .value({"--debug-view"},
                   into(o.debugView, [](const std::string& v) { return oneOf<DebugView>(v, {{"none", DebugView::None}, {"lambert", DebugView::Lambert}}); }))
            .value({"--tonemap"}, into(o.tonemapper,
                                       [](const std::string& v) {
                                           return oneOf<Tonemapper>(v, {{"aces", Tonemapper::AcesFitted},
                                                                        {"neutral", Tonemapper::PbrNeutral},
                                                                        {"agx", Tonemapper::AgX}});
                                       }))
            .value({"--path"}, into(o.path, renderPath))
            .flag({"--specular-aa"}, [&] { o.specularAntiAliasing = true; })
            .value({"--dof"},
                   [&](const std::string& v) -> core::Expected<void> {
                       auto mode = oneOf<int>(v, {{"on", 1}, {"off", 0}, {"fast", 2}, {"half", 3}, {"accumulate", 4}});
                       if (!mode) return std::unexpected(mode.error());
                       o.depthOfField = *mode != 0;
                       o.fastDepthOfField = *mode == 2;
                       o.halfDepthOfField = *mode == 3;
                       o.accumulateDepthOfField = *mode == 4;
                       return {};
                   })
            .value({"--ssr"},
                   [&](const std::string& v) -> core::Expected<void> {
                       auto mode = oneOf<int>(v, {{"on", 1}, {"off", 0}, {"this-frame", 2}});
                       if (!mode) return std::unexpected(mode.error());
                       o.reflections = *mode != 0;
                       o.reflectionsThisFrame = *mode == 2;
                       return {};
                   })
            .value({"--auto-exposure"}, into(o.autoExposure, [](const std::string& v) { return oneOf<bool>(v, {{"on", true}, {"off", false}}); }))
            .value({"--aa"}, into(o.antiAliasing,
                                  [](const std::string& v) {
                                      using AA = render::RendererSettings::AntiAliasing;
                                      return oneOf<AA>(v, {{"none", AA::None}, {"fxaa", AA::Fxaa}, {"taa", AA::Taa}});
                                  }))
            .value({"--bloom"},
                   [&](const std::string& v) -> core::Expected<void> {
                       auto mode = oneOf<int>(v, {{"on", 1}, {"off", 0}, {"flat", 2}, {"reference", 3}});
                       if (!mode) return std::unexpected(mode.error());
                       o.bloom = *mode == 1 || *mode == 2;
                       o.flatBloom = *mode == 2;
                       o.referenceBloom = *mode == 3;
                       return {};
                   })
            .flag({"--depth-prepass"}, [&] { o.depthPrepass = true; })
            .flag({"--no-cache"}, [&] { o.cache = false; })
            .flag({"--allow-outside-content-root"}, [&] { o.allowOutsideContentRoot = true; })
            .flag({"--stats"}, [&] { o.stats = true; })
            .flag({"--headless"}, [&] { o.context = runtime::ContextKind::Headless; })
            .flag({"--window"}, [&] { o.context = runtime::ContextKind::Window; })
            .flag({"--reference"}, [&] { o.reference = true; })
            .flag({"--preview"}, [&] { o.preview = true; })
            .value({"--spp"}, intoInt(o.samplesPerPixel, 1, 1 << 20))
            .value({"--lens-grid"}, intoInt(o.lensGrid, 1, 64))
            .value({"--bounces"}, intoInt(o.bounces, 1, 1024))
            .value({"--seed"}, intoInt(o.seed, 0, 2147483647))
            .value({"--time-limit"}, into(o.timeLimit, [](const std::string& v) { return finiteNumber(v, 0.0f, 1e7f); }))
            .value({"--tile"}, [&](const std::string& v) -> core::Expected<void> {
                const auto slash = v.find('/');
                if (slash == std::string::npos) return core::fail("", "", "expected I/N, got '" + v + "'");
                auto n = integerIn(v.substr(slash + 1), 1, content::kMaxImageDimension);
                if (!n) return std::unexpected(n.error());
                auto i = integerIn(v.substr(0, slash), 0, *n - 1);
                if (!i) return std::unexpected(i.error());
                o.tileIndex = *i;
                o.tileCount = *n;
                return {};
            })
            .value({"--samples-from"}, intoInt(o.firstSample, 0, 1 << 30))
            .value({"--filter"}, into(o.blackmanHarris, [](const std::string& v) {
                       return oneOf<bool>(v, {{"box", false}, {"blackman-harris", true}});
                   }))
            .positional("SCENE", 1, intoString(o.scene));
    auto help = table.parse(args);
    if (!help) return std::unexpected(help.error());
    o.help = *help;
    if (o.help) return o;
    if (o.tileCount > o.height) return core::fail("", "--tile", "more tiles than the image has rows");
    if (o.output.empty()) return core::fail("", "--output", "missing: facet render [SCENE] -o OUT.png");
    const content::FileFormat format = content::fileFormatOf(o.output);
    if (!content::isImage(format))
        return core::fail("", "--output", "unsupported extension '" + core::lowerExtension(o.output) + "' (use .png, .jpg, .tga, .exr or .hdr)");
    o.hdrOutput = content::isHdrImage(format);
    const auto dir = std::filesystem::path(o.output).parent_path();
    std::error_code ec;
    if (!dir.empty() && !std::filesystem::is_directory(dir, ec))
        return core::fail("", "--output", "directory '" + dir.string() + "' does not exist");
    return o;
}

core::Expected<InfoOptions> parseInfoOptions(const std::vector<std::string>& args) {
    InfoOptions o;
    const OptionTable table = OptionTable("info", "")
                                  .flag({"--headless"}, [&] { o.context = runtime::ContextKind::Headless; })
                                  .flag({"--window"}, [&] { o.context = runtime::ContextKind::Window; });
    auto help = table.parse(args);
    if (!help) return std::unexpected(help.error());
    o.help = *help;
    return o;
}

}  // namespace facet::cli
