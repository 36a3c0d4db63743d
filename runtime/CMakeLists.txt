facet_module(NAME runtime DEPS facet::core facet::ecs facet::content facet::render
             PRIVATE_DEPS glfw PkgConfig::EPOXY nlohmann_json::nlohmann_json)
if(FACET_GL_DEBUG)
  target_compile_definitions(facet_runtime PUBLIC FACET_GL_DEBUG=1)
endif()

if(NOT FACET_BUILD_TOOLS)
  return()
endif()
# Generated benchmark scenes: the bench commands and the tests link them; the runtime library does not hold them.
add_library(facet_bench STATIC bench/src/BenchScenes.cpp bench/src/AntiAliasingMeasure.cpp)
add_library(facet::bench ALIAS facet_bench)
target_include_directories(facet_bench PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/bench/include")
target_link_libraries(facet_bench PUBLIC facet::runtime)
facet_warnings(facet_bench)

add_executable(facet cli/main.cpp cli/Options.cpp cli/OptionTable.cpp cli/BenchLights.cpp cli/BenchIbl.cpp cli/BenchShadows.cpp cli/BenchSdf.cpp cli/BenchDraws.cpp cli/BenchDof.cpp cli/BenchSsr.cpp cli/BenchBloom.cpp cli/BenchAa.cpp cli/RenderReference.cpp)
target_link_libraries(facet PRIVATE facet::runtime facet::bench facet::reference)
facet_warnings(facet)
