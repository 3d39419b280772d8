# GPU tests. gpu_probe_test: the host's contexts and field probe on hand-written GLSL.
# gpu_eval_test: every model's generated GLSL against the CPU evaluator, through EGL (and a few
# through OSMesa). Models are discovered when the tests run, from these folders:
get_filename_component(hfsketch_default_shared_models "${PROJECT_SOURCE_DIR}/../shared/hyperfun/models"
                       ABSOLUTE)
set(HFSKETCH_MODELS_DIR "${PROJECT_SOURCE_DIR}/models" CACHE PATH
    "The project's models, each evaluated by gpu_eval_test")
set(HFSKETCH_SHARED_MODELS_DIR "${hfsketch_default_shared_models}" CACHE PATH
    "Models written by others (../shared/hyperfun/models), each evaluated by gpu_eval_test")

# Every GPU test: its label, and the GL tests' environment (tests/CMakeLists.txt).
set(hfsketch_gpu_test_properties LABELS gpu ENVIRONMENT "${HFSKETCH_GL_TEST_ENVIRONMENT}")

add_executable(gpu_probe_test field_probe_test.cpp backends.cpp)
target_link_libraries(gpu_probe_test PRIVATE hfsketch_host GTest::gtest_main hfsketch_warnings)
gtest_discover_tests(gpu_probe_test TEST_PREFIX "gpu_probe." DISCOVERY_MODE PRE_TEST NO_PRETTY_VALUES
                     PROPERTIES ${hfsketch_gpu_test_properties})

add_executable(gpu_eval_test gpu_eval_test.cpp model_cases.cpp eval_agreement.cpp backends.cpp)
target_link_libraries(gpu_eval_test
    PRIVATE hf2glsl_core hfsketch_host GTest::gtest_main hfsketch_warnings)
target_compile_definitions(gpu_eval_test PRIVATE
    HFSKETCH_MODELS_DIR="${HFSKETCH_MODELS_DIR}"
    HFSKETCH_SHARED_MODELS_DIR="${HFSKETCH_SHARED_MODELS_DIR}"
    HFSKETCH_SPEC_VALID_DIR="${PROJECT_SOURCE_DIR}/tests/spec/valid")
gtest_discover_tests(gpu_eval_test TEST_PREFIX "gpu_eval." DISCOVERY_MODE PRE_TEST NO_PRETTY_VALUES
                     PROPERTIES ${hfsketch_gpu_test_properties})

# gpu_interval_test: every model's hf_model_interval on the GPU against its hf_model values and
# against the CPU's Evaluator::interval (docs/interval.md).
add_executable(gpu_interval_test gpu_interval_test.cpp model_cases.cpp backends.cpp)
target_link_libraries(gpu_interval_test
    PRIVATE hf2glsl_core hfsketch_host hfsketch_test_boxes GTest::gtest_main hfsketch_warnings)
target_compile_definitions(gpu_interval_test PRIVATE
    HFSKETCH_MODELS_DIR="${HFSKETCH_MODELS_DIR}"
    HFSKETCH_SHARED_MODELS_DIR="${HFSKETCH_SHARED_MODELS_DIR}"
    HFSKETCH_SPEC_VALID_DIR="${PROJECT_SOURCE_DIR}/tests/spec/valid")
gtest_discover_tests(gpu_interval_test TEST_PREFIX "gpu_interval." DISCOVERY_MODE PRE_TEST
                     NO_PRETTY_VALUES PROPERTIES ${hfsketch_gpu_test_properties})
