find_package(GTest REQUIRED)
include(GoogleTest)

# Environment of every test that uses GL through Mesa (EGL, OSMesa, GLX): LeakSanitizer
# suppressions for Mesa's own leaks (only sanitizer builds read them).
set(HFSKETCH_GL_TEST_ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/gpu/lsan_suppressions.txt")

add_subdirectory(frontend)
add_subdirectory(library)
add_subdirectory(spec)
add_subdirectory(gpu)
add_subdirectory(context)
add_subdirectory(interval)
add_subdirectory(render)
add_subdirectory(render_gpu)
add_subdirectory(viewer)
if(HFSKETCH_FUZZ)
    add_subdirectory(fuzz)
endif()

# Every model's header comments and inside/outside points (tests/models/points.txt).
add_test(NAME models_check
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/models/check_models.sh $<TARGET_FILE:hf2glsl>
            ${PROJECT_SOURCE_DIR}/models)
