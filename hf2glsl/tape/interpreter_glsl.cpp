#include "hf2glsl/tape/interpreter_glsl.hpp"

#include <sstream>

#include "hf2glsl/glsl_sources.hpp"

namespace hf::tape {

std::string interpreter_glsl(int s_length, const InterpreterOptions& options) {
    std::ostringstream out;
    out << "// The tape interpreter (hf2glsl/tape/interpreter_glsl.cpp). Do not edit.\n\n"
        << "#define HF_TAPE_BINDING " << k_gpu_tape_binding << "\n"
        << "#define HF_TAPE_REGISTERS " << options.registers << "\n"
        << "#define HF_TAPE_PAD " << k_gpu_tape_pad << "\n"
        << "#define HF_TAPE_UNROLL " << options.unroll << "\n"
        << "#define HF_TAPE_INTERVAL_UNROLL " << options.interval_unroll << "\n"
        << "#define HF_TAPE_DISPATCH " << static_cast<int>(options.dispatch) << "\n";
    const auto group = [&](const char* name, std::uint32_t bit) {
        out << "#define " << name << " " << ((options.op_groups & bit) != 0 ? 1 : 0) << "\n";
    };
    group("HF_TAPE_LOGIC", k_logic_ops);
    group("HF_TAPE_ROUNDING", k_rounding_ops);
    group("HF_TAPE_EXPONENTIAL", k_exponential_ops);
    group("HF_TAPE_TRIGONOMETRY", k_trigonometry_ops);
    if (options.tile_tapes) {
        out << "#define HF_TAPE_TILES_BINDING " << k_gpu_tape_tiles_binding << "\n";
    }
    if (s_length > 0) {
        out << "#define HF_S_LENGTH " << s_length << "\n";
    }
    // The op codes from the one table.
    unsigned code = 0;
#define HF_TAPE_CODE(name, spelling, operands, fails)                                              \
    out << "const uint HF_OP_" #name " = " << code++ << "u;\n";
    HF_TAPE_OPS(HF_TAPE_CODE)
#undef HF_TAPE_CODE
    out << "\n";
    for (const char* file :
         {"library/core.glsl", "library/interval_core.glsl", "library/math.glsl",
          "library/iv_math.glsl", "tape/tape_buffer.glsl", "tape/tape_dispatch.glsl",
          "tape/tape_power.glsl", "tape/tape_point.glsl", "tape/tape_interval.glsl"}) {
        out << glsl_source(file) << "\n";
    }
    if (options.tile_tapes) {
        out << glsl_source("tape/tape_tiles.glsl") << "\n";
    }
    return out.str();
}

} // namespace hf::tape
