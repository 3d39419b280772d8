# Tests: the HyperFun library (CPU implementations, table-driven) and its GLSL (compiled with
# glslang for every row of the built-in table).
add_executable(library_tests
    builtins_test.cpp
    math_test.cpp
    primitives_test.cpp
    convolution_test.cpp
    transformations_test.cpp
    blends_test.cpp
    distance_test.cpp
    attributes_test.cpp
    glsl_library_test.cpp)
target_link_libraries(library_tests PRIVATE hf2glsl_core GTest::gtest_main hfsketch_warnings)
# attributes_test.cpp rewrites perlin_tables.glsl there (scripts/update_perlin_tables.sh).
target_compile_definitions(library_tests PRIVATE
    HFSKETCH_GLSL_LIBRARY_DIR="${PROJECT_SOURCE_DIR}/glsl/library")
gtest_discover_tests(library_tests TEST_PREFIX "library." DISCOVERY_TIMEOUT 60)
