# The CPU reference renderer (docs/rendering.md, read like glsl/render/), part of
# hfsketch_render_core (defined in ../render).
target_sources(hfsketch_render_core PRIVATE
    marching.cpp
    shading.cpp
    megapixels.cpp
    styles.cpp
    strokes.cpp
    colour_strokes.cpp
    edges.cpp
    outline.cpp
    parallel_rows.cpp
    tile_focus.cpp
    evaluation_choice.cpp
    cpu_renderer.cpp)
