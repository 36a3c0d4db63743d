# The scene editor: Facet::editor (a module, so that the tests drive it headless and a game builds an editor that
# knows its components and systems: docs/editor.md) and the stock facet-editor. Nothing in the engine includes it.
facet_module(NAME editor DEPS facet::runtime facet::reference PRIVATE_DEPS PkgConfig::IMGUI glfw PkgConfig::EPOXY ${CMAKE_DL_LIBS})
add_executable(facet-editor app/main.cpp)
target_link_libraries(facet-editor PRIVATE facet::editor)
facet_warnings(facet-editor)
