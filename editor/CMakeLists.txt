# facet-editor: a small Dear ImGui editor over the runtime. Nothing includes editor/.
add_executable(facet-editor src/main.cpp src/EditorApp.cpp src/Inspector.cpp)
target_link_libraries(facet-editor PRIVATE facet::runtime PkgConfig::IMGUI glfw ${CMAKE_DL_LIBS})
facet_warnings(facet-editor)
