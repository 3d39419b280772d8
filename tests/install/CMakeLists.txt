# Installing and shipping (cmake/packaging/), each test labelled `install`: the installed tree works
# away from the build, the Debian package works unpacked and passes lintian, the README's
# library example builds against an installed copy, and every option has a help text.
set(HFSKETCH_INSTALL_TEST_ARGS ${PROJECT_BINARY_DIR} $<TARGET_FILE:hfsketch> ${PROJECT_SOURCE_DIR})
add_test(NAME install_tree COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_tree_test.sh
    ${HFSKETCH_INSTALL_TEST_ARGS} ${PROJECT_VERSION})
add_test(NAME install_deb COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_deb_test.sh
    ${HFSKETCH_INSTALL_TEST_ARGS} ${PROJECT_VERSION})
add_test(NAME install_library COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_library_test.sh
    ${HFSKETCH_INSTALL_TEST_ARGS} $<TARGET_FILE:hf2glsl>)
set_tests_properties(install_tree install_deb install_library
    PROPERTIES LABELS "install;gpu" ENVIRONMENT "${HFSKETCH_GL_TEST_ENVIRONMENT}")

# The check the build's --generate-docs offers, on both programs.
add_test(NAME install_help_texts_hfsketch COMMAND hfsketch --generate-docs check-help)
add_test(NAME install_help_texts_hf2glsl COMMAND hf2glsl --generate-docs check-help)
set_tests_properties(install_help_texts_hfsketch install_help_texts_hf2glsl PROPERTIES LABELS install)

# The generators themselves, on small CLI11 trees.
add_executable(cli_docs_test cli_docs_test.cpp)
target_link_libraries(cli_docs_test PRIVATE hfsketch_cli GTest::gtest_main hfsketch_warnings)
gtest_discover_tests(cli_docs_test PROPERTIES LABELS install)
