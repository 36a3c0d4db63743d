facet_module(NAME content
             DEPS facet::core facet::ecs
             PRIVATE_DEPS nlohmann_json::nlohmann_json OpenMeshCore OpenImageIO::OpenImageIO TinyGLTF::TinyGLTF)
file(GLOB builtin_scenes CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/scenes/*.json")
facet_embed(facet_content FUNCTION facet::content::detail::embeddedScenes BASE "${CMAKE_CURRENT_SOURCE_DIR}/scenes"
            FILES ${builtin_scenes})
