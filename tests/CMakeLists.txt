find_package(GTest REQUIRED)
include(GoogleTest)

# Environment of every test that uses GL through Mesa (EGL, OSMesa, GLX): LeakSanitizer
# suppressions for Mesa's own leaks (only sanitizer builds read them).
set(HFSKETCH_GL_TEST_ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/gpu/lsan_suppressions.txt")

# The data the tests read, all in the repository. Test programs make their test lists from
# these folders when ctest runs them (PRE_TEST discovery, for every gtest_discover_tests below):
# a build never runs a test program, and a folder that is missing fails the test that checks it,
# not the build.
set(CMAKE_GTEST_DISCOVER_TESTS_DISCOVERY_MODE PRE_TEST)
set(HFSKETCH_MODELS_DIR "${PROJECT_SOURCE_DIR}/models" CACHE PATH
    "The project's models, each run by the model tests")
set(HFSKETCH_OTHERS_MODELS_DIR "${PROJECT_SOURCE_DIR}/models/others" CACHE PATH
    "Models written by others, each run by the model tests")
set(HFSKETCH_REFERENCE_DIR "${PROJECT_SOURCE_DIR}/tests/reference" CACHE PATH
    "The reference interpreter's values at points of the models written by others")

add_subdirectory(frontend)
add_subdirectory(library)
add_subdirectory(spec)
add_subdirectory(gpu)
add_subdirectory(tape)
add_subdirectory(context)
add_subdirectory(tool)
add_subdirectory(interval)
add_subdirectory(render)
add_subdirectory(render_gpu)
add_subdirectory(viewer)
add_subdirectory(install)
if(HFSKETCH_FUZZ)
    add_subdirectory(fuzz)
endif()

# Every model's header comments and inside/outside points (tests/models/points.txt).
add_test(NAME models_check
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/models/check_models.sh $<TARGET_FILE:hf2glsl>
            ${PROJECT_SOURCE_DIR}/models)
