# GPU tests. gpu_probe_test: the host's contexts and field probe on hand-written GLSL.
# gpu_eval_test: every model's generated GLSL against the CPU evaluator, through EGL (and a few
# through OSMesa). Models are found when the tests run, in HFSKETCH_MODELS_DIR and
# HFSKETCH_OTHERS_MODELS_DIR (tests/CMakeLists.txt).

# Every GPU test: its label, and the GL tests' environment (tests/CMakeLists.txt).
set(hfsketch_gpu_test_properties LABELS gpu ENVIRONMENT "${HFSKETCH_GL_TEST_ENVIRONMENT}")

add_executable(gpu_probe_test field_probe_test.cpp backends.cpp)
target_link_libraries(gpu_probe_test PRIVATE hfsketch_host GTest::gtest_main hfsketch_warnings)
gtest_discover_tests(gpu_probe_test TEST_PREFIX "gpu_probe." NO_PRETTY_VALUES
                     PROPERTIES ${hfsketch_gpu_test_properties})

add_executable(gpu_eval_test gpu_eval_test.cpp model_cases.cpp eval_agreement.cpp backends.cpp)
target_link_libraries(gpu_eval_test
    PRIVATE hf2glsl_core hfsketch_host GTest::gtest_main hfsketch_warnings)
target_compile_definitions(gpu_eval_test PRIVATE
    HFSKETCH_MODELS_DIR="${HFSKETCH_MODELS_DIR}"
    HFSKETCH_OTHERS_MODELS_DIR="${HFSKETCH_OTHERS_MODELS_DIR}"
    HFSKETCH_SPEC_VALID_DIR="${PROJECT_SOURCE_DIR}/tests/spec/valid")
gtest_discover_tests(gpu_eval_test TEST_PREFIX "gpu_eval." NO_PRETTY_VALUES
                     PROPERTIES ${hfsketch_gpu_test_properties})

# gpu_attributes_test: the s of the models of tests/attributes/ on the GPU against the reference
# interpreter's and the CPU evaluator's (docs/semantics-attributes.md).
add_executable(gpu_attributes_test gpu_attributes_test.cpp model_cases.cpp eval_agreement.cpp
    backends.cpp)
target_link_libraries(gpu_attributes_test
    PRIVATE hf2glsl_core hfsketch_host GTest::gtest_main hfsketch_warnings)
target_compile_definitions(gpu_attributes_test PRIVATE
    HFSKETCH_MODELS_DIR="${HFSKETCH_MODELS_DIR}"
    HFSKETCH_OTHERS_MODELS_DIR="${HFSKETCH_OTHERS_MODELS_DIR}"
    HFSKETCH_SPEC_VALID_DIR="${PROJECT_SOURCE_DIR}/tests/spec/valid"
    HFSKETCH_ATTRIBUTES_DIR="${PROJECT_SOURCE_DIR}/tests/attributes")
gtest_discover_tests(gpu_attributes_test TEST_PREFIX "gpu_attributes." NO_PRETTY_VALUES
                     PROPERTIES ${hfsketch_gpu_test_properties})

# gpu_interval_test: every model's hf_model_interval on the GPU against its hf_model values and
# against the CPU's Evaluator::interval (docs/interval.md); blend_interval_test: the SARDEF
# operations' and stripe blends' interval forms over boxes reaching each of their branches;
# branch_interval_test: programs whose if conditions differ within a box (the joined branches).
add_executable(gpu_interval_test gpu_interval_test.cpp blend_interval_test.cpp
    branch_interval_test.cpp model_cases.cpp
    backends.cpp)
target_link_libraries(gpu_interval_test
    PRIVATE hf2glsl_core hfsketch_host hfsketch_test_boxes GTest::gtest_main hfsketch_warnings)
target_compile_definitions(gpu_interval_test PRIVATE
    HFSKETCH_MODELS_DIR="${HFSKETCH_MODELS_DIR}"
    HFSKETCH_OTHERS_MODELS_DIR="${HFSKETCH_OTHERS_MODELS_DIR}"
    HFSKETCH_SPEC_VALID_DIR="${PROJECT_SOURCE_DIR}/tests/spec/valid")
gtest_discover_tests(gpu_interval_test TEST_PREFIX "gpu_interval."
                     NO_PRETTY_VALUES PROPERTIES ${hfsketch_gpu_test_properties})

# library_agreement_test: every row of the built-in table in GLSL against the CPU evaluator at
# 1024 random argument sets (degenerate values, shared arrays).
add_executable(library_agreement_test library_agreement_test.cpp backends.cpp)
target_link_libraries(library_agreement_test
    PRIVATE hf2glsl_core hfsketch_host GTest::gtest_main hfsketch_warnings)
gtest_discover_tests(library_agreement_test TEST_PREFIX "library_agreement." NO_PRETTY_VALUES
                     PROPERTIES ${hfsketch_gpu_test_properties})

# gpu_tape_interpreter_test: the tape interpreter shader (glsl/tape/) on hand-built tapes against
# hf::tape::PointEvaluator (docs/tape.md).
add_executable(gpu_tape_interpreter_test tape_interpreter_test.cpp backends.cpp)
target_link_libraries(gpu_tape_interpreter_test
    PRIVATE hf2glsl_core hfsketch_host GTest::gtest_main hfsketch_warnings)
gtest_discover_tests(gpu_tape_interpreter_test TEST_PREFIX "gpu_tape_interpreter."
                     NO_PRETTY_VALUES PROPERTIES ${hfsketch_gpu_test_properties})

# tape_interpreter_bench: the interpreter's cost per instruction per pixel (docs/tape.md); not a
# test.
add_executable(tape_interpreter_bench tape_interpreter_bench.cpp backends.cpp)
target_link_libraries(tape_interpreter_bench
    PRIVATE hf2glsl_core hfsketch_host hfsketch_renderer hfsketch_warnings)
target_compile_definitions(tape_interpreter_bench PRIVATE
    HFSKETCH_MODELS_DIR="${HFSKETCH_MODELS_DIR}")
