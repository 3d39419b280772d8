# hfsketch_embed_glsl(TARGET name OUTPUT header NAMESPACE ns FILES f1 f2 ...)
# Generates a header that holds every listed file as a string, so shaders stay real files in
# glsl/ and the binaries need no install tree. The header says "generated, do not edit".
function(hfsketch_embed_glsl)
    cmake_parse_arguments(ARG "" "TARGET;OUTPUT;BASE" "FILES" ${ARGN})
    set(inputs "")
    foreach(file IN LISTS ARG_FILES)
        list(APPEND inputs "${ARG_BASE}/${file}")
    endforeach()
    add_custom_command(
        OUTPUT ${ARG_OUTPUT}
        COMMAND ${CMAKE_COMMAND} -DOUTPUT=${ARG_OUTPUT} -DBASE=${ARG_BASE} "-DFILES=${ARG_FILES}"
                -P ${PROJECT_SOURCE_DIR}/cmake/embed_glsl_run.cmake
        DEPENDS ${inputs} ${PROJECT_SOURCE_DIR}/cmake/embed_glsl_run.cmake
        COMMENT "Embedding GLSL sources into ${ARG_OUTPUT}"
        VERBATIM)
    add_custom_target(${ARG_TARGET} DEPENDS ${ARG_OUTPUT})
endfunction()
