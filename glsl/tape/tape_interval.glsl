// requires: tape_buffer.glsl, tape_dispatch.glsl, interval_core.glsl, iv_math.glsl
// The tape's interval form: hf_model_interval as hf2glsl's emitter defines it (docs/interval.md),
// one interval a register. An operation that gives up makes its register unknown, not the whole
// evaluation; one that fails for the whole box fails the evaluation where its guard is true for
// the whole box, and otherwise makes its register unknown (the points where it fails count as
// outside, the others do not read it).

// Set by a step whose error counts for every point of the box.
bool hf_tape_interval_failed;
// The box, widened as the emitter widens it.
vec2 hf_tape_box_x;
vec2 hf_tape_box_y;
vec2 hf_tape_box_z;

// Instruction i over the box: its interval into its slot. The operations' statements are the case list
// (tape_dispatch.glsl), from hf2glsl/tape/interpreter_ops.cpp.
void hf_tape_interval_step(uint i) {
    uvec2 w = hf_tape_code[hf_tape_header.w + i];
    uint op = w.x & 255u;
    vec2 a = hf_tape_ri[hf_tape_slot(w.y, 0u)];
    vec2 b = hf_tape_ri[hf_tape_slot(w.y, 1u)];
    vec2 c = hf_tape_ri[hf_tape_slot(w.y, 2u)];
    vec2 v = vec2(0.0);
    hf_failed = false;
    hf_gave_up = false;
    HF_TAPE_BEGIN
    HF_TAPE_INTERVAL_CASES
    HF_TAPE_END
    if (hf_gave_up) {
        v = hf_interval_unknown();
    }
    if (hf_failed) {
        uint guard = (w.x >> 16u) & 255u;
        hf_tape_interval_failed = hf_tape_interval_failed || guard == HF_TAPE_NO_GUARD ||
                                  hf_iv_truth(hf_tape_ri[guard & uint(HF_TAPE_REGISTERS - 1)]) > 0;
        v = hf_interval_unknown();
    }
    hf_tape_ri[hf_tape_slot(w.x, 1u)] = v;
}

vec2 hf_model_interval(vec3 box_min, vec3 box_max) {
    hf_tape_interval_failed = false;
    // Widened by a rounding step, so that no value computed from the box is a single number.
    hf_tape_box_x = vec2(hf_iv_lo(box_min.x, abs(box_min.x)), hf_iv_hi(box_max.x, abs(box_max.x)));
    hf_tape_box_y = vec2(hf_iv_lo(box_min.y, abs(box_min.y)), hf_iv_hi(box_max.y, abs(box_max.y)));
    hf_tape_box_z = vec2(hf_iv_lo(box_min.z, abs(box_min.z)), hf_iv_hi(box_max.z, abs(box_max.z)));
    uint end = hf_tape_end();
    for (uint i = hf_tape_start; i < end; i += uint(HF_TAPE_INTERVAL_UNROLL)) {
        hf_tape_interval_step(i);
#if HF_TAPE_INTERVAL_UNROLL >= 2
        hf_tape_interval_step(i + 1u);
#endif
#if HF_TAPE_INTERVAL_UNROLL >= 4
        hf_tape_interval_step(i + 2u);
        hf_tape_interval_step(i + 3u);
#endif
#if HF_TAPE_INTERVAL_UNROLL >= 8
        hf_tape_interval_step(i + 4u);
        hf_tape_interval_step(i + 5u);
        hf_tape_interval_step(i + 6u);
        hf_tape_interval_step(i + 7u);
#endif
    }
    hf_failed = hf_tape_interval_failed;
    hf_gave_up = false;
    if (hf_failed) {
        return vec2(-hf_inf());
    }
    vec2 f = hf_tape_ri[hf_tape_slot(hf_tape_field_word(), 0u)];
    // Beyond HF_IV_HUGE a bound stands for infinity (unknown registers are +-HF_FLT_MAX).
    return vec2(f.x <= -HF_IV_HUGE ? -hf_inf() : f.x, f.y >= HF_IV_HUGE ? hf_inf() : f.y);
}
