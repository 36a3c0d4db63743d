// facet-editor [SCENE] [--select NAME] [--headless] [--frames N --screenshot OUT.png]: the stock editor, which knows
// the engine's components; a game builds its own the same way with its registrations and systems (docs/editor.md).
#include <facet/editor/EditorApp.hpp>

int main(int argc, char** argv) { return facet::editor::runEditor(argc, argv, {}); }
