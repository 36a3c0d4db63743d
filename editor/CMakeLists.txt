# The scene editor: facet_editor (a library, so that the tests drive it headless and a game can build an editor
# that knows its components and systems) and the facet-editor executable. Nothing in the engine includes editor/.
add_library(facet_editor STATIC
  src/EditorApp.cpp src/EditorCamera.cpp src/EditorPanels.cpp src/Gizmo.cpp src/History.cpp src/Inspector.cpp
  src/SceneEdits.cpp src/UiInput.cpp src/ViewportPanel.cpp)
target_include_directories(facet_editor PUBLIC src)
target_link_libraries(facet_editor PUBLIC facet::runtime facet::reference PkgConfig::IMGUI glfw ${CMAKE_DL_LIBS})
facet_warnings(facet_editor)
add_executable(facet-editor src/main.cpp)
target_link_libraries(facet-editor PRIVATE facet_editor)
facet_warnings(facet-editor)
