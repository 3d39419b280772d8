// requires: tape_buffer.glsl, tape_dispatch.glsl, tape_power.glsl, core.glsl, math.glsl
// The tape's point form: hf_model and hf_model_attributes as hf2glsl's emitter defines them,
// evaluated by the CPU twin hf2glsl/tape/point_evaluator.cpp's rules: an operation's run-time
// error fails the evaluation only where its guard register is true.

// Set by a step whose error counts.
bool hf_tape_point_failed;

// Instruction i at p: its value into its slot. The operations' statements are the case list
// (tape_dispatch.glsl), from hf2glsl/tape/interpreter_ops.cpp.
void hf_tape_point_step(uint i, vec3 p) {
    uvec2 w = hf_tape_code[hf_tape_header.w + i];
    uint op = w.x & 255u;
    float a = hf_tape_r[hf_tape_slot(w.y, 0u)];
    float b = hf_tape_r[hf_tape_slot(w.y, 1u)];
    float c = hf_tape_r[hf_tape_slot(w.y, 2u)];
    float v = 0.0;
    hf_failed = false;
    HF_TAPE_BEGIN
    HF_TAPE_POINT_CASES
    HF_TAPE_END
    if (hf_failed) {
        uint guard = (w.x >> 16u) & 255u;
        hf_tape_point_failed = hf_tape_point_failed || guard == HF_TAPE_NO_GUARD ||
                               hf_truthy(hf_tape_r[guard & uint(HF_TAPE_REGISTERS - 1)]);
    }
    hf_tape_r[hf_tape_slot(w.x, 1u)] = v;
}

float hf_model(vec3 p) {
    hf_tape_point_failed = false;
    uint end = hf_tape_end();
    // HF_TAPE_UNROLL steps an iteration: llvmpipe ends all loops of an invocation after 65535
    // iterations together (docs/tape.md).
    for (uint i = hf_tape_start; i < end; i += uint(HF_TAPE_UNROLL)) {
        hf_tape_point_step(i, p);
#if HF_TAPE_UNROLL >= 2
        hf_tape_point_step(i + 1u, p);
#endif
#if HF_TAPE_UNROLL >= 4
        hf_tape_point_step(i + 2u, p);
        hf_tape_point_step(i + 3u, p);
#endif
#if HF_TAPE_UNROLL >= 8
        hf_tape_point_step(i + 4u, p);
        hf_tape_point_step(i + 5u, p);
        hf_tape_point_step(i + 6u, p);
        hf_tape_point_step(i + 7u, p);
#endif
#if HF_TAPE_UNROLL >= 16
        hf_tape_point_step(i + 8u, p);
        hf_tape_point_step(i + 9u, p);
        hf_tape_point_step(i + 10u, p);
        hf_tape_point_step(i + 11u, p);
        hf_tape_point_step(i + 12u, p);
        hf_tape_point_step(i + 13u, p);
        hf_tape_point_step(i + 14u, p);
        hf_tape_point_step(i + 15u, p);
#endif
    }
    hf_failed = hf_tape_point_failed;
    return hf_failed ? hf_nan() : hf_tape_r[hf_tape_slot(hf_tape_field_word(), 0u)];
}

#ifdef HF_S_LENGTH
// hf_model at p, and in s the tape's s (0 beyond them).
float hf_model_attributes(vec3 p, out float s[HF_S_LENGTH]) {
    float f = hf_model(p);
    for (int k = 0; k < HF_S_LENGTH; ++k) {
        s[k] = uint(k) < hf_tape_header.z
                   ? hf_tape_r[hf_tape_slot(hf_tape_attribute_slot(uint(k)), 0u)]
                   : 0.0;
    }
    return f;
}
#endif
