# Renderer shaders, relative to glsl/.
set(HF_GLSL_RENDER_FILES
    render/fullscreen.vert
    render/field_probe_main.glsl
    render/hash.glsl
    render/bayer.glsl
    render/camera.glsl
    render/lighting.glsl
    render/stroke_rules.glsl
    render/marching.glsl
    render/shading.glsl
    render/megapixels.glsl
    render/styles.glsl
    render/strokes.glsl
    render/trace.frag
    render/stroke.vert
    render/stroke.frag
    render/composite.frag)
