add_executable(lantern main.cpp Lantern.cpp)
target_link_libraries(lantern PRIVATE Facet::Facet)
# The game's own warnings (Facet's flags stay Facet's): the sample should be clean at a strict level.
target_compile_options(lantern PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
# The level, the controls and the scripted win travel beside the executable (lantern-data/).
add_custom_command(TARGET lantern POST_BUILD
  COMMAND "${CMAKE_COMMAND}" -E copy_directory "${CMAKE_CURRENT_SOURCE_DIR}/data" "$<TARGET_FILE_DIR:lantern>/lantern-data"
  VERBATIM)
# Lantern's own editor: Facet's editor module with the game's components and systems (when Facet has the editor).
if(TARGET Facet::editor)
  add_executable(lantern-editor editor.cpp Lantern.cpp)
  target_link_libraries(lantern-editor PRIVATE Facet::Facet Facet::editor)
  target_compile_options(lantern-editor PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  add_dependencies(lantern-editor lantern)  # lantern-data/ is copied beside both by lantern's post-build step
endif()
