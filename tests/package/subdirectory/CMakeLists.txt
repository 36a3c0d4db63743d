# A game project that adds Facet to its own tree (tools/test-consumers.sh): Facet's libraries only, built with
# this project's flags, and the examples linked against the in-tree targets.
cmake_minimum_required(VERSION 3.25)
project(SubdirectoryConsumer LANGUAGES CXX)
set(FACET_SOURCE_DIR "" CACHE PATH "Facet's source tree")
add_subdirectory("${FACET_SOURCE_DIR}" facet)
add_subdirectory("${FACET_SOURCE_DIR}/examples" examples)
# Facet added this way must not have built its tests, tools, editor or examples, nor kept its install rules.
foreach(target facet facet-editor facet_core_tests facet_bench)
  if(TARGET ${target})
    message(FATAL_ERROR "Facet added with add_subdirectory built '${target}': it should be on only at top level")
  endif()
endforeach()
