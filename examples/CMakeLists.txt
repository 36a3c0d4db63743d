# Facet's examples, built the way a game is: against the installed package (find_package), or inside a tree
# that already added Facet with add_subdirectory / FetchContent (then Facet::Facet exists and is used as is).
#
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=/where/facet/is/installed && cmake --build build-examples
cmake_minimum_required(VERSION 3.25)
project(FacetExamples LANGUAGES CXX)

if(NOT TARGET Facet::Facet)
  find_package(Facet 0.1 CONFIG REQUIRED)
endif()

add_subdirectory(hello)
add_subdirectory(lantern)
