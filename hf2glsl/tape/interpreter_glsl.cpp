#include "hf2glsl/tape/interpreter_glsl.hpp"

#include <sstream>

#include "hf2glsl/glsl_sources.hpp"
#include "hf2glsl/tape/interpreter_ops.hpp"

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
    // The steps' case lists from the one table (interpreter_ops.cpp), only the operations of
    // options.op_groups: llvmpipe runs every compiled case at every step.
    const auto cases = [&](const char* name, bool interval) {
        out << "#define " << name;
        std::istringstream lines(interpreter_cases(interval, options.op_groups));
        for (std::string line; std::getline(lines, line);) {
            out << " \\\n    " << line;
        }
        out << "\n";
    };
    cases("HF_TAPE_POINT_CASES", false);
    cases("HF_TAPE_INTERVAL_CASES", true);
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
