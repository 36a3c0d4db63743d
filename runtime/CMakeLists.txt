facet_module(NAME runtime DEPS facet::core facet::ecs facet::content facet::render
             PRIVATE_DEPS glfw PkgConfig::EPOXY)
if(FACET_GL_DEBUG)
  target_compile_definitions(facet_runtime PUBLIC FACET_GL_DEBUG=1)
endif()

add_executable(facet cli/main.cpp cli/Options.cpp cli/BenchLights.cpp cli/BenchIbl.cpp cli/BenchShadows.cpp cli/BenchSdf.cpp)
target_link_libraries(facet PRIVATE facet::runtime)
facet_warnings(facet)
