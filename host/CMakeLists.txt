# Renderer host code: the GL function table, headless contexts, GL helpers and the field probe.
# The context backends are optional: each is compiled when its library is found, and the others
# fail at run time with a message that says what to install.

find_path(HFSKETCH_GLCOREARB_DIR GL/glcorearb.h)
if(NOT HFSKETCH_GLCOREARB_DIR)
    message(FATAL_ERROR "hfsketch: GL/glcorearb.h not found (install libgl-dev)")
endif()

find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
    pkg_check_modules(HFSKETCH_EGL QUIET IMPORTED_TARGET GLOBAL egl)
    pkg_check_modules(HFSKETCH_OSMESA QUIET IMPORTED_TARGET GLOBAL osmesa)
endif()
if(NOT HFSKETCH_EGL_FOUND)
    find_library(HFSKETCH_EGL_LIBRARY EGL)
    find_path(HFSKETCH_EGL_INCLUDE_DIR EGL/egl.h)
    if(HFSKETCH_EGL_LIBRARY AND HFSKETCH_EGL_INCLUDE_DIR)
        add_library(hfsketch_egl_library UNKNOWN IMPORTED GLOBAL)
        set_target_properties(hfsketch_egl_library PROPERTIES
            IMPORTED_LOCATION ${HFSKETCH_EGL_LIBRARY}
            INTERFACE_INCLUDE_DIRECTORIES ${HFSKETCH_EGL_INCLUDE_DIR})
        set(HFSKETCH_EGL_FOUND TRUE)
    endif()
elseif(TARGET PkgConfig::HFSKETCH_EGL)
    add_library(hfsketch_egl_library ALIAS PkgConfig::HFSKETCH_EGL)
endif()
find_package(glfw3 QUIET)

# Parent scope too, for the window front end.
set(HFSKETCH_HAVE_GLFW ${glfw3_FOUND} PARENT_SCOPE)

# "hfsketch: <what> found: yes", or "no (<what to install>)".
function(hfsketch_report_found what found install)
    if(found)
        message(STATUS "hfsketch: ${what} found: yes")
    else()
        message(STATUS "hfsketch: ${what} found: no (install ${install})")
    endif()
endfunction()
hfsketch_report_found("EGL (headless contexts)" "${HFSKETCH_EGL_FOUND}" libegl-dev)
hfsketch_report_found("OSMesa (headless contexts)" "${HFSKETCH_OSMESA_FOUND}" libosmesa6-dev)
hfsketch_report_found("GLFW (window)" "${glfw3_FOUND}" libglfw3-dev)

add_library(hfsketch_host STATIC
    gl/gl_functions.cpp
    gl/gl_object.cpp
    gl/gl_errors.cpp
    gl/shader_program.cpp
    gl/float_texture.cpp
    gl/float_target.cpp
    gl/tape_buffer.cpp
    context/gl_context.cpp
    context/egl_device_order.cpp
    context/unavailable_backends.cpp
    field_probe.cpp)
target_compile_features(hfsketch_host PUBLIC cxx_std_20)
target_include_directories(hfsketch_host PUBLIC ${PROJECT_SOURCE_DIR} ${HFSKETCH_GLCOREARB_DIR})
# hf2glsl_core for glsl_source(): the host's shaders live in glsl/render/ with the others.
target_link_libraries(hfsketch_host PUBLIC glm::glm hf2glsl_core PRIVATE hfsketch_warnings)

if(HFSKETCH_EGL_FOUND)
    target_sources(hfsketch_host PRIVATE context/egl_context.cpp)
    target_compile_definitions(hfsketch_host PUBLIC HFSKETCH_HAVE_EGL)
    target_link_libraries(hfsketch_host PRIVATE hfsketch_egl_library)
endif()
if(HFSKETCH_OSMESA_FOUND)
    target_sources(hfsketch_host PRIVATE context/osmesa_context.cpp)
    target_compile_definitions(hfsketch_host PUBLIC HFSKETCH_HAVE_OSMESA)
    target_link_libraries(hfsketch_host PRIVATE PkgConfig::HFSKETCH_OSMESA)
endif()

# The window front door (GLFW) and the real-time viewer on it, when GLFW is found.
if(glfw3_FOUND)
    add_library(hfsketch_window STATIC context/glfw_window.cpp)
    target_compile_features(hfsketch_window PUBLIC cxx_std_20)
    target_link_libraries(hfsketch_window PUBLIC hfsketch_host PRIVATE glfw hfsketch_warnings)
endif()

add_subdirectory(render)
add_subdirectory(cpu_reference)
if(glfw3_FOUND)
    add_subdirectory(viewer)
endif()
add_subdirectory(tool)
