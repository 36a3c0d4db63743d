facet_module(NAME core DEPS glm::glm Threads::Threads)
# Facet's headers need C++23 (std::expected); the compile feature carries that to every game that links them.
target_compile_features(facet_core PUBLIC cxx_std_23)
# facet/core/Version.hpp from project(VERSION) in the top-level CMakeLists.txt, the version's one home.
set(version_dir "${PROJECT_BINARY_DIR}/generated/include")
configure_file(Version.hpp.in "${version_dir}/facet/core/Version.hpp" @ONLY)
target_sources(facet_core PUBLIC FILE_SET HEADERS BASE_DIRS "${version_dir}" FILES "${version_dir}/facet/core/Version.hpp")
