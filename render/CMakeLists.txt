facet_module(NAME render DEPS facet::core facet::content PRIVATE_DEPS PkgConfig::EPOXY)
# The renderer's internal units that Facet's own tests reach (frame graph, light clusters, shadow volume and SDF
# maths, IBL bakes, the GPU asset cache): headers in render/internal/, used by render itself and by the
# facet::render_internal target that only tests link. They are not part of the public API (include/) and are
# not installed.
target_include_directories(facet_render PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/internal/include")
add_library(facet_render_internal INTERFACE)
add_library(facet::render_internal ALIAS facet_render_internal)
target_include_directories(facet_render_internal INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/internal/include")
target_link_libraries(facet_render_internal INTERFACE facet::render)
# render/extract/ is the only part of render that reads the ECS.
target_link_libraries(facet_render PUBLIC facet::ecs)
file(GLOB_RECURSE shader_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.glsl"
     "${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.vert" "${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.frag"
     "${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.comp")
facet_embed(facet_render FUNCTION facet::render::embeddedShaders BASE "${CMAKE_CURRENT_SOURCE_DIR}/shaders"
            FILES ${shader_files})
# Silhouette extraction runs over every caster triangle per light and frame: -O3 vectorises its facing loop
# (GCC's -O2 cost model leaves it scalar); measured by `facet bench shadows`.
set_source_files_properties(src/shadows/ShadowVolumes.cpp PROPERTIES COMPILE_OPTIONS "-O3")
