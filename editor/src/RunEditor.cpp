// The facet-editor command line (editor/app/main.cpp), and a game's own editor's: the options parsed over
// `options` (the game's defaults: its scene, input map and systems), then the editor run.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <facet/editor/EditorApp.hpp>

namespace facet::editor {

int runEditor(int argc, char** argv, EditorOptions options) {
    const std::string program = argc > 0 ? std::filesystem::path(argv[0]).filename().string() : "facet-editor";
    auto fail = [&](const std::string& message, int status) {
        std::fprintf(stderr, "%s: error: %s\n", program.c_str(), message.c_str());
        return status;
    };
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "-h" || a == "--help") {
            std::printf("usage: %s [SCENE] [--select NAME] [--headless] [--frames N] [--screenshot OUT.png]\n"
                        "Opens SCENE (a built-in scene name, a .json scene or a glTF file; default %s) in the editor.\n"
                        "--select NAME selects that entity; --headless runs without a window (EGL; needs --frames);\n"
                        "--frames N quits after N frames; --screenshot writes the last frame, UI included.\n"
                        "Panels, shortcuts and mouse controls: docs/editor.md.\n",
                        program.c_str(), options.scene.empty() ? "an empty scene" : options.scene.c_str());
            return 0;
        } else if (a == "--frames" && i + 1 < argc) {
            options.frames = std::atoi(argv[++i]);
            if (options.frames <= 0) return fail("--frames: expected a positive integer", 2);
        } else if (a == "--headless") {
            options.headless = true;
        } else if (a == "--select" && i + 1 < argc) {
            options.select = argv[++i];
        } else if (a == "--screenshot" && i + 1 < argc) {
            options.screenshot = argv[++i];
        } else if (!a.empty() && a[0] == '-') {
            return fail(a + ": unknown option (see --help)", 2);
        } else {
            options.scene = a;
        }
    }
    if (options.headless && options.frames <= 0) return fail("--headless: needs --frames N (nothing could close it otherwise)", 2);
    if (!options.screenshot.empty() && options.frames <= 0) return fail("--screenshot: needs --frames N", 2);
    auto app = EditorApp::create(options);
    if (!app) return fail(app.error().toString(), 1);
    return (*app)->run();
}

}  // namespace facet::editor
