# Finds every third-party dependency from Debian packages. A missing one stops configuration with the package name
# and the apt-get line that installs it (tools/install-deps.sh installs them all).

function(facet_missing what package)
  message(FATAL_ERROR "Facet needs ${what}. Install it with:\n"
                      "  sudo apt-get install -y ${package}\n"
                      "or run tools/install-deps.sh as root to install everything Facet needs.")
endfunction()

find_package(PkgConfig QUIET)
if(NOT PkgConfig_FOUND)
  facet_missing("pkg-config" "pkg-config")
endif()
find_package(Threads REQUIRED)

# facet_require(<package> <what> <apt packages> [find_package arguments...]): a config-mode find_package that
# stops with facet_missing() when the package is absent. A macro, so the imported targets land in this scope.
macro(facet_require package what apt)
  find_package(${package} ${ARGN} CONFIG QUIET)
  if(NOT ${package}_FOUND)
    facet_missing("${what}" "${apt}")
  endif()
endmacro()

facet_require(glm "GLM" "libglm-dev")
facet_require(nlohmann_json "nlohmann-json" "nlohmann-json3-dev" 3)
facet_require(TinyGLTF "tinygltf" "libtinygltf-dev")
facet_require(OpenMesh "OpenMesh" "libopenmesh-dev")
# Debian 12's OpenImageIO config exports the command-line tools (iconvert, oiiotool, ...) as imported targets and
# stops configuration with an opaque error when they are absent; they ship in openimageio-tools (tools/deps.txt).
find_program(FACET_OIIO_ICONVERT iconvert)
if(NOT FACET_OIIO_ICONVERT AND EXISTS "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/OpenImageIO/OpenImageIOTargets.cmake")
  facet_missing("OpenImageIO's command-line tools, which Debian's OpenImageIO CMake config requires" "openimageio-tools")
endif()
facet_require(OpenImageIO "OpenImageIO" "libopenimageio-dev openimageio-tools")
include(FacetOpenImageIOIncludes)  # installed with the package: a game's find_package(Facet) needs it too
facet_require(glfw3 "GLFW 3" "libglfw3-dev" 3.3)
# facet_require_pkg(<prefix> <pkg-config module> <what> <apt packages>): the same through pkg-config, giving
# the imported target PkgConfig::<prefix>.
macro(facet_require_pkg prefix module what apt)
  pkg_check_modules(${prefix} QUIET IMPORTED_TARGET ${module})
  if(NOT ${prefix}_FOUND)
    facet_missing("${what}" "${apt}")
  endif()
endmacro()

facet_require_pkg(EPOXY epoxy "libepoxy (OpenGL loader)" "libepoxy-dev")
# EGL itself is loaded by libepoxy at run time; the check makes sure headless rendering will work.
facet_require_pkg(EGL egl "EGL" "libegl-dev libegl-mesa0 libgl1-mesa-dri")
if(FACET_BUILD_TOOLS)
  # The reference path tracer's ray queries (render/reference).
  facet_require(embree "Embree 3" "libembree-dev" 3)
endif()
if(FACET_BUILD_EDITOR)
  facet_require_pkg(IMGUI imgui "Dear ImGui" "libimgui-dev")
endif()
if(FACET_BUILD_TESTS)
  facet_require(GTest "GoogleTest" "libgtest-dev")
  facet_require(benchmark "Google Benchmark" "libbenchmark-dev")
endif()
