#include "hf2glsl/tape/builtin_ops.hpp"

#include <array>

namespace hf::tape {

const Builtin* builtin_of(Op op) {
    static const auto table = [] {
        std::array<const Builtin*, 256> rows{};
        const auto set = [&](Op o, const char* name) {
            rows[static_cast<std::size_t>(o)] = find_builtin(name);
        };
        set(Op::Sqrt, "sqrt");
        set(Op::Exp, "exp");
        set(Op::Log, "log");
        set(Op::Logd, "logd");
        set(Op::Sin, "sin");
        set(Op::Cos, "cos");
        set(Op::Tan, "tan");
        set(Op::Asin, "asin");
        set(Op::Acos, "acos");
        set(Op::Atan, "atan");
        set(Op::Abs, "abs");
        set(Op::Sinh, "sinh");
        set(Op::Cosh, "cosh");
        set(Op::Tanh, "tanh");
        set(Op::Sign, "sign");
        set(Op::Ceil, "ceil");
        set(Op::Floor, "floor");
        set(Op::Int, "int");
        set(Op::Frac, "frac");
        set(Op::Mod, "mod");
        set(Op::Atan2, "atan2");
        set(Op::Min, "min");
        set(Op::Max, "max");
        return rows;
    }();
    return table[static_cast<std::size_t>(op)];
}

} // namespace hf::tape
