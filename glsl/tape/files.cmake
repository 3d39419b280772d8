# The tape interpreter (docs/tape.md), relative to glsl/.
set(HF_GLSL_TAPE_FILES
    tape/tape_buffer.glsl
    tape/tape_dispatch.glsl
    tape/tape_power.glsl
    tape/tape_point.glsl
    tape/tape_interval.glsl
    tape/tape_tiles.glsl)
