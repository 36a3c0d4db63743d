# The install rules and the CMake package: `cmake --install` puts the headers, the libraries, the tools and
# lib/cmake/Facet/ (FacetConfig.cmake, FacetConfigVersion.cmake, FacetTargets.cmake) under the prefix, and a game
# then writes find_package(Facet CONFIG REQUIRED) and links Facet::Facet or single modules (Facet::ecs,
# Facet::content, Facet::render, Facet::runtime). Shaders and built-in scenes are compiled into the libraries
# (cmake/FacetEmbed.cmake), so nothing else is needed on disk at run time.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

get_property(facet_modules GLOBAL PROPERTY FACET_MODULES)
install(TARGETS ${facet_modules} facet_facet EXPORT FacetTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
foreach(tool facet facet-editor)
  if(TARGET ${tool})
    install(TARGETS ${tool} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endforeach()

set(facet_package_dir "${CMAKE_INSTALL_LIBDIR}/cmake/Facet")
install(EXPORT FacetTargets NAMESPACE Facet:: DESTINATION "${facet_package_dir}")
# What FacetConfig.cmake must find again: every dependency that appears in the exported link interfaces.
set(FACET_PACKAGE_HAS_REFERENCE ${FACET_BUILD_TOOLS})
set(FACET_PACKAGE_HAS_EDITOR ${FACET_BUILD_EDITOR})
configure_package_config_file("${CMAKE_CURRENT_LIST_DIR}/FacetConfig.cmake.in"
                              "${PROJECT_BINARY_DIR}/package/FacetConfig.cmake"
                              INSTALL_DESTINATION "${facet_package_dir}")
# Before 1.0 a minor version may break the API (semantic versioning, item 4), so a game asking for 0.1 accepts
# 0.1.x only; from 1.0 on this becomes SameMajorVersion.
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(facet_compatibility SameMinorVersion)
else()
  set(facet_compatibility SameMajorVersion)
endif()
write_basic_package_version_file("${PROJECT_BINARY_DIR}/package/FacetConfigVersion.cmake"
                                 COMPATIBILITY ${facet_compatibility})
install(FILES "${PROJECT_BINARY_DIR}/package/FacetConfig.cmake" "${PROJECT_BINARY_DIR}/package/FacetConfigVersion.cmake"
              "${CMAKE_CURRENT_LIST_DIR}/FacetOpenImageIOIncludes.cmake"
        DESTINATION "${facet_package_dir}")
