# Run at build time (cmake -P): PROGRAM --generate-docs KIND into OUTPUT; an OUTPUT ending in
# .gz is compressed with GZIP -9n (no name, no time stamp: the same bytes on every build).
string(REGEX REPLACE "\\.gz$" "" plain ${OUTPUT})
get_filename_component(folder ${OUTPUT} DIRECTORY)
file(MAKE_DIRECTORY ${folder})
execute_process(COMMAND ${PROGRAM} --generate-docs ${KIND} OUTPUT_FILE ${plain}
    RESULT_VARIABLE status)
if(NOT status EQUAL 0)
    file(REMOVE ${plain})
    message(FATAL_ERROR "${PROGRAM} --generate-docs ${KIND} failed (${status})")
endif()
if(NOT plain STREQUAL OUTPUT)
    execute_process(COMMAND ${GZIP} -9nf ${plain} RESULT_VARIABLE status)
    if(NOT status EQUAL 0)
        message(FATAL_ERROR "${GZIP} ${plain} failed (${status})")
    endif()
endif()
