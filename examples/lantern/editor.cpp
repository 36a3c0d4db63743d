// lantern-editor [LEVEL] [editor options]: Facet's editor with Lantern's components and systems, as a game builds its
// own editor (docs/editor.md). Player, Gem and Gate appear in the inspector and save with the level; Play runs the
// game's systems on the level as edited (keys and gamepad through data/controls.json) and Stop puts it back.
#include <filesystem>

#include <facet/editor/EditorApp.hpp>

#include "Lantern.hpp"

int main(int argc, char** argv) {
    lantern::registerComponents();
    const std::filesystem::path data = std::filesystem::canonical("/proc/self/exe").parent_path() / "lantern-data";
    facet::editor::EditorOptions options;
    options.scene = (data / "level.json").string();
    options.inputMap = (data / "controls.json").string();
    options.configureEngine = [](facet::runtime::Engine& engine) { lantern::addSystems(engine); };
    options.onPlay = [](facet::runtime::Engine& engine) { lantern::startLevel(engine.registry()); };
    return facet::editor::runEditor(argc, argv, options);
}
