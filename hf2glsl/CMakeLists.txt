# The HyperFun front end: a library (lexer, parser, checker, CPU evaluator, GLSL emitter) and the
# hf2glsl command on top of it.
include(${CMAKE_CURRENT_SOURCE_DIR}/library/sources.cmake)  # sets HF2GLSL_LIBRARY_SOURCES

add_library(hf2glsl_core STATIC
    diagnostics.cpp
    lexer.cpp
    ast_dump.cpp
    parser.cpp
    checker.cpp
    assignment_analysis.cpp
    evaluator.cpp
    tape_backend.cpp
    interval.cpp
    squares.cpp
    glsl_emitter.cpp
    point_dependence.cpp
    glsl_library.cpp
    glsl_sources.cpp
    glsl_validate.cpp
    model_info.cpp
    compile.cpp
    atomic_write.cpp
    builtins.cpp
    runtime.cpp
    tape/tape.cpp
    tape/point_evaluator.cpp
    tape/builtin_ops.cpp
    tape/interval_evaluator.cpp
    tape/simplify.cpp
    tape/gradient_evaluator.cpp
    tape/tape_builder.cpp
    tape/lower.cpp
    tape/expand_primitives.cpp
    tape/expand_transformations.cpp
    tape/expand_blends.cpp
    tape/expand_convolution.cpp
    tape/expand_attributes.cpp
    tape/register_allocation.cpp
    tape/gpu_tape.cpp
    tape/interpreter_glsl.cpp
    tape/interpreter_ops.cpp
    tape/expand_distance.cpp
    tape/expand_attribute_patterns.cpp
    ${HF2GLSL_LIBRARY_SOURCES})
add_dependencies(hf2glsl_core hfsketch_glsl_embedded)
target_compile_features(hf2glsl_core PUBLIC cxx_std_20)
# Installed as hf2glsl::hf2glsl (cmake/packaging/): the headers under include/, the warnings only here.
target_include_directories(hf2glsl_core
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(hf2glsl_core
    PUBLIC glm::glm
    PRIVATE $<BUILD_INTERFACE:hfsketch_warnings> glslang::glslang glslang::glslang-default-resource-limits Threads::Threads)
# A sanitizer build's library holds instrumented code: whatever links the installed copy needs
# the sanitizers' runtime too.
if(HFSKETCH_SANITIZE)
    target_link_options(hf2glsl_core INTERFACE
        $<INSTALL_INTERFACE:-fsanitize=${HFSKETCH_SANITIZE}>)
endif()

add_executable(hf2glsl tool/main.cpp)
target_link_libraries(hf2glsl PRIVATE hf2glsl_core hfsketch_cli hfsketch_warnings)

# Debian builds glslang without RTTI: UBSan's vptr check would need its typeinfo.
if(HFSKETCH_SANITIZE MATCHES "undefined")
    set_source_files_properties(glsl_validate.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()
