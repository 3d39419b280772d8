// The tape interpreter's input (docs/tape.md): the words hf::tape::encode_for_gpu writes, in a
// shader storage buffer. Preceded by the defines of hf::tape::interpreter_glsl: HF_TAPE_BINDING,
// HF_TAPE_REGISTERS (K, a power of two up to 256), HF_TAPE_UNROLL and HF_TAPE_INTERVAL_UNROLL
// (instructions per loop iteration, powers of two up to HF_TAPE_PAD), HF_TAPE_PAD,
// HF_OP_<name> (the op codes of HF_TAPE_OPS) and the steps' case lists (tape_dispatch.glsl).

// header: (instruction count, a multiple of HF_TAPE_PAD; the field's slot; the number of s;
// the index in hf_tape_code of instruction 0). hf_tape_code[k / 2] holds s[k + 1]'s slot in
// component k % 2, then come the instructions: x = op | slot << 8 | guard << 16 (guard 255:
// none), y = a | b << 8 | c << 16, or a Constant's value as float bits.
layout(std430, binding = HF_TAPE_BINDING) readonly buffer HfTape {
    uvec4 hf_tape_header;
    uvec2 hf_tape_code[];
};

const uint HF_TAPE_NO_GUARD = 255u;
const uint HF_TAPE_WHOLE = 0xFFFFFFFFu;

// The part of the tape hf_model and hf_model_interval run: instructions hf_tape_start to
// hf_tape_start + hf_tape_length (multiples of HF_TAPE_PAD); HF_TAPE_WHOLE: to the end.
uint hf_tape_start = 0u;
uint hf_tape_length = HF_TAPE_WHOLE;
// The slot of the field of that part; HF_TAPE_WHOLE: the header's (the whole tape's).
uint hf_tape_field = HF_TAPE_WHOLE;

// The register files of the two forms, globals so that the step functions share them without
// copies (the compiler makes them locals of the entry point once it has inlined everything).
float hf_tape_r[HF_TAPE_REGISTERS];
vec2 hf_tape_ri[HF_TAPE_REGISTERS];

uint hf_tape_field_word() {
    return hf_tape_field == HF_TAPE_WHOLE ? hf_tape_header.y : hf_tape_field;
}

uint hf_tape_end() {
    return hf_tape_length == HF_TAPE_WHOLE ? hf_tape_header.x : hf_tape_start + hf_tape_length;
}

// Slot `k` (0: the lowest byte) of an instruction word, kept inside the register file (a
// Constant's value bits decode to any slot; its operands are read but not used).
uint hf_tape_slot(uint word, uint k) {
    return (word >> (8u * k)) & uint(HF_TAPE_REGISTERS - 1);
}

// The slot of s[k + 1].
uint hf_tape_attribute_slot(uint k) {
    uvec2 pair = hf_tape_code[k / 2u];
    return (k % 2u) == 0u ? pair.x : pair.y;
}
