# Render code shared by the GPU renderer and the CPU reference: the camera, hash, Bayer tables,
# stroke rules and lighting of docs/rendering.md (each mirrored by glsl/render/<same name>.glsl),
# PNG encoding, the pen paths of --svg (line_paths, path_order), and reading a GL driver's
# shader log back to the model (driver_log).
# hfsketch_render_core also holds the CPU reference (../cpu_reference).
add_library(hfsketch_render_core STATIC
    camera.cpp
    colour.cpp
    driver_log.cpp
    image_region.cpp
    line_paths.cpp
    path_order.cpp
    png_io.cpp
    png_rows.cpp
    render_stats.cpp
    tile_tapes.cpp
    watercolour.cpp)
target_compile_features(hfsketch_render_core PUBLIC cxx_std_20)
target_include_directories(hfsketch_render_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hfsketch_render_core
    PUBLIC hf2glsl_core glm::glm Threads::Threads
    PRIVATE hfsketch_warnings)

find_path(HFSKETCH_STB_INCLUDE_DIR stb/stb_image.h)
if(NOT HFSKETCH_STB_INCLUDE_DIR)
    message(FATAL_ERROR "hfsketch: stb/stb_image.h not found (install libstb-dev)")
endif()
# PNG output row by row, so that a poster is never held whole (png_rows.cpp).
find_package(PNG REQUIRED)
target_link_libraries(hfsketch_render_core PRIVATE PNG::PNG)
target_include_directories(hfsketch_render_core SYSTEM PRIVATE ${HFSKETCH_STB_INCLUDE_DIR})

# The GPU renderer (glsl/render/ in OpenGL 4.5 core; its programs, targets, uniforms, passes and
# read-back one file each in gpu_passes/), the headless front door that picks a context (EGL,
# OSMesa) or the CPU reference, and the SVG output.
add_library(hfsketch_renderer STATIC
    backend_choice.cpp
    gpu_passes/programs.cpp
    gpu_passes/targets.cpp
    gpu_passes/pass_uniforms.cpp
    gpu_passes/resumed_draws.cpp
    gpu_passes/tiles_pass.cpp
    gpu_passes/megapixels_pass.cpp
    gpu_passes/pixels_pass.cpp
    gpu_passes/surface_colour_pass.cpp
    gpu_passes/strokes_pass.cpp
    gpu_passes/colour_strokes_pass.cpp
    gpu_passes/lines_pass.cpp
    gpu_passes/composite_pass.cpp
    gpu_passes/colour_pass.cpp
    gpu_passes/readback.cpp
    gpu_renderer.cpp
    gpu_renderer_tape.cpp
    renderer.cpp
    svg.cpp
    tiled_render.cpp)
target_compile_features(hfsketch_renderer PUBLIC cxx_std_20)
target_link_libraries(hfsketch_renderer
    PUBLIC hfsketch_render_core hfsketch_host
    PRIVATE hfsketch_warnings)
