# Installing and shipping: the man pages and bash completions written at build time from each
# program's own command line (--generate-docs, hf2glsl/cli/docs_option.hpp), the install rules (programs,
# pages, completions, docs and models; the front end as a CMake package), and the Debian package
# (cpack -G DEB, scripts/package.sh).
include(CMakePackageConfigHelpers)
find_program(HFSKETCH_GZIP gzip REQUIRED)

# Man pages, gzip -9n as Debian wants them: the program, --generate-docs KIND, the page's name.
set(HFSKETCH_DOCS_DIR ${PROJECT_BINARY_DIR}/docs)
set(HFSKETCH_MAN_PAGES "")
function(hfsketch_generated_doc program kind output)
    add_custom_command(OUTPUT ${HFSKETCH_DOCS_DIR}/${output}
        COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:${program}> -DKIND=${kind}
                -DOUTPUT=${HFSKETCH_DOCS_DIR}/${output} -DGZIP=${HFSKETCH_GZIP}
                -P ${CMAKE_CURRENT_SOURCE_DIR}/generate_doc.cmake
        DEPENDS ${program} ${CMAKE_CURRENT_SOURCE_DIR}/generate_doc.cmake
        COMMENT "Writing ${output} from ${program}'s command line"
        VERBATIM)
endfunction()
hfsketch_generated_doc(hfsketch man man1/hfsketch.1.gz)
foreach(sub render view bench)
    hfsketch_generated_doc(hfsketch man:${sub} man1/hfsketch-${sub}.1.gz)
endforeach()
hfsketch_generated_doc(hf2glsl man man1/hf2glsl.1.gz)
hfsketch_generated_doc(hfsketch bash-completion completions/hfsketch)
hfsketch_generated_doc(hf2glsl bash-completion completions/hf2glsl)
set(HFSKETCH_MAN_PAGES
    ${HFSKETCH_DOCS_DIR}/man1/hfsketch.1.gz ${HFSKETCH_DOCS_DIR}/man1/hfsketch-render.1.gz
    ${HFSKETCH_DOCS_DIR}/man1/hfsketch-view.1.gz ${HFSKETCH_DOCS_DIR}/man1/hfsketch-bench.1.gz
    ${HFSKETCH_DOCS_DIR}/man1/hf2glsl.1.gz)
set(HFSKETCH_COMPLETIONS
    ${HFSKETCH_DOCS_DIR}/completions/hfsketch ${HFSKETCH_DOCS_DIR}/completions/hf2glsl)
add_custom_target(hfsketch_docs ALL DEPENDS ${HFSKETCH_MAN_PAGES} ${HFSKETCH_COMPLETIONS})

# The Debian changelog a native package carries (lintian wants one), for this version.
configure_file(changelog.in ${HFSKETCH_DOCS_DIR}/changelog @ONLY)
add_custom_command(OUTPUT ${HFSKETCH_DOCS_DIR}/changelog.gz
    COMMAND ${HFSKETCH_GZIP} -9nkf ${HFSKETCH_DOCS_DIR}/changelog
    DEPENDS ${HFSKETCH_DOCS_DIR}/changelog
    VERBATIM)
add_custom_target(hfsketch_changelog ALL DEPENDS ${HFSKETCH_DOCS_DIR}/changelog.gz)

# The programs and what a user reads: the Runtime component, all the Debian package holds.
install(TARGETS hfsketch hf2glsl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT Runtime)
install(FILES ${HFSKETCH_MAN_PAGES} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT Runtime)
install(FILES ${HFSKETCH_COMPLETIONS}
    DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/bash-completion/completions COMPONENT Runtime)
install(FILES ${PROJECT_SOURCE_DIR}/README.md copyright ${HFSKETCH_DOCS_DIR}/changelog.gz
    DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT Runtime)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs ${PROJECT_SOURCE_DIR}/models
    DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT Runtime)

# The front end as a library (Development component): find_package(hf2glsl) gives hf2glsl::hf2glsl.
set_target_properties(hf2glsl_core PROPERTIES EXPORT_NAME hf2glsl)
install(TARGETS hf2glsl_core EXPORT hf2glsl_targets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT Development)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/hf2glsl/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hf2glsl
    COMPONENT Development FILES_MATCHING PATTERN "*.hpp" PATTERN library EXCLUDE PATTERN tool EXCLUDE
    PATTERN cli EXCLUDE)
set(HFSKETCH_CONFIG_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/hf2glsl)
install(EXPORT hf2glsl_targets NAMESPACE hf2glsl:: FILE hf2glsl-targets.cmake
    DESTINATION ${HFSKETCH_CONFIG_DIR} COMPONENT Development)
configure_package_config_file(hf2glsl-config.cmake.in ${HFSKETCH_DOCS_DIR}/hf2glsl-config.cmake
    INSTALL_DESTINATION ${HFSKETCH_CONFIG_DIR})
write_basic_package_version_file(${HFSKETCH_DOCS_DIR}/hf2glsl-config-version.cmake
    COMPATIBILITY SameMinorVersion)
install(FILES ${HFSKETCH_DOCS_DIR}/hf2glsl-config.cmake
              ${HFSKETCH_DOCS_DIR}/hf2glsl-config-version.cmake
    DESTINATION ${HFSKETCH_CONFIG_DIR} COMPONENT Development)

# The Debian package: the Runtime component under /usr, its dependencies computed by
# dpkg-shlibdeps from the libraries the programs link.
set(CPACK_PACKAGE_NAME hfsketch)
set(CPACK_PACKAGE_VENDOR "hfsketch")
set(CPACK_PACKAGE_CONTACT "hfsketch maintainers <hfsketch@example.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "renders HyperFun models as sketches on the GPU")
# CPack puts the summary first, as the synopsis, and indents these lines.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "hfsketch draws HyperFun models (implicit solids) as silhouettes, dithering and\npencil strokes with OpenGL 4.5, in a window or headless (EGL or OSMesa).\nhf2glsl compiles a HyperFun model into GLSL or evaluates it on the CPU.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_GENERATOR DEB)
# One package of the Runtime component alone (CPACK_COMPONENTS_ALL would name it hfsketch-Runtime).
set(CPACK_INSTALL_CMAKE_PROJECTS "${PROJECT_BINARY_DIR};${PROJECT_NAME};Runtime;/")
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://example.org/hfsketch")
include(CPack)
