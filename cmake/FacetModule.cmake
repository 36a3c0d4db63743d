# facet_module(NAME <name> DEPS <public deps...> [PRIVATE_DEPS <...>])
# One static library per module, aliased facet::<name>. Public headers live in include/facet/<name>/, private
# code in src/. Sources are globbed (CONFIGURE_DEPENDS) so that adding a file needs no CMake edit.

function(facet_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                           -Wold-style-cast -Wcast-align -Wunused -Woverloaded-virtual
                                           -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough)
  if(FACET_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

function(facet_module)
  cmake_parse_arguments(M "" "NAME" "DEPS;PRIVATE_DEPS;EXTRA_SOURCES" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
  add_library(facet_${M_NAME} STATIC ${sources} ${M_EXTRA_SOURCES})
  add_library(facet::${M_NAME} ALIAS facet_${M_NAME})
  target_include_directories(facet_${M_NAME} PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include"
                                             PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")
  target_link_libraries(facet_${M_NAME} PUBLIC ${M_DEPS} PRIVATE ${M_PRIVATE_DEPS})
  if(FACET_ASSERTIONS OR CMAKE_BUILD_TYPE STREQUAL "Debug")
    target_compile_definitions(facet_${M_NAME} PUBLIC FACET_ENABLE_ASSERTS=1)
  endif()
  facet_warnings(facet_${M_NAME})
endfunction()
