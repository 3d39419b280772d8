# Every shader file, embedded into one generated header (hf2glsl/glsl_sources.cpp reads it).
include(${CMAKE_CURRENT_SOURCE_DIR}/library/files.cmake)  # sets HF_GLSL_LIBRARY_FILES
include(${CMAKE_CURRENT_SOURCE_DIR}/render/files.cmake)   # sets HF_GLSL_RENDER_FILES
include(${CMAKE_CURRENT_SOURCE_DIR}/tape/files.cmake)     # sets HF_GLSL_TAPE_FILES

set(HFSKETCH_GLSL_HEADER ${PROJECT_BINARY_DIR}/generated/hf2glsl/glsl_embedded.hpp)
hfsketch_embed_glsl(
    TARGET hfsketch_glsl_embedded
    OUTPUT ${HFSKETCH_GLSL_HEADER}
    BASE ${CMAKE_CURRENT_SOURCE_DIR}
    FILES ${HF_GLSL_LIBRARY_FILES} ${HF_GLSL_RENDER_FILES} ${HF_GLSL_TAPE_FILES})
set(HFSKETCH_GLSL_HEADER ${HFSKETCH_GLSL_HEADER} PARENT_SCOPE)
