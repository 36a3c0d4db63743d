// lantern [--headless] [--size WxH] [--frames N] [--script FILE] [--capture OUT.png] [--data DIR]
//
// Opens a window (or, with --headless or no display, renders offscreen) and plays Lantern. The level, the
// controls and any script come from the data directory (default: lantern-data beside the executable, which
// the build copies there); point --data at examples/lantern/data to edit them live: the level file and the
// controls reload as soon as they are saved. Exit status: 0 when the gate was reached with every gem, 3 when
// the run ended first (window closed, --frames, or the script's quitAt), 1 on an error, 2 on a usage error.
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>

#include <facet/content/Image.hpp>
#include <facet/core/Version.hpp>
#include <facet/runtime/App.hpp>

#include "Lantern.hpp"

namespace {

bool parseSize(std::string_view text, int& w, int& h) {
    const std::size_t x = text.find('x');
    if (x == std::string_view::npos) return false;
    auto a = std::from_chars(text.data(), text.data() + x, w);
    auto b = std::from_chars(text.data() + x + 1, text.data() + text.size(), h);
    return a.ec == std::errc() && b.ec == std::errc() && w > 0 && h > 0 && w <= 8192 && h <= 8192;
}

int usage(const char* message) {
    std::fprintf(stderr, "lantern: error: %s\nusage: lantern [--headless] [--size WxH] [--frames N] [--script FILE] "
                         "[--capture OUT.png] [--data DIR]\n", message);
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace facet;
    runtime::AppSettings settings;
    settings.context.title = "Lantern (Facet " + std::string(facet::kVersionString) + ")";
    std::filesystem::path data = std::filesystem::canonical("/proc/self/exe").parent_path() / "lantern-data";
    std::string capture;
    for (int i = 1; i < argc; ++i) {
        const std::string_view a = argv[i];
        const bool hasValue = i + 1 < argc;
        if (a == "--headless") {
            settings.context.kind = runtime::ContextKind::Headless;
        } else if (a == "--size" && hasValue) {
            if (!parseSize(argv[++i], settings.context.width, settings.context.height)) return usage("--size: expected WxH");
        } else if (a == "--frames" && hasValue) {
            settings.frames = std::atoi(argv[++i]);
            if (settings.frames <= 0) return usage("--frames: expected a positive integer");
        } else if (a == "--script" && hasValue) {
            settings.inputScript = argv[++i];
        } else if (a == "--capture" && hasValue) {
            capture = argv[++i];
        } else if (a == "--data" && hasValue) {
            data = argv[++i];
        } else {
            return usage(("unknown or incomplete option '" + std::string(a) + "'").c_str());
        }
    }
    settings.scene = (data / "level.json").string();
    settings.inputMap = (data / "controls.json").string();

    lantern::registerComponents();  // before the level loads: it holds Player, Gem and Gate
    auto app = runtime::App::create(settings);
    if (!app) {
        std::fprintf(stderr, "lantern: error: %s\n", app.error().toString().c_str());
        return 1;
    }
    runtime::App& game = **app;
    lantern::addSystems(game.engine());
    game.onSceneLoaded([](runtime::Engine& engine) { lantern::startLevel(engine.registry()); });
    // "restart" reloads the level from disk (the same path hot reload takes).
    game.engine().addFrameSystem("lantern.restart", [&game, level = settings.scene](ecs::Registry& r, double) {
        if (!r.context<runtime::Input>().actionPressed("restart")) return;
        if (auto reloaded = game.engine().replaceScene(level); !reloaded)
            std::fprintf(stderr, "lantern: restart failed: %s\n", reloaded.error().toString().c_str());
        else
            lantern::startLevel(game.engine().registry());
    });
    auto ran = game.run();
    if (!ran) {
        std::fprintf(stderr, "lantern: error: %s\n", ran.error().toString().c_str());
        return 1;
    }
    if (!capture.empty()) {
        if (auto saved = content::writeImage(capture, (*app)->readFrame()); !saved) {
            std::fprintf(stderr, "lantern: error: %s\n", saved.error().toString().c_str());
            return 1;
        }
    }
    auto& registry = (*app)->engine().registry();
    const lantern::Outcome& outcome = registry.context<lantern::Outcome>();
    int gems = 0, pulses = 0;
    registry.each<lantern::Player>([&](ecs::Entity, const lantern::Player& p) {
        gems = p.gems;
        pulses = p.pulses;
    });
    if (outcome.won)
        std::printf("lantern: won in %.2f s with %d/%d gems and %d pulses (%llu frames)\n", outcome.wonAt, gems,
                    outcome.gemsTotal, pulses, static_cast<unsigned long long>((*app)->frameCount()));
    else
        std::printf("lantern: not won: %d/%d gems after %.2f s\n", gems, outcome.gemsTotal, (*app)->elapsedSeconds());
    return outcome.won ? 0 : 3;
}
