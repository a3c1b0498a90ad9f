# flowlens_embed_shaders(TARGET DIR): compiles every DIR/*.glsl into TARGET as a string, looked up
# at run time with flowlens::render::detail::embeddedShader("name.glsl"). Regenerated whenever a
# shader changes, so the binary never depends on files next to it.
set(FLOWLENS_EMBED_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/EmbedShadersScript.cmake)

function(flowlens_embed_shaders target directory)
  file(GLOB shaders CONFIGURE_DEPENDS ${directory}/*.glsl)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/EmbeddedShaders.cpp)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${directory} -DOUT=${out} -P ${FLOWLENS_EMBED_SCRIPT}
    DEPENDS ${shaders} ${FLOWLENS_EMBED_SCRIPT}
    COMMENT "Embedding GLSL shaders"
    VERBATIM)
  target_sources(${target} PRIVATE ${out})
endfunction()
