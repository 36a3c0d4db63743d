# facet_embed(<target> FUNCTION <qualified C++ function> BASE <dir> FILES <files...>)
# Generates a C++ source that defines `std::span<const facet::core::EmbeddedFile> <function>()` holding the
# bytes of every file, named by its path relative to BASE. It is regenerated whenever one of the files changes,
# so the runtime needs no file paths for shaders or built-in scenes.

set(FACET_EMBED_SCRIPT "${CMAKE_CURRENT_LIST_DIR}/EmbedFiles.cmake")

function(facet_embed target)
  cmake_parse_arguments(E "" "FUNCTION;BASE" "FILES" ${ARGN})
  string(MAKE_C_IDENTIFIER "${E_FUNCTION}" id)
  set(out "${CMAKE_CURRENT_BINARY_DIR}/embedded_${id}.cpp")
  set(list_file "${CMAKE_CURRENT_BINARY_DIR}/embedded_${id}.list")
  file(WRITE "${list_file}.in" "${E_FILES}")
  configure_file("${list_file}.in" "${list_file}" COPYONLY)
  add_custom_command(
    OUTPUT "${out}"
    COMMAND "${CMAKE_COMMAND}" -DOUT=${out} -DLIST=${list_file} -DBASE=${E_BASE} -DFUNCTION=${E_FUNCTION}
            -P "${FACET_EMBED_SCRIPT}"
    DEPENDS ${E_FILES} "${FACET_EMBED_SCRIPT}" "${list_file}"
    COMMENT "Embedding ${E_FUNCTION}"
    VERBATIM)
  target_sources(${target} PRIVATE "${out}")
endfunction()
