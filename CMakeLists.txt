cmake_minimum_required(VERSION 3.25)
# Facet as the top-level project (no project() has run yet) builds Release at -O2: the ECS benchmarks are
# specified at -O2. Added to a game's tree (add_subdirectory, FetchContent) it takes the game's flags, and the
# code compiles warning-clean at -O2 and -O3 alike (tools/test-consumers.sh builds it that way).
if(NOT DEFINED CMAKE_PROJECT_NAME)
  set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "Release flags")
endif()
# The one place the version is written: FacetConfigVersion.cmake, facet/core/Version.hpp and `facet --version`
# all come from it.
project(Facet VERSION 0.1.0 DESCRIPTION "Data-driven ECS game engine runtime with a PBR OpenGL 4.5 renderer"
        LANGUAGES CXX)

# C++23 reaches consumers as a compile feature of facet::core (cmake/FacetModule.cmake); these set Facet's own.
set(CMAKE_CXX_STANDARD 23)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(PROJECT_IS_TOP_LEVEL)
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
endif()

# What a game that adds Facet to its tree does not want by default is on only when Facet is the top-level
# project, as fmt and EnTT do: warnings as errors, the tests and benches, the editor, the command line, the
# install rules.
option(FACET_BUILD_TESTS "Build the test and benchmark suites (needs FACET_BUILD_TOOLS)" ${PROJECT_IS_TOP_LEVEL})
option(FACET_BUILD_EDITOR "Build the Dear ImGui editor" ${PROJECT_IS_TOP_LEVEL})
option(FACET_BUILD_TOOLS "Build the facet command line and the reference path tracer (needs Embree)"
       ${PROJECT_IS_TOP_LEVEL})
option(FACET_BUILD_EXAMPLES "Build the sample game (examples/) in this tree" ${PROJECT_IS_TOP_LEVEL})
option(FACET_INSTALL "Generate the install rules and the CMake package (FacetConfig.cmake)" ${PROJECT_IS_TOP_LEVEL})
option(FACET_SHARED_LIBS "Build the engine libraries as shared libraries instead of static ones" OFF)
option(FACET_WERROR "Treat warnings in Facet's own code as errors" ${PROJECT_IS_TOP_LEVEL})
option(FACET_GL_DEBUG "Route KHR_debug output to the log and make GL errors fatal" OFF)
option(FACET_ASSERTIONS "Keep FACET_ASSERT checks in optimised builds" OFF)
option(FACET_GPU_TESTS "With the tests: those that render in-process (render, capture, editor)" ON)
option(FACET_FUZZ "Build only the libFuzzer targets (clang; tools/fuzz.sh sets this up)" OFF)

if(FACET_BUILD_EDITOR AND NOT FACET_BUILD_TOOLS)
  message(FATAL_ERROR "FACET_BUILD_EDITOR needs FACET_BUILD_TOOLS (the editor picks with the reference tracer's ray queries)")
endif()
if(FACET_BUILD_TESTS AND (NOT FACET_BUILD_TOOLS OR NOT FACET_BUILD_EXAMPLES))
  message(FATAL_ERROR "FACET_BUILD_TESTS needs FACET_BUILD_TOOLS and FACET_BUILD_EXAMPLES (the tests drive the "
                      "facet command line and play the sample game)")
endif()

find_program(FACET_CCACHE ccache)
if(FACET_CCACHE AND PROJECT_IS_TOP_LEVEL)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${FACET_CCACHE}")
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(FacetDependencies)
include(FacetModule)
include(FacetEmbed)

add_subdirectory(core)
add_subdirectory(ecs)
add_subdirectory(content)
if(FACET_FUZZ)
  # The fuzz targets read content only (tests/fuzz/CMakeLists.txt); nothing else is built.
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(render)
if(FACET_BUILD_TOOLS)
  add_subdirectory(render/reference)
endif()
add_subdirectory(runtime)
# Facet::Facet: every engine module in one target, for games that want the whole engine.
add_library(facet_facet INTERFACE)
add_library(facet::facet ALIAS facet_facet)
add_library(Facet::Facet ALIAS facet_facet)
set_target_properties(facet_facet PROPERTIES EXPORT_NAME Facet)
target_link_libraries(facet_facet INTERFACE facet::core facet::ecs facet::content facet::render facet::runtime)
if(FACET_BUILD_EDITOR)
  add_subdirectory(editor)
endif()
if(FACET_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(FACET_INSTALL)
  include(FacetInstall)
endif()
if(FACET_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
