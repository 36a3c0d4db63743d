# facet_module(NAME <name> DEPS <public deps...> [PRIVATE_DEPS <...>])
# One library per module (static, or shared with FACET_SHARED_LIBS), aliased facet::<name> and Facet::<name>,
# the name a game links in the build tree and from the installed package alike (cmake/FacetInstall.cmake).
# Public headers live in include/facet/<name>/, private code in src/. Sources are globbed (CONFIGURE_DEPENDS)
# so that adding a file needs no CMake edit.
set_property(GLOBAL PROPERTY FACET_MODULES "")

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
  if(FACET_SHARED_LIBS)
    add_library(facet_${M_NAME} SHARED ${sources} ${M_EXTRA_SOURCES})
  else()
    add_library(facet_${M_NAME} STATIC ${sources} ${M_EXTRA_SOURCES})
  endif()
  add_library(facet::${M_NAME} ALIAS facet_${M_NAME})
  add_library(Facet::${M_NAME} ALIAS facet_${M_NAME})
  set_target_properties(facet_${M_NAME} PROPERTIES EXPORT_NAME ${M_NAME} VERSION ${PROJECT_VERSION}
                                                   SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  set_property(GLOBAL APPEND PROPERTY FACET_MODULES facet_${M_NAME})
  # The public headers as a file set: the build tree's include path, and what `cmake --install` copies.
  file(GLOB_RECURSE headers CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/include/*.hpp")
  target_sources(facet_${M_NAME} PUBLIC FILE_SET HEADERS BASE_DIRS "${CMAKE_CURRENT_SOURCE_DIR}/include"
                                                         FILES ${headers})
  target_include_directories(facet_${M_NAME} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")
  target_link_libraries(facet_${M_NAME} PUBLIC ${M_DEPS} PRIVATE ${M_PRIVATE_DEPS})
  if(FACET_ASSERTIONS OR CMAKE_BUILD_TYPE STREQUAL "Debug")
    target_compile_definitions(facet_${M_NAME} PUBLIC FACET_ENABLE_ASSERTS=1)
  endif()
  facet_warnings(facet_${M_NAME})
endfunction()
