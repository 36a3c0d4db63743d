// facet-editor [SCENE] [--select NAME] [--headless] [--frames N --screenshot OUT.png]
#include <cstdio>
#include <cstdlib>
#include <string>

#include "EditorApp.hpp"

int main(int argc, char** argv) {
    facet::editor::EditorOptions options;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "-h" || a == "--help") {
            std::puts("usage: facet-editor [SCENE] [--select NAME] [--headless] [--frames N] [--screenshot OUT.png]\n"
                      "Opens SCENE (a built-in scene name, a .json scene or a glTF file; default showcase) in the editor.\n"
                      "--select NAME selects that entity; --headless runs without a window (EGL; needs --frames);\n"
                      "--frames N quits after N frames; --screenshot writes the last frame, UI included.\n"
                      "Panels, shortcuts and mouse controls: docs/editor.md.");
            return 0;
        } else if (a == "--frames" && i + 1 < argc) {
            options.frames = std::atoi(argv[++i]);
            if (options.frames <= 0) {
                std::fprintf(stderr, "facet-editor: error: --frames: expected a positive integer\n");
                return 2;
            }
        } else if (a == "--headless") {
            options.headless = true;
        } else if (a == "--select" && i + 1 < argc) {
            options.select = argv[++i];
        } else if (a == "--screenshot" && i + 1 < argc) {
            options.screenshot = argv[++i];
        } else if (!a.empty() && a[0] == '-') {
            std::fprintf(stderr, "facet-editor: error: %s: unknown option (see --help)\n", a.c_str());
            return 2;
        } else {
            options.scene = a;
        }
    }
    if (options.headless && options.frames <= 0) {
        std::fprintf(stderr, "facet-editor: error: --headless: needs --frames N (nothing could close it otherwise)\n");
        return 2;
    }
    if (!options.screenshot.empty() && options.frames <= 0) {
        std::fprintf(stderr, "facet-editor: error: --screenshot: needs --frames N\n");
        return 2;
    }
    auto app = facet::editor::EditorApp::create(options);
    if (!app) {
        std::fprintf(stderr, "facet-editor: error: %s\n", app.error().toString().c_str());
        return 1;
    }
    return (*app)->run();
}
